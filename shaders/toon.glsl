// The cel pipelines' quantization with the toon options beyond the paper. Each option is a
// bit of the TOON_FEATURES specialization constant: the branches on it are resolved when
// the pipeline is built, so a pipeline without an option runs exactly the paper's code
// (llvmpipe would otherwise evaluate both sides of a run-time branch).
#ifndef CELVK_TOON_GLSL
#define CELVK_TOON_GLSL

layout(constant_id = SPEC_TOON_FEATURES) const uint TOON_FEATURES = 0u;

bool toonFeature(uint bit) { return (TOON_FEATURES & bit) != 0u; }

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

uint toonDebugView() { return (TOON_FEATURES & TOON_DEBUG_MASK) >> TOON_DEBUG_SHIFT; }

// The debug view's colour (toonDebugView() != 0) for a cel pipeline's intensity, eye
// position and normal. Depth runs from the near plane (white) to the far (black), both read
// back from the projection: Vulkan 0..1 depth, P[2][2] = f / (n - f), P[3][2] = n f / (n - f).
vec3 toonDebugColor(float intensity, vec3 eyePosition, vec3 eyeNormal, uint levels) {
  uint view = toonDebugView();
  if (view == TOON_DEBUG_NORMALS) return normalize(eyeNormal) * 0.5 + 0.5;
  if (view == TOON_DEBUG_N_DOT_L) return vec3(clamp(intensity, 0.0, 1.0));
  if (view == TOON_DEBUG_BAND) return vec3(toonify(intensity, levels));
  float p22 = frame.projection[2][2], p32 = frame.projection[3][2];
  float near = p32 / p22, far = p32 / (p22 + 1.0);
  return vec3(clamp((far + eyePosition.z) / (far - near), 0.0, 1.0));
}

#endif
