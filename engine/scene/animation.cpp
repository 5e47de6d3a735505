// Keyframe sampling by the glTF 2.0 specification's Appendix C ("Interpolation"). Called
// per channel per frame: a binary search for the key, then arithmetic straight into the
// caller's array; nothing is allocated, whatever the component count (morph weights can be
// dozens of floats).
#include "engine/scene/animation.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace celvk {
namespace {

// Above this |dot| of two keys (an angle a under 0.032 rad between them as 4-vectors, a
// 3.6 degree turn) slerp divides by sin(a) -> 0, with a from acos of a dot rounded to float;
// a normalized lerp there is within 1e-6 rad of the true slerp. Appendix C allows it: "when
// a is close to zero, spherical linear interpolation turns into regular linear
// interpolation", and implementations MAY approximate.
constexpr float kSlerpLerpCosine = 0.9995f;

// Where key `key`'s value row starts in sampler.values: CUBICSPLINE stores in-tangent,
// value, out-tangent per key; the others the value alone.
const float* valueRow(const AnimationSampler& sampler, std::size_t key) {
  const bool cubic = sampler.interpolation == Interpolation::CubicSpline;
  const std::size_t row = cubic ? 3 * key + 1 : key;
  return sampler.values.data() + row * sampler.components;
}

void copyRow(const float* row, std::uint32_t components, float* out) {
  std::copy(row, row + components, out);
}

// Scales the quaternion to unit length; a zero one (only a cubic spline with perverse
// tangents can produce it between unit keys) becomes `fallback` instead.
void normalizeQuaternion(float* q, const float* fallback) {
  const float length = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!(length > 0.0f) || !std::isfinite(length)) {
    copyRow(fallback, 4, q);
    return;
  }
  for (int i = 0; i < 4; ++i) q[i] /= length;
}

// Appendix C's spherical linear interpolation of unit quaternions, the shorter way round:
// q and -q are the same rotation, so when the keys' dot is negative b enters negated.
void slerp(const float* a, const float* b, float u, float* out) {
  float dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const float sign = dot < 0.0f ? -1.0f : 1.0f;
  dot *= sign;
  float wa = 1.0f - u, wb = u;
  if (dot < kSlerpLerpCosine) {
    const float angle = std::acos(dot);
    const float sinAngle = std::sin(angle);
    wa = std::sin(wa * angle) / sinAngle;
    wb = std::sin(wb * angle) / sinAngle;
  }
  for (int i = 0; i < 4; ++i) out[i] = wa * a[i] + wb * sign * b[i];
  normalizeQuaternion(out, a);  // slerp of unit keys is unit already; lerp is not
}

// The Hermite spline of Appendix C between keys k and k + 1, with s in [0, 1) and
// td = t_k+1 - t_k (the tangents are per second, hence the scaling by td).
void cubicSpline(const AnimationSampler& sampler, std::size_t k, float s, float td, float* out) {
  const std::size_t c = sampler.components;
  const float* vk = valueRow(sampler, k);
  const float* bk = vk + c;  // out-tangent of key k
  const float* vk1 = valueRow(sampler, k + 1);
  const float* ak1 = vk1 - c;  // in-tangent of key k + 1
  const float s2 = s * s, s3 = s2 * s;
  const float hv0 = 2.0f * s3 - 3.0f * s2 + 1.0f;
  const float hb0 = td * (s3 - 2.0f * s2 + s);
  const float hv1 = -2.0f * s3 + 3.0f * s2;
  const float ha1 = td * (s3 - s2);
  for (std::size_t i = 0; i < c; ++i)
    out[i] = hv0 * vk[i] + hb0 * bk[i] + hv1 * vk1[i] + ha1 * ak1[i];
}

}  // namespace

void sampleAnimation(const AnimationSampler& sampler, float time, bool rotation, float* out) {
  const std::vector<float>& times = sampler.times;
  const std::uint32_t components = sampler.components;
  // Clamped at both ends (section 3.11: outside the input range the output is that of the
  // nearest end). `!(time > first)` also sends a NaN time to the first key.
  if (times.size() == 1 || !(time > times.front())) {
    copyRow(valueRow(sampler, 0), components, out);
    return;
  }
  if (time >= times.back()) {
    copyRow(valueRow(sampler, times.size() - 1), components, out);
    return;
  }
  // The last key at or before `time`: times[k] <= time < times[k + 1], k <= size - 2.
  const std::size_t k =
      static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), time) - times.begin()) -
      1;
  // Appendix C: a requested time that is a key's time takes that key's value as it is.
  if (time == times[k]) {
    copyRow(valueRow(sampler, k), components, out);
    return;
  }
  const float td = times[k + 1] - times[k];
  const float s = (time - times[k]) / td;  // td > 0: the loader checked the keys increase

  switch (sampler.interpolation) {
    case Interpolation::Step:
      copyRow(valueRow(sampler, k), components, out);
      return;
    case Interpolation::Linear: {
      const float* a = valueRow(sampler, k);
      const float* b = valueRow(sampler, k + 1);
      if (rotation) {
        slerp(a, b, s, out);
      } else {
        for (std::uint32_t i = 0; i < components; ++i) out[i] = (1.0f - s) * a[i] + s * b[i];
      }
      return;
    }
    case Interpolation::CubicSpline:
      cubicSpline(sampler, k, s, td, out);
      // The spline of unit quaternions is not unit: the specification normalizes after.
      if (rotation) normalizeQuaternion(out, valueRow(sampler, k));
      return;
  }
}

}  // namespace celvk
