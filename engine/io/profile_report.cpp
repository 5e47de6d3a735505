// JSON through nlohmann::ordered_json (keys in the order written), CSV through io/csv.
#include "engine/io/profile_report.h"

#include <algorithm>
#include <cctype>

#include <nlohmann/json.hpp>

#include "engine/core/atomic_file.h"
#include "engine/core/check.h"
#include "engine/io/csv.h"

namespace celvk {
namespace {

constexpr int kFormatVersion = 1;

nlohmann::ordered_json summaryJson(const TimingSeries& series) {
  return {{"clock", series.clock},     {"count", series.summary.count},
          {"min", series.summary.min}, {"median", series.summary.median},
          {"p95", series.summary.p95}, {"mean", series.summary.mean},
          {"samples", series.samples}};
}

const std::vector<std::string>& csvColumns() {
  static const std::vector<std::string> columns = {"series",
                                                   "clock",
                                                   "unit",
                                                   "count",
                                                   "min",
                                                   "median",
                                                   "p95",
                                                   "mean",
                                                   "device",
                                                   "driver",
                                                   "driver_info",
                                                   "driver_version",
                                                   "lp_num_threads",
                                                   "width",
                                                   "height",
                                                   "triangles",
                                                   "model",
                                                   "pipeline",
                                                   "levels",
                                                   "toon",
                                                   "outline",
                                                   "outline_width",
                                                   "frames",
                                                   "warmup",
                                                   "frames_in_flight",
                                                   "readback",
                                                   "gpu_timestamps"};
  return columns;
}

std::string outlineText(const ProfileSettings& settings) {
  return settings.outlineEnabled ? "on" : "off";
}

}  // namespace

std::optional<ProfileFormat> profileFormatFor(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".json") return ProfileFormat::Json;
  if (extension == ".csv") return ProfileFormat::Csv;
  return std::nullopt;
}

std::string profileJson(const ProfileReport& report) {
  const ProfileSettings& s = report.settings;
  nlohmann::ordered_json timings = nlohmann::ordered_json::object();
  for (const TimingSeries& series : report.series) timings[series.name] = summaryJson(series);
  const nlohmann::ordered_json document = {
      {"celvk_profile", kFormatVersion},
      {"device",
       {{"name", s.device},
        {"driver_name", s.driverName},
        {"driver_info", s.driverInfo},
        {"driver_version", s.driverVersion},
        {"api_version", s.apiVersion}}},
      {"environment",
       {{"LP_NUM_THREADS", s.lpNumThreads.empty() ? nlohmann::ordered_json(nullptr)
                                                  : nlohmann::ordered_json(s.lpNumThreads)}}},
      {"settings",
       {{"width", s.width},
        {"height", s.height},
        {"triangles", s.triangles},
        {"model", s.model},
        {"pipeline", s.pipeline},
        {"levels", s.levels},
        {"toon", s.toon},
        {"outline",
         {{"enabled", s.outlineEnabled},
          {"width", s.outlineWidth},
          {"color", s.outlineColor},
          {"depth_threshold", s.outlineDepthThreshold},
          {"normal_threshold", s.outlineNormalThreshold},
          {"grazing", s.outlineGrazing},
          {"mask", s.outlineMask},
          {"mode", s.outlineMode},
          {"width_units", s.outlineWidthUnits}}},
        {"frames", s.frames},
        {"warmup", s.warmup},
        {"frames_in_flight", s.framesInFlight},
        {"readback", s.readback}}},
      {"timestamps",
       {{"supported", s.gpuTimestamps},
        {"valid_bits", s.timestampValidBits},
        {"period_ns", s.timestampPeriodNs}}},
      {"unit", "ms"},
      {"timings", timings}};
  return document.dump(2) + "\n";
}

std::string profileCsv(const ProfileReport& report) {
  const ProfileSettings& s = report.settings;
  std::string text = csvRow(csvColumns());
  for (const TimingSeries& series : report.series) {
    text += csvRow({series.name,
                    series.clock,
                    "ms",
                    std::to_string(series.summary.count),
                    formatNumber(series.summary.min),
                    formatNumber(series.summary.median),
                    formatNumber(series.summary.p95),
                    formatNumber(series.summary.mean),
                    s.device,
                    s.driverName,
                    s.driverInfo,
                    s.driverVersion,
                    s.lpNumThreads,
                    std::to_string(s.width),
                    std::to_string(s.height),
                    std::to_string(s.triangles),
                    s.model,
                    s.pipeline,
                    std::to_string(s.levels),
                    s.toon,
                    outlineText(s),
                    s.outlineEnabled ? formatNumber(s.outlineWidth, 1) : std::string(),
                    std::to_string(s.frames),
                    std::to_string(s.warmup),
                    std::to_string(s.framesInFlight),
                    s.readback,
                    s.gpuTimestamps ? "yes" : "no"});
  }
  return text;
}

void writeProfile(const std::filesystem::path& path, const ProfileReport& report) {
  const std::optional<ProfileFormat> format = profileFormatFor(path);
  if (!format)
    throw Error("cannot write " + path.string() + ": a profile is a .json or a .csv file");
  writeFileAtomically(path,
                      *format == ProfileFormat::Json ? profileJson(report) : profileCsv(report));
}

}  // namespace celvk
