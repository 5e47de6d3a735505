// The paper's illumination and quantization, in eye coordinates. engine/scene/shading.h
// holds the CPU twin of toonify() that the tests compare against.
#ifndef CELVK_LIGHTING_GLSL
#define CELVK_LIGHTING_GLSL

// The number of lights, read where lavapipe cannot see it as a constant. Mesa 22.3's
// lavapipe "inlines uniforms": a UBO value read at a constant offset that decides a loop's
// trip count or a branch is pasted into the shader, which is then recompiled, on every bind
// of the pipeline or its descriptor sets (its variants are not cached). For the lights loop
// that is a full JIT compile per frame, 1.5-2 ms on 2 cores that flat never pays (measured:
// cel 1.6-2.3 ms vs flat 0.15-0.2 ms on a 360-triangle knot at 160x90; 0.15 ms with this).
// Reading x at index count.w, always 0 but not a compile-time constant, keeps the offset
// dynamic; the loop and branches run as written, uniform across the batch, on any device.
uint lightCount() { return lighting.count[lighting.count.w]; }

// The light slots the shaders loop over, a specialization constant: MAX_LIGHTS, or 1 in the
// pipelines ShadingPipelines builds for scenes with at most one light. It only bounds the
// loops, never replaces lightCount(), so with the count <= LIGHT_SLOTS both variants compute
// exactly the same thing; the one-light variant just skips the 7 slots that would be unused
// (llvmpipe evaluates every unrolled slot, used or not: 88 vs 53 ms of JIT code a frame for
// cel on the 1M-triangle knot, see celInputs).
layout(constant_id = SPEC_LIGHT_SLOTS) const uint LIGHT_SLOTS = MAX_LIGHTS;

// The sum of the lights' diffuse colours (what c is for a white material): the light
// colour that the toon shade colour and MToon's rim are lit by. Constant offsets, as below.
vec3 lightColorSum() {
  uint count = lightCount();
  vec3 sum = vec3(0.0);
  for (uint i = 0u; i < LIGHT_SLOTS; ++i)
    sum += i < count ? lighting.lights[i].diffuse.rgb : vec3(0.0);
  return sum;
}

// Unit vector from an eye-space point to the light; a directional light's is the same
// everywhere, against its direction of travel (the paper's intensity is then -D.N).
vec3 directionToLight(Light light, vec3 eyePosition) {
  vec3 toPosition = normalize(light.eyePosition.xyz - eyePosition);
  return light.type.x == LIGHT_TYPE_DIRECTIONAL ? -light.eyeDirection.xyz : toPosition;
}

#include "shadows.glsl"

// A light's weight in the several-light intensity (celInputs): its brightness.
float lightWeight(Light light) { return dot(light.diffuse.rgb, vec3(0.2126, 0.7152, 0.0722)); }

// 1 for point lights; for spot lights pow(cos(angle to the axis), exponent) inside the
// cone and 0 outside it (the classic OpenGL spot light).
float spotFactor(Light light, vec3 toLight) {
  if (light.type.x != LIGHT_TYPE_SPOT) return 1.0;
  float cosAngle = dot(-toLight, light.eyeDirection.xyz);
  return cosAngle >= light.eyeDirection.w ? pow(max(cosAngle, 0.0), light.spot.x) : 0.0;
}

// Phong illumination of one light, split so that a texture can multiply the diffuse part
// per fragment: diffuseLight is the light's diffuse colour times N.L (times the spot factor),
// rest is ambient + specular, both already times the material's colours.
struct PhongTerms {
  vec3 diffuseLight;
  vec3 rest;
};

PhongTerms phongTerms(vec3 eyePosition, vec3 normal, MaterialUniforms material) {
  PhongTerms terms = PhongTerms(vec3(0.0), vec3(0.0));
  vec3 toViewer = normalize(-eyePosition);  // the eye sits at the origin of eye space
  for (uint i = 0u; i < LIGHT_SLOTS && i < lightCount(); ++i) {
    Light light = lighting.lights[i];
    vec3 toLight = directionToLight(light, eyePosition);
    float spot = spotFactor(light, toLight);
    // A shadowed point gets the light's ambient only (shadows.glsl; 1 without shadows).
    spot *= lightVisibility(i, eyePosition, toLight);
    float diffuseTerm = max(dot(normal, toLight), 0.0);
    // No highlight on faces turned away from the light, or it bleeds around the terminator.
    float specularTerm = diffuseTerm > 0.0
        ? pow(max(dot(reflect(-toLight, normal), toViewer), 0.0), material.params.x)
        : 0.0;
    terms.diffuseLight += light.diffuse.rgb * diffuseTerm * spot;
    terms.rest += light.ambient.rgb * material.ambient.rgb +
                  light.specular.rgb * material.specular.rgb * specularTerm * spot;
  }
  return terms;
}

// The paper's toonify(): ceil(intensity * M) / M. The paper says intensity lies in [0, 1],
// but L.N is negative on faces turned away from the light: clamp to [0, 1] first.
float toonify(float intensity, uint levels) {
  float m = float(levels);
  return ceil(clamp(intensity, 0.0, 1.0) * m) / m;
}

// The paper's cel inputs for one vertex: c = diffuse_light * diffuse_material and
// intensity = L.N with L and N normalized in eye space.
// Several lights (the paper has one): c is the sum of the lights' c, and intensity is the
// mean of their clamped L.N (times their spot factors) weighted by each light's brightness,
// so c * intensity approximates the sum of the lights' c * L.N while c stays constant over
// a material: quantizing the one intensity keeps exactly M flat bands, without the seams
// that stepping each light separately leaves. With one light both reduce to the paper
// exactly: c is 0 + the light's c, and intensity light 0's raw L.N times its spot factor,
// not the weighted mean (not even rounding differs).
// The loop runs over all LIGHT_SLOTS slots (MAX_LIGHTS, or 1 for one light), the unused ones (zero in the UBO) left out by
// selects: a constant trip count lets the compiler unroll it, so every light is read at a
// constant offset. On llvmpipe that is what counts: it runs both sides of every branch and
// every loop at least once (it masks lanes, it never jumps), and reads a UBO at an offset
// that varies, like lights[i] in a loop up to the count, one lane at a time. (CPU time in
// JIT code per frame, LP_NUM_THREADS=2, 1M-triangle knot at 640x360: flat 45 ms; a one-light
// branch before a loop up to the count 336 ms; this 88 ms; one light and no loop 53 ms.)
void celInputs(vec3 eyePosition, vec3 eyeNormal, vec3 materialDiffuse, out vec3 baseColor,
               out float intensity) {
  vec3 normal = normalize(eyeNormal);
  uint count = lightCount();
  baseColor = vec3(0.0);
  float paperIntensity = 0.0;  // light 0's L.N times its spot factor, unclamped
  float weightedSum = 0.0;
  float weights = 0.0;
  for (uint i = 0u; i < LIGHT_SLOTS; ++i) {
    Light light = lighting.lights[i];
    bool used = i < count;
    vec3 toLight = directionToLight(light, eyePosition);
    float lDotN = dot(toLight, normal);
    float spot = spotFactor(light, toLight);
    float weight = lightWeight(light);
    // Shadows: a shadowed point's intensity for this light is 0 before quantization, so
    // a shadow falls into band 0 with the faces turned away (1 without shadows).
    spot *= lightVisibility(i, eyePosition, toLight);
    if (i == 0u) paperIntensity = lDotN * spot;
    baseColor += used ? light.diffuse.rgb * materialDiffuse : vec3(0.0);
    weightedSum += used ? weight * clamp(lDotN, 0.0, 1.0) * spot : 0.0;
    weights += used ? weight : 0.0;
  }
  intensity = count == 1u ? paperIntensity : (weights > 0.0 ? weightedSum / weights : 0.0);
}

#if defined(CELVK_SHADOWS) || defined(CELVK_SHADOW_TERMS)
// celInputs()'s intensity split by light, without shadows: the sum of terms[i] is the
// intensity (light 0's raw L.N with one light, else each light's weighted share). The cel
// pipeline computes these per vertex and, with shadows, weighs each by its light's
// visibility per fragment (celShadowedIntensity), since the shadow edge crosses triangles.
void celLightTerms(vec3 eyePosition, vec3 eyeNormal, out float terms[MAX_LIGHTS]) {
  vec3 normal = normalize(eyeNormal);
  uint count = lightCount();
  float weights = 0.0;
  for (uint i = 0u; i < MAX_LIGHTS; ++i) terms[i] = 0.0;
  for (uint i = 0u; i < LIGHT_SLOTS; ++i) {
    Light light = lighting.lights[i];
    vec3 toLight = directionToLight(light, eyePosition);
    float lDotN = dot(toLight, normal);
    float spot = spotFactor(light, toLight);
    float weight = i < count ? lightWeight(light) : 0.0;
    weights += weight;
    terms[i] = count == 1u ? (i == 0u ? lDotN * spot : 0.0)
                           : weight * clamp(lDotN, 0.0, 1.0) * spot;
  }
  float scale = count == 1u ? 1.0 : (weights > 0.0 ? 1.0 / weights : 0.0);
  for (uint i = 0u; i < LIGHT_SLOTS; ++i) terms[i] *= scale;
}

// The sum of celLightTerms' terms, each times its light's visibility at the eye-space point.
float celShadowedIntensity(float terms[MAX_LIGHTS], vec3 eyePosition) {
  float intensity = 0.0;
  for (uint i = 0u; i < LIGHT_SLOTS; ++i) {
    vec3 toLight = directionToLight(lighting.lights[i], eyePosition);
    intensity += terms[i] * lightVisibility(i, eyePosition, toLight);
  }
  return intensity;
}

#endif

#ifdef CELVK_SHADOWS
// The lights' visibility at the eye-space point, weighted as the intensity weighs them
// (light 0's alone with one light): the shadow debug view, and MToon's shadow factor.
float shadowFraction(vec3 eyePosition) {
  uint count = lightCount();
  float weightedSum = 0.0;
  float weights = 0.0;
  float first = 1.0;
  for (uint i = 0u; i < LIGHT_SLOTS; ++i) {
    Light light = lighting.lights[i];
    float visibility = lightVisibility(i, eyePosition, directionToLight(light, eyePosition));
    float weight = i < count ? lightWeight(light) : 0.0;
    if (i == 0u) first = visibility;
    weightedSum += weight * visibility;
    weights += weight;
  }
  return count == 1u ? first : (weights > 0.0 ? weightedSum / weights : 1.0);
}

#else
// Without shadows every light reaches every point. (The shadow helpers are compiled only
// into the shadow builds: in every other pipeline they would be SPIR-V that lavapipe
// translates, optimizes away and keeps per pipeline, about 15 % more of cel.frag.)
float shadowFraction(vec3 eyePosition) { return 1.0; }
#endif

#endif
