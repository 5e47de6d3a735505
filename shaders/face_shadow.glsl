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

FaceShadowHead faceShadowHead(uint material) {
  const uint flags = uint(materials.items[material].params.y);
  return frame.faceShadows[min(flags >> MATERIAL_FACE_SHADOW_SHIFT, uint(MAX_FACE_SHADOWS - 1))];
}

// The map's red at the fragment's (u, v) and at (1 - u, v): TEXCOORD_0 through the slot's
// transform (the base colour's), both sampled once for every light.
struct FaceShadowSamples {
  float direct;
  float mirrored;
};

FaceShadowSamples faceShadowSamples(vec4 texcoords) {
  const uint slot = MATERIAL_TEXTURE_FACE_SHADOW;
  const Texcoords at = texcoordsOf(texcoords);
  const vec2 uv = slotTransform(slot, at.at.xy);
  const vec2 flipped = vec2(1.0 - uv.x, uv.y);
#ifdef CELVK_VERTEX_STAGE
  return FaceShadowSamples(textureLod(materialTextures[slot], uv, 0.0).r,
                           textureLod(materialTextures[slot], flipped, 0.0).r);
#else
  const mat2 linear = slotLinear(slot);
  const vec2 dx = linear * at.dx.xy, dy = linear * at.dy.xy;
  const vec2 flip = vec2(-1.0, 1.0);
  return FaceShadowSamples(textureGrad(materialTextures[slot], uv, dx, dy).r,
                           textureGrad(materialTextures[slot], flipped, dx * flip, dy * flip).r);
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
float faceShadowIntensity(uint material, vec3 eyePosition, FaceShadowSamples samples) {
  const FaceShadowHead head = faceShadowHead(material);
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

// `intensity` on other materials, the face shadow's on a face-shadow material: the cel
// pipelines' intensity before quantization.
float faceShadowed(float intensity, uint material, vec3 eyePosition, vec4 texcoords) {
  if (!faceShadowBuilt()) return intensity;
  // Sampled outside the selection, where the derivatives are defined (texcoordsOf()).
  const FaceShadowSamples samples = faceShadowSamples(texcoords);
  const float face = faceShadowIntensity(material, eyePosition, samples);
  return faceShadowMaterial(material) ? face : intensity;
}

// TOON_DEBUG_FACE_SHADOW: for the first light, r the map's value, g t, b lit; dark grey on
// the other materials and in scenes without a face shadow.
vec3 faceShadowDebugColor(uint material, vec3 eyePosition, vec4 texcoords) {
  if (!faceShadowBuilt()) return vec3(0.1);
  const FaceShadowSamples samples = faceShadowSamples(texcoords);
  const FaceShadowHead head = faceShadowHead(material);
  const vec3 toLight = directionToLight(lighting.lights[0], eyePosition);
  const vec2 threshold = faceShadowThreshold(head, toLight);
  const float sdf = threshold.y > 0.5 ? samples.mirrored : samples.direct;
  const vec3 color = vec3(sdf, threshold.x, faceShadowLit(head, samples, toLight));
  return faceShadowMaterial(material) ? color : vec3(0.1);
}

#endif
