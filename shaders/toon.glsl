// The cel pipelines' quantization with the toon options beyond the paper. Each option is a
// bit of the TOON_FEATURES specialization constant: the branches on it are resolved when
// the pipeline is built, so a pipeline without an option runs exactly the paper's code
// (llvmpipe would otherwise evaluate both sides of a run-time branch).
#ifndef CELVK_TOON_GLSL
#define CELVK_TOON_GLSL

#include "toon_features.glsl"
#include "face_shadow.glsl"

layout(set = SET_FRAME, binding = BINDING_TOON_RAMP) uniform sampler2D toonRamp;
layout(set = SET_FRAME, binding = BINDING_TOON_XTOON) uniform sampler2D xtoonMap;

// toonify() with each of its M steps smoothed over about one pixel. ceil(y) for y =
// intensity * M steps from n to n + 1 at every whole n = 0..M-1; near the nearest such
// edge e the step becomes a ramp of width w = fwidth(y), the change of y from one pixel to
// the next, so the ramp spans one pixel whatever M, mesh or resolution. More than w/2 from
// an edge the result is exactly toonify()'s band. y is not clamped first: a clamped y would
// sit exactly on the edge at 0 over every face turned away from the light.
float toonifySmooth(float intensity, uint levels) {
  float m = float(levels);
  float y = min(intensity, 1.0) * m;
  // fwidth(intensity) * m, not fwidth(y): the same where it matters (y < m), and M comes
  // from a UBO, whose reads GPU-assisted validation wraps in bounds-check branches; a
  // derivative of a value from inside one is undefined (llvmpipe returned garbage).
  float w = max(fwidth(intensity) * m, 1e-4);
  float edge = clamp(round(y), 0.0, m - 1.0);
  return clamp(edge + clamp((y - edge) / w + 0.5, 0.0, 1.0), 0.0, m) / m;
}

// The band factor of a cel pipeline for `intensity`: toonify(), or its smoothed form.
float toonBand(float intensity, uint levels) {
  if (toonFeature(TOON_BAND_AA)) return toonifySmooth(intensity, levels);
  return toonify(intensity, levels);
}

// TOON_RAMP (Lake et al.): the ramp's texel floor(intensity * N) of its N, clamped: what
// nearest sampling at u = intensity picks, so bands stay hard. With TOON_BAND_AA the two
// texels either side of the nearest texel boundary blend over one pixel as toonifySmooth's
// bands do (equal neighbours blend to themselves, so only real colour changes soften).
vec3 toonRampFactor(float intensity) {
  int n = textureSize(toonRamp, 0).x;
  if (!toonFeature(TOON_BAND_AA))
    return texelFetch(toonRamp, ivec2(min(int(clamp(intensity, 0.0, 1.0) * float(n)), n - 1), 0),
                      0)
        .rgb;
  // Not clamped below, as in toonifySmooth: faces turned away stay far from the first edge.
  float x = min(intensity, 1.0) * float(n);
  float w = max(fwidth(intensity) * float(n), 1e-4);  // fwidth of a varying, as toonifySmooth
  float edge = clamp(round(x), 1.0, float(max(n - 1, 1)));
  vec3 below = texelFetch(toonRamp, ivec2(int(edge) - 1, 0), 0).rgb;
  vec3 above = texelFetch(toonRamp, ivec2(min(int(edge), n - 1), 0), 0).rgb;
  return mix(below, above, clamp((x - edge) / w + 0.5, 0.0, 1.0));
}

// TOON_XTOON (Barla et al.): the map sampled at (intensity, 1 - detail), so detail 1 is the
// top row. Depth: Barla's 1 - log(z / near) / log(far / near) of the eye distance z;
// orientation: |N.V|^r. Both are computed and the axis (0 or 1) blends them: no branch on
// a UBO value.
vec3 toonXToonFactor(float intensity, vec3 eyePosition, vec3 eyeNormal) {
  float z = max(-eyePosition.z, 1e-6);
  float depthDetail = 1.0 - log(z / frame.xtoon.y) / log(frame.xtoon.z / frame.xtoon.y);
  float nDotV = abs(dot(normalize(eyeNormal), normalize(-eyePosition)));
  float orientationDetail = pow(max(nDotV, 1e-6), frame.xtoon.w);
  float detail = clamp(mix(depthDetail, orientationDetail, frame.xtoon.x), 0.0, 1.0);
  return texture(xtoonMap, vec2(clamp(intensity, 0.0, 1.0), 1.0 - detail)).rgb;
}

// The band factor of a cel pipeline as a colour: toonBand()'s grey, the ramp's or X-Toon's.
vec3 toonBandColor(float intensity, uint levels, vec3 eyePosition, vec3 eyeNormal) {
  if (toonFeature(TOON_XTOON)) return toonXToonFactor(intensity, eyePosition, eyeNormal);
  if (toonFeature(TOON_RAMP)) return toonRampFactor(intensity);
  return vec3(toonBand(intensity, levels));
}

// 0 below `off`, 1 above `on` (off <= on), linear between; off == on is a hard step. With
// TOON_BAND_AA the ramp widens by a pixel (fwidth), so hard edges are anti-aliased too.
float toonEdge(float value, float off, float on) {
  float pad = toonFeature(TOON_BAND_AA) ? 0.5 * fwidth(value) : 0.0;
  float low = off - pad;
  float high = on + pad;
  return high > low ? clamp((value - low) / (high - low), 0.0, 1.0) : step(on, value);
}

// The toon highlights added after quantization, in eye space: with TOON_SPECULAR a hard
// Blinn-Phong highlight per light (on where N.H >= cos(size): thresholding pow(N.H, n) is
// thresholding N.H, so no exponent), times the light's specular colour, only where the
// light reaches (N.L > 0, inside a spot's cone); with TOON_RIM the rim colour where
// N.V < width. Lights are read at constant offsets as in celInputs (lighting.glsl).
vec3 toonHighlights(vec3 eyePosition, vec3 eyeNormal) {
  vec3 result = vec3(0.0);
  if (!toonFeature(TOON_SPECULAR) && !toonFeature(TOON_RIM)) return result;
  vec3 normal = normalize(eyeNormal);
  vec3 toViewer = normalize(-eyePosition);  // the eye sits at the origin of eye space
  if (toonFeature(TOON_SPECULAR)) {
    uint count = lightCount();
    for (uint i = 0u; i < LIGHT_SLOTS; ++i) {
      Light light = lighting.lights[i];
      vec3 toLight = directionToLight(light, eyePosition);
      float on = toonEdge(dot(normal, normalize(toLight + toViewer)), frame.toonSpecularShape.y,
                          frame.toonSpecularShape.x);
      bool reached = i < count && dot(normal, toLight) > 0.0 && spotFactor(light, toLight) > 0.0;
      on *= lightVisibility(i, eyePosition, toLight);  // none in the light's shadow
      result += reached ? on * light.specular.rgb * frame.toonSpecularColor.rgb : vec3(0.0);
    }
  }
  if (toonFeature(TOON_RIM)) {
    float width = frame.rim.a;
    result += toonEdge(1.0 - max(dot(normal, toViewer), 0.0), 1.0 - width, 1.0 - width) *
              frame.rim.rgb;
  }
  return result;
}

// MToon's matcap coordinates for the eye-space normal seen from `toViewer` (unit): the
// normal in a frame that faces the viewer and keeps the eye's up, v downwards as glTF's
// textures are (VRMC_materials_mtoon-1.0, "MatCap").
vec2 mtoonMatcapUv(vec3 normal, vec3 toViewer) {
  vec3 side = vec3(toViewer.z, 0.0, -toViewer.x);
  side = dot(side, side) > 1e-12 ? normalize(side) : vec3(1.0, 0.0, 0.0);
  const vec3 up = cross(toViewer, side);
  return vec2(dot(side, normal), -dot(up, normal)) * 0.495 + 0.5;
}

// The shade texel of a toon pipeline's shade term: an MToon material's shade multiply
// texture (white without one: its shade colour alone, as MToon has it), else the base
// colour texture's `baseTexel`, which the shade option multiplies.
vec3 toonShadeTexel(uint material, vec4 texcoords, vec3 baseTexel) {
  if (!toonFeature(TOON_MTOON)) return baseTexel;
  return mix(baseTexel, materialTexel(MATERIAL_TEXTURE_SHADE_MULTIPLY, texcoords).rgb,
             toonMaterials.items[material].mtoon.x);
}

// The colour of a cel pipeline before its highlights, for the lit colour c (lights x
// diffuse x texture) and `shade`, the same with the shade colour for the diffuse. The paper:
// c * band. TOON_SHADE: mix(shade, c, band). TOON_MTOON: an MToon material's band is
// MToon's linearstep(-1 + toony, 1 - toony, N.L + shift) (toonEdge, so band AA widens a
// hard step too), the shift being its factor plus the shading shift texture's red times its
// scale; its rim, the matcap (matcap factor x texture) plus the parametric rim
// (saturate(1 - N.V + lift)^power x rim colour), times the rim multiply texture and
// mix(1, the lights' colour, rimLightingMix), is added. M does not apply to them.
// `unshadowedIntensity` is `intensity` before the shadows' visibility (the same without
// shadows): MToon's band is of N.L + shift, then times the visibility, as MToon does.
vec3 toonColor(vec3 lit, vec3 shade, float intensity, float unshadowedIntensity, uint levels,
               vec3 eyePosition, vec3 eyeNormal, uint material, vec4 texcoords) {
  vec3 band = toonBandColor(intensity, levels, eyePosition, eyeNormal);
  if (!toonFeature(TOON_SHADE) && !toonFeature(TOON_MTOON)) return lit * band;
  if (!toonFeature(TOON_MTOON)) return mix(shade, lit, band);
  ToonMaterialUniforms toon = toonMaterials.items[material];
  float isMToon = toon.mtoon.x;
  float toony = toon.mtoon.z;
  float shift = toon.mtoon.y +
                materialTexel(MATERIAL_TEXTURE_SHADING_SHIFT, texcoords).r * textureSet.mtoon.x;
  // In a shadow MToon's band is 0 whatever the shift (MToon multiplies it by the shadow).
  float mtoonBand =
      toonEdge(unshadowedIntensity + shift, -1.0 + toony, 1.0 - toony) * shadowFraction(eyePosition);
  // A face-shadow material's band is its verdict (`intensity`, shadows in it): no shift.
  if (faceShadowBuilt() && faceShadowMaterial(material)) mtoonBand = clamp(intensity, 0.0, 1.0);
  band = mix(band, vec3(mtoonBand), isMToon);
  vec3 normal = normalize(eyeNormal);
  vec3 toViewer = normalize(-eyePosition);
  float nDotV = dot(normal, toViewer);
  float fresnel = pow(clamp(1.0 - nDotV + toon.mtoonOutline.x, 0.0, 1.0), toon.mtoonRim.a);
  // Derivatives of the coordinates before the transform, from varyings (texcoordsOf()).
  const vec2 matcapUv = mtoonMatcapUv(normal, toViewer);
  vec3 matcap = textureSet.matcap.rgb * sampleSlot(materialTextures[MATERIAL_TEXTURE_MATCAP],
                                                   MATERIAL_TEXTURE_MATCAP, matcapUv,
                                                   dFdx(matcapUv), dFdy(matcapUv))
                                            .rgb;
  vec3 rim = (matcap + toon.mtoonRim.rgb * fresnel) *
             materialTexel(MATERIAL_TEXTURE_RIM_MULTIPLY, texcoords).rgb *
             mix(vec3(1.0), lightColorSum(), toon.mtoon.w);
  return mix(shade, lit, band) + rim * isMToon;
}

uint toonDebugView() { return (TOON_FEATURES & TOON_DEBUG_MASK) >> TOON_DEBUG_SHIFT; }

// The debug view's colour (toonDebugView() != 0) for a cel pipeline's intensity, eye
// position and normal. Depth runs from the near plane (white) to the far (black), both read
// back from the projection: Vulkan 0..1 depth, P[2][2] = f / (n - f), P[3][2] = n f / (n - f).
vec3 toonDebugColor(float intensity, vec3 eyePosition, vec3 eyeNormal, uint levels) {
  uint view = toonDebugView();
  if (view == TOON_DEBUG_NORMALS) return normalize(eyeNormal) * 0.5 + 0.5;
  if (view == TOON_DEBUG_N_DOT_L) return vec3(clamp(intensity, 0.0, 1.0));
  if (view == TOON_DEBUG_BAND) return vec3(toonify(intensity, levels));
  if (view == TOON_DEBUG_SHADOW) return vec3(shadowFraction(eyePosition));
  float p22 = frame.projection[2][2], p32 = frame.projection[3][2];
  float near = p32 / p22, far = p32 / (p22 + 1.0);
  return vec3(clamp((far + eyePosition.z) / (far - near), 0.0, 1.0));
}

#endif
