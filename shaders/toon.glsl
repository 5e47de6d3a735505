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
  float w = max(fwidth(y), 1e-4);
  float edge = clamp(round(y), 0.0, m - 1.0);
  return clamp(edge + clamp((y - edge) / w + 0.5, 0.0, 1.0), 0.0, m) / m;
}

// The band factor of a cel pipeline for `intensity`: toonify(), or its smoothed form.
float toonBand(float intensity, uint levels) {
  if (toonFeature(TOON_BAND_AA)) return toonifySmooth(intensity, levels);
  return toonify(intensity, levels);
}

#endif
