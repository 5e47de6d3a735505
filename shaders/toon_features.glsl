// The TOON_FEATURES specialization constant and what both stages of the cel pipelines read
// with it: the branches on it are resolved when the pipeline is built, so a pipeline without
// an option runs exactly the paper's code (llvmpipe would otherwise evaluate both sides).
#ifndef CELVK_TOON_FEATURES_GLSL
#define CELVK_TOON_FEATURES_GLSL

layout(constant_id = SPEC_TOON_FEATURES) const uint TOON_FEATURES = 0u;

bool toonFeature(uint bit) { return (TOON_FEATURES & bit) != 0u; }

// TOON_SHADE, TOON_MTOON: the shade colour that stands in for the material's diffuse in
// the unlit bands: the material's own, unless it has none or the frame's overrides it.
// The flags are 0/1 floats blended with, not branched on (lighting.glsl, lightCount()).
vec3 toonShadeColor(uint material) {
  vec4 own = toonMaterials.items[material].shade;
  float useFrame = max(frame.toonShade.a, 1.0 - own.a);
  return mix(own.rgb, frame.toonShade.rgb, useFrame);
}

#endif
