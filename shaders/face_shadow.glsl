// SDF face shadows (engine/scene/face_shadow.h states the rule; the CPU reference there and
// this code must agree): on a face-shadow material each light's N.L is replaced by the
// threshold map's verdict for the light's angle about the head, before quantization. Only
// the builds for a scene with a face shadow (TEXTURE_SAMPLE_FACE_SHADOW) compile the samples.
// After common.glsl and lighting.glsl.
#ifndef CELVK_FACE_SHADOW_GLSL
#define CELVK_FACE_SHADOW_GLSL

bool faceShadowBuilt() { return (TEXTURE_SAMPLES & TEXTURE_SAMPLE_FACE_SHADOW) != 0u; }

bool faceShadowMaterial(uint material) {
  return (uint(materials.items[material].params.y) & MATERIAL_FLAG_FACE_SHADOW) != 0u;
}

// The head of a face-shadow material's flags. Selected from the heads read at constant
// offsets: llvmpipe reads a UBO at an offset that varies one lane at a time (lighting.glsl).
FaceShadowHead faceShadowHead(uint flags) {
  const uint head = flags >> MATERIAL_FACE_SHADOW_SHIFT;
  FaceShadowHead chosen = frame.faceShadows[0];
  for (uint k = 1u; k < uint(MAX_FACE_SHADOWS); ++k)
    if (head == k) chosen = frame.faceShadows[k];
  return chosen;
}

// The map's red at the fragment's (u, v) and at (1 - u, v): TEXCOORD_0 through the slot's
// transform (the base colour's). The one-light pipelines sample the side their light needs
// only (`mirrored` is then unused); the others sample both once, for every light.
struct FaceShadowSamples {
  float direct;
  float mirrored;
};

// The map at (u, v), or at (1 - u, v) where `mirror`.
float faceShadowSample(vec4 texcoords, bool mirror) {
  const uint slot = MATERIAL_TEXTURE_FACE_SHADOW;
  const Texcoords at = texcoordsOf(texcoords);
  vec2 uv = slotTransform(slot, at.at.xy);
  uv.x = mirror ? 1.0 - uv.x : uv.x;
#ifdef CELVK_VERTEX_STAGE
  return textureLod(materialTextures[slot], uv, 0.0).r;
#else
  // A mirrored read's derivatives only change sign in u: the same footprint.
  const mat2 linear = slotLinear(slot);
  return textureGrad(materialTextures[slot], uv, linear * at.dx.xy, linear * at.dy.xy).r;
#endif
}

// The rule's t for the light towards `toLight` (eye space, unit), and in y whether the map
// is read mirrored (1) or not (0).
vec2 faceShadowThreshold(FaceShadowHead head, vec3 toLight) {
  float f = dot(head.forward.xyz, toLight), r = dot(head.right.xyz, toLight);
  const float length = sqrt(f * f + r * r);
  f = length < 1e-4 ? 0.0 : f / length;
  r = length < 1e-4 ? 0.0 : r / length;
  return vec2((1.0 - f) * 0.5, r < 0.0 ? 1.0 : 0.0);
}

// 1 lit, 0 shadowed; with a softness w > 0 a linear ramp of width w around t.
float faceShadowLit(FaceShadowHead head, FaceShadowSamples samples, vec3 toLight) {
  const vec2 threshold = faceShadowThreshold(head, toLight);
  const float sdf = threshold.y > 0.5 ? samples.mirrored : samples.direct;
  const float softness = head.forward.w;
  const float ramp = clamp((sdf - threshold.x) / max(softness, 1e-6) + 0.5, 0.0, 1.0);
  return softness > 0.0 ? ramp : step(threshold.x, sdf);
}

// celInputs()'s intensity with each light's L.N replaced by its verdict: the paper's one
// light's verdict times its spot factor, or the brightness-weighted mean of several, each
// times its light's shadow visibility as there (lighting.glsl, shadows.glsl).
float faceShadowIntensity(FaceShadowHead head, vec3 eyePosition, FaceShadowSamples samples) {
  uint count = lightCount();
  float first = 0.0, weightedSum = 0.0, weights = 0.0;
  for (uint i = 0u; i < LIGHT_SLOTS; ++i) {
    Light light = lighting.lights[i];
    bool used = i < count;
    vec3 toLight = directionToLight(light, eyePosition);
    float reach = spotFactor(light, toLight) * lightVisibility(i, eyePosition, toLight);
    float lit = faceShadowLit(head, samples, toLight) * reach;
    float weight = lightWeight(light);
    if (i == 0u) first = lit;
    weightedSum += used ? weight * lit : 0.0;
    weights += used ? weight : 0.0;
  }
  return count == 1u ? first : (weights > 0.0 ? weightedSum / weights : 0.0);
}

// The samples faceShadowIntensity() reads for `head`: with one light slot only the side
// light 0 is on (half the texture work on llvmpipe), else both sides.
FaceShadowSamples faceShadowSamples(FaceShadowHead head, vec3 eyePosition, vec4 texcoords) {
  if (LIGHT_SLOTS == 1u) {
    const vec3 toLight = directionToLight(lighting.lights[0], eyePosition);
    const bool mirror = faceShadowThreshold(head, toLight).y > 0.5;
    const float value = faceShadowSample(texcoords, mirror);
    return FaceShadowSamples(mirror ? 0.0 : value, mirror ? value : 0.0);
  }
  return FaceShadowSamples(faceShadowSample(texcoords, false), faceShadowSample(texcoords, true));
}

// `intensity` on other materials, the face shadow's on a face-shadow material: the cel
// pipelines' intensity before quantization.
float faceShadowed(float intensity, uint material, vec3 eyePosition, vec4 texcoords) {
  if (!faceShadowBuilt()) return intensity;
  const uint flags = uint(materials.items[material].params.y);
  const FaceShadowHead head = faceShadowHead(flags);
  // Sampled outside the selection, where the derivatives are defined (texcoordsOf()).
  const FaceShadowSamples samples = faceShadowSamples(head, eyePosition, texcoords);
  const float face = faceShadowIntensity(head, eyePosition, samples);
  return (flags & MATERIAL_FLAG_FACE_SHADOW) != 0u ? face : intensity;
}

// TOON_DEBUG_FACE_SHADOW: for the first light, r the map's value, g t, b lit; dark grey on
// the other materials and in scenes without a face shadow.
vec3 faceShadowDebugColor(uint material, vec3 eyePosition, vec4 texcoords) {
  if (!faceShadowBuilt()) return vec3(0.1);
  const FaceShadowHead head = faceShadowHead(uint(materials.items[material].params.y));
  const FaceShadowSamples samples = faceShadowSamples(head, eyePosition, texcoords);
  const vec3 toLight = directionToLight(lighting.lights[0], eyePosition);
  const vec2 threshold = faceShadowThreshold(head, toLight);
  const float sdf = threshold.y > 0.5 ? samples.mirrored : samples.direct;
  const vec3 color = vec3(sdf, threshold.x, faceShadowLit(head, samples, toLight));
  return faceShadowMaterial(material) ? color : vec3(0.1);
}

#endif
