// glTF animation sampling: sampleAnimation against values worked out by hand from the
// formulas of the glTF 2.0 specification's Appendix C (reading animations from files is
// gltf_animation_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "engine/scene/animation.h"
#include "tests/unit/animation_test_support.h"

namespace celvk {
namespace {

using namespace animation_test_support;

// --- sampleAnimation --------------------------------------------------------------------

// Keys at t = 1, 2, 4 with values (0,0,0), (1,2,3), (5,5,5).
std::vector<float> threeKeyTimes() {
  return {1.0f, 2.0f, 4.0f};
}
std::vector<float> threeKeyValues() {
  return {0, 0, 0, 1, 2, 3, 5, 5, 5};
}

TEST(AnimationSample, StepHoldsTheKeyAtOrBeforeTheTime) {
  const AnimationSampler step =
      makeSampler(Interpolation::Step, threeKeyTimes(), threeKeyValues(), 3);
  expectNear(sample(step, 1.5f), {0, 0, 0}, "between keys 0 and 1: key 0");
  expectNear(sample(step, 2.0f), {1, 2, 3}, "exactly at key 1: key 1");
  expectNear(sample(step, 3.999f), {1, 2, 3}, "just before key 2: key 1");
  expectNear(sample(step, 4.0f), {5, 5, 5}, "at the last key");
}

TEST(AnimationSample, LinearInterpolatesEachComponent) {
  const AnimationSampler linear =
      makeSampler(Interpolation::Linear, threeKeyTimes(), threeKeyValues(), 3);
  // (1 - s) v_k + s v_k+1 with s = (t - t_k) / (t_k+1 - t_k).
  // t = 3: s = (3 - 2) / 2 = 0.5, halfway from (1,2,3) to (5,5,5).
  expectNear(sample(linear, 3.0f), {3.0f, 3.5f, 4.0f}, "t = 3");
  // t = 2.5: s = 0.25: (1 + 0.25*4, 2 + 0.25*3, 3 + 0.25*2).
  expectNear(sample(linear, 2.5f), {2.0f, 2.75f, 3.5f}, "t = 2.5");
  // t = 1.25: s = 0.25 of the first segment: 0.25 * (1,2,3).
  expectNear(sample(linear, 1.25f), {0.25f, 0.5f, 0.75f}, "t = 1.25");
  // At a key its value exactly, as Appendix C says.
  EXPECT_EQ(sample(linear, 2.0f), (std::vector<float>{1, 2, 3}));
}

TEST(AnimationSample, ClampsBeforeTheFirstAndAfterTheLastKey) {
  for (const Interpolation interpolation : {Interpolation::Step, Interpolation::Linear}) {
    const AnimationSampler sampler =
        makeSampler(interpolation, threeKeyTimes(), threeKeyValues(), 3);
    EXPECT_EQ(sample(sampler, 0.0f), (std::vector<float>{0, 0, 0}));
    EXPECT_EQ(sample(sampler, -5.0f), (std::vector<float>{0, 0, 0}));
    EXPECT_EQ(sample(sampler, 4.5f), (std::vector<float>{5, 5, 5}));
    EXPECT_EQ(sample(sampler, 1e9f), (std::vector<float>{5, 5, 5}));
    EXPECT_EQ(sample(sampler, std::numeric_limits<float>::quiet_NaN()),
              (std::vector<float>{0, 0, 0}))
        << "a NaN time holds the first key instead of spreading";
  }
}

TEST(AnimationSample, OneKeyIsThatValueAtAnyTime) {
  const AnimationSampler one = makeSampler(Interpolation::Linear, {0.5f}, {7, 8, 9}, 3);
  for (const float t : {-1.0f, 0.0f, 0.5f, 2.0f})
    EXPECT_EQ(sample(one, t), (std::vector<float>{7, 8, 9})) << "t = " << t;
  const AnimationSampler rotation =
      makeSampler(Interpolation::Step, {0.0f}, axisAngle(0, 0, 1, 30), 4);
  EXPECT_EQ(sample(rotation, 3.0f, true), axisAngle(0, 0, 1, 30));
}

TEST(AnimationSample, SlerpFollowsTheArcAtConstantSpeed) {
  // Keys: identity at t = 0, 90 degrees about y at t = 1.
  std::vector<float> values = axisAngle(0, 1, 0, 0);
  const std::vector<float> quarter = axisAngle(0, 1, 0, 90);  // (0, 0.7071068, 0, 0.7071068)
  values.insert(values.end(), quarter.begin(), quarter.end());
  const AnimationSampler sampler = makeSampler(Interpolation::Linear, {0.0f, 1.0f}, values, 4);
  // Halfway: 45 degrees about y = (0, sin 22.5, 0, cos 22.5).
  expectNear(sample(sampler, 0.5f, true), {0.0f, 0.38268343f, 0.0f, 0.92387953f}, "s = 0.5");
  // A quarter of the way: 22.5 degrees = (0, sin 11.25, 0, cos 11.25). A normalized lerp
  // would give (0, 0.1874, 0, 0.9823): this tells slerp from it.
  expectNear(sample(sampler, 0.25f, true), {0.0f, 0.19509032f, 0.0f, 0.98078528f}, "s = 0.25");
}

TEST(AnimationSample, SlerpTakesTheShorterArc) {
  // The second key is -q of 90 degrees about y: the same rotation, the other hemisphere.
  std::vector<float> values = axisAngle(0, 1, 0, 0);
  for (const float c : axisAngle(0, 1, 0, 90)) values.push_back(-c);
  const AnimationSampler sampler = makeSampler(Interpolation::Linear, {0.0f, 1.0f}, values, 4);
  // Still 45 degrees about y halfway (not 135 degrees the long way round).
  expectNear(sample(sampler, 0.5f, true), {0.0f, 0.38268343f, 0.0f, 0.92387953f}, "s = 0.5");
}

TEST(AnimationSample, SlerpOfNearlyEqualKeysStaysFinite) {
  // 2e-4 rad apart (dot = cos 1e-4): sin(angle) ~ 1e-4, the division the fallback avoids.
  std::vector<float> values = axisAngle(1, 0, 0, 0);
  const double degrees = 2e-4 * 180.0 / kPi;
  const std::vector<float> near = axisAngle(1, 0, 0, degrees);
  values.insert(values.end(), near.begin(), near.end());
  values.insert(values.end(), near.begin(), near.end());  // and a third key equal to it
  const AnimationSampler sampler =
      makeSampler(Interpolation::Linear, {0.0f, 1.0f, 2.0f}, values, 4);
  // Halfway: 1e-4 rad about x = (sin 5e-5, 0, 0, cos 5e-5).
  expectNear(sample(sampler, 0.5f, true), {5e-5f, 0.0f, 0.0f, 1.0f}, "s = 0.5", 1e-6f);
  const std::vector<float> equal = sample(sampler, 1.5f, true);
  expectNear(equal, near, "between equal keys");
  for (const float c : equal) EXPECT_TRUE(std::isfinite(c));
}

TEST(AnimationSample, CubicSplineIsTheHermiteOfAppendixC) {
  // Two keys, t = 0 and t = 2 (td = 2). Rows per key: in-tangent a, value v, out-tangent b.
  // a_0 and b_1 are unused by the spline: set to 9s to prove it.
  const AnimationSampler spline = makeSampler(Interpolation::CubicSpline, {0.0f, 2.0f},
                                              {9, 9, 9, /*v0*/ 0, 0, 0, /*b0*/ 1, 0, 0,   //
                                               /*a1*/ 0, 1, 0, /*v1*/ 1, 1, 1, 9, 9, 9},  //
                                              3);
  // p = (2s^3-3s^2+1) v0 + td (s^3-2s^2+s) b0 + (-2s^3+3s^2) v1 + td (s^3-s^2) a1.
  // t = 0.5, s = 0.25: h00 = 0.84375, h10 = 0.140625, h01 = 0.15625, h11 = -0.046875.
  //   x = 2*0.140625*1 + 0.15625 = 0.4375; y = 0.15625 + 2*(-0.046875)*1 = 0.0625; z = 0.15625.
  expectNear(sample(spline, 0.5f), {0.4375f, 0.0625f, 0.15625f}, "t = 0.5");
  // t = 1, s = 0.5: h00 = 0.5, h10 = 0.125, h01 = 0.5, h11 = -0.125.
  //   x = 2*0.125 + 0.5 = 0.75; y = 0.5 - 2*0.125 = 0.25; z = 0.5.
  expectNear(sample(spline, 1.0f), {0.75f, 0.25f, 0.5f}, "t = 1");
  // The keys' values at their times, and clamped outside (values, never tangents).
  EXPECT_EQ(sample(spline, 0.0f), (std::vector<float>{0, 0, 0}));
  EXPECT_EQ(sample(spline, 2.0f), (std::vector<float>{1, 1, 1}));
  EXPECT_EQ(sample(spline, -1.0f), (std::vector<float>{0, 0, 0}));
  EXPECT_EQ(sample(spline, 3.0f), (std::vector<float>{1, 1, 1}));
}

TEST(AnimationSample, CubicSplineRotationIsNormalized) {
  // Identity at t = 0 and 90 degrees about z at t = 1, zero tangents. At s = 0.5 the spline
  // is 0.5 v0 + 0.5 v1 = (0, 0, 0.3535534, 0.8535534), length 0.9238795; normalized, it is
  // (0, 0, 0.3826834, 0.9238795): 45 degrees about z.
  std::vector<float> values = {0, 0, 0, 0};
  for (const float c : axisAngle(0, 0, 1, 0)) values.push_back(c);
  values.insert(values.end(), {0, 0, 0, 0, 0, 0, 0, 0});
  for (const float c : axisAngle(0, 0, 1, 90)) values.push_back(c);
  values.insert(values.end(), {0, 0, 0, 0});
  const AnimationSampler spline = makeSampler(Interpolation::CubicSpline, {0.0f, 1.0f}, values, 4);
  expectNear(sample(spline, 0.5f, true), {0.0f, 0.0f, 0.38268343f, 0.92387953f}, "s = 0.5");
  // Unnormalized it would be 0.9238795 long.
  expectNear(sample(spline, 0.5f, false), {0.0f, 0.0f, 0.35355339f, 0.85355339f}, "as vec4");
}

TEST(AnimationSample, WeightsHaveAnyNumberOfComponents) {
  // Five morph weights, two keys: t = 0 all 0, t = 4 (1, 2, 3, 4, 5). t = 1: s = 0.25.
  const AnimationSampler weights =
      makeSampler(Interpolation::Linear, {0.0f, 4.0f}, {0, 0, 0, 0, 0, 1, 2, 3, 4, 5}, 5);
  expectNear(sample(weights, 1.0f), {0.25f, 0.5f, 0.75f, 1.0f, 1.25f}, "t = 1");
}

TEST(AnimationSample, BinarySearchFindsTheKeyOfALongClip) {
  // 10000 keys a tenth of a second apart, value = key index: linear is then t * 10.
  std::vector<float> times, values;
  for (int k = 0; k < 10000; ++k) {
    times.push_back(static_cast<float>(k) * 0.1f);
    values.push_back(static_cast<float>(k));
  }
  const AnimationSampler clip = makeSampler(Interpolation::Step, times, values, 1);
  // Step: the key at or before t. t = 123.45 lies between keys 1234 and 1235.
  EXPECT_EQ(sample(clip, 123.45f)[0], 1234.0f);
  EXPECT_EQ(sample(clip, times[9998])[0], 9998.0f);
  EXPECT_EQ(sample(clip, times[1])[0], 1.0f);
}

}  // namespace
}  // namespace celvk
