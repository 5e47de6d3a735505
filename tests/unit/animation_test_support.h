// Helpers of the animation tests (animation_test.cpp, gltf_animation_test.cpp, rig_test.cpp):
// building samplers, sampling them into vectors, comparing within a tolerance, and unit
// quaternions by axis and angle.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "engine/scene/animation.h"

namespace celvk::animation_test_support {

inline constexpr float kTolerance = 1e-5f;
inline constexpr double kPi = 3.14159265358979323846;

// sampleAnimation's result as a vector, for EXPECT_NEAR over every component.
inline std::vector<float> sample(const AnimationSampler& sampler, float time,
                                 bool rotation = false) {
  std::vector<float> out(sampler.components, -999.0f);
  sampleAnimation(sampler, time, rotation, out.data());
  return out;
}

inline void expectNear(const std::vector<float>& actual, const std::vector<float>& expected,
                       const std::string& what, float tolerance = kTolerance) {
  ASSERT_EQ(actual.size(), expected.size()) << what;
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_NEAR(actual[i], expected[i], tolerance) << what << ", component " << i;
}

inline AnimationSampler makeSampler(Interpolation interpolation, std::vector<float> times,
                                    std::vector<float> values, std::uint32_t components) {
  AnimationSampler sampler;
  sampler.interpolation = interpolation;
  sampler.times = std::move(times);
  sampler.values = std::move(values);
  sampler.components = components;
  return sampler;
}

// Unit quaternion (x, y, z, w) of `degrees` about the unit axis (x, y, z).
inline std::vector<float> axisAngle(float x, float y, float z, double degrees) {
  const double half = degrees * kPi / 360.0;
  const float s = static_cast<float>(std::sin(half));
  return {x * s, y * s, z * s, static_cast<float>(std::cos(half))};
}

}  // namespace celvk::animation_test_support
