// The profile celvk-render writes with --profile: what was measured (device, driver,
// LP_NUM_THREADS, resolution, triangles, pipeline, M, outline) and the statistics of every
// timed series, as JSON or CSV chosen by the file's extension. Plain data in, a file out.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/timing_stats.h"

namespace celvk {

struct ProfileSettings {
  std::string device;  // the Vulkan device name
  std::string driverName;
  std::string driverInfo;
  std::string driverVersion;
  std::string apiVersion;
  std::string lpNumThreads;  // LP_NUM_THREADS as set, empty when unset
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::uint64_t triangles = 0;
  std::string model;
  std::string pipeline;
  std::uint32_t levels = 0;  // M
  // The toon features beyond the paper's bands (scene/toon.h toonFeatureNames), "none" for
  // the paper's shader; "" where the pipeline takes no toon options.
  std::string toon;
  // The outline pass's settings (render/outline_pass.h), as plain numbers.
  bool outlineEnabled = false;
  float outlineWidth = 0.0f;  // pixels
  std::array<float, 3> outlineColor{};
  float outlineDepthThreshold = 0.0f;
  float outlineNormalThreshold = 0.0f;
  float outlineGrazing = 0.0f;
  bool outlineMask = false;
  std::string outlineMode = "sobel";         // "sobel" or "hull"
  std::string outlineWidthUnits = "pixels";  // "pixels" or "world" (then outlineWidth is world)
  std::uint32_t frames = 0;                  // measured, after the warm-up
  std::uint32_t warmup = 0;
  std::uint32_t framesInFlight = 0;
  std::string readback;  // "every frame", "last frame" or "none"
  bool gpuTimestamps = false;
  std::uint32_t timestampValidBits = 0;
  double timestampPeriodNs = 0.0;
};

struct ProfileReport {
  ProfileSettings settings;
  std::vector<TimingSeries> series;  // GPU passes in frame order, then "cpu"
};

enum class ProfileFormat { Json, Csv };

// By extension, case-insensitive: .json or .csv; std::nullopt for anything else.
std::optional<ProfileFormat> profileFormatFor(const std::filesystem::path& path);

std::string profileJson(const ProfileReport& report);
// One row per series; every row repeats the settings so rows stand alone when concatenated.
std::string profileCsv(const ProfileReport& report);

// Writes whole or not at all; throws celvk::Error naming the file (or the bad extension).
void writeProfile(const std::filesystem::path& path, const ProfileReport& report);

}  // namespace celvk
