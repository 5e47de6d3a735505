// Unit tests for the profiling arithmetic and its files: order statistics, the power-law
// fit, timestamp masking, CSV quoting, and the profile report as valid, complete JSON and
// CSV written whole or not at all. Pure CPU; no test here times anything.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/core/atomic_file.h"
#include "engine/core/check.h"
#include "engine/core/timing_stats.h"
#include "engine/io/csv.h"
#include "engine/io/profile_report.h"
#include "engine/render/gpu_profiler.h"

namespace celvk {
namespace {

std::string slurp(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

// A fresh, empty folder per test under the system's temporary folder.
class TempFolder {
 public:
  TempFolder() {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    path_ = std::filesystem::temp_directory_path() /
            ("celvk-unit-" + name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempFolder() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }
  std::size_t entries() const {
    return std::size_t(std::distance(std::filesystem::directory_iterator(path_), {}));
  }

 private:
  std::filesystem::path path_;
};

TEST(TimingStats, EmptyWindowHasNoSamples) {
  const TimingSummary summary = summarize({});
  EXPECT_EQ(summary.count, 0u);
  EXPECT_EQ(summary.min, 0.0);
  EXPECT_EQ(summary.mean, 0.0);
}

TEST(TimingStats, OneSampleIsEveryStatistic) {
  const std::vector<double> samples{2.5};
  const TimingSummary summary = summarize(samples);
  EXPECT_EQ(summary.count, 1u);
  EXPECT_EQ(summary.min, 2.5);
  EXPECT_EQ(summary.median, 2.5);
  EXPECT_EQ(summary.p95, 2.5);
  EXPECT_EQ(summary.mean, 2.5);
}

TEST(TimingStats, OddAndEvenMedians) {
  const std::vector<double> odd{5.0, 1.0, 3.0};
  EXPECT_EQ(summarize(odd).median, 3.0);
  const std::vector<double> even{4.0, 1.0, 3.0, 2.0};
  EXPECT_EQ(summarize(even).median, 2.5);
  EXPECT_EQ(summarize(even).min, 1.0);
  EXPECT_EQ(summarize(even).mean, 2.5);
}

TEST(TimingStats, P95IsTheNearestRank) {
  // 1..20: ceil(0.95 * 20) = 19th smallest.
  std::vector<double> twenty;
  for (int i = 20; i >= 1; --i) twenty.push_back(double(i));
  EXPECT_EQ(summarize(twenty).p95, 19.0);
  // 1..100: the 95th.
  std::vector<double> hundred;
  for (int i = 1; i <= 100; ++i) hundred.push_back(double(i));
  EXPECT_EQ(summarize(hundred).p95, 95.0);
  // 1..10: ceil(9.5) = 10th, the largest.
  std::vector<double> ten;
  for (int i = 1; i <= 10; ++i) ten.push_back(double(i));
  EXPECT_EQ(summarize(ten).p95, 10.0);
}

TEST(TimingStats, PowerLawExponentOfExactLaws) {
  const std::vector<double> x{1e3, 1e4, 1e5, 1e6};
  std::vector<double> linear, root, constant;
  for (double v : x) {
    linear.push_back(3.0 * v);
    root.push_back(std::sqrt(v));
    constant.push_back(7.0);
  }
  EXPECT_NEAR(powerLawExponent(x, linear), 1.0, 1e-12);
  EXPECT_NEAR(powerLawExponent(x, root), 0.5, 1e-12);
  EXPECT_NEAR(powerLawExponent(x, constant), 0.0, 1e-12);
}

TEST(TimingStats, PowerLawNeedsTwoDistinctX) {
  const std::vector<double> one{5.0};
  EXPECT_EQ(powerLawExponent(one, one), 0.0);
  const std::vector<double> same{2.0, 2.0};
  const std::vector<double> y{1.0, 3.0};
  EXPECT_EQ(powerLawExponent(same, y), 0.0);
}

TEST(Timestamps, DeltaIsMaskedToTheValidBits) {
  EXPECT_EQ(timestampTicks(100, 250, 64), 150u);
  // A 32-bit counter that wrapped between the two timestamps.
  EXPECT_EQ(timestampTicks(0xFFFFFFF0u, 0x10u, 32), 0x20u);
  // Bits above validBits are garbage and must not count.
  EXPECT_EQ(timestampTicks(0xAB00000000000005ull, 0xCD00000000000009ull, 36), 4u);
  EXPECT_EQ(timestampTicks(0, ~0ull, 64), ~0ull);
}

TEST(Timestamps, PassTableMatchesTheEnum) {
  for (std::size_t i = 0; i < kPasses.size(); ++i)
    EXPECT_EQ(static_cast<std::size_t>(kPasses[i].pass), i) << kPasses[i].name;
  EXPECT_EQ(passName(Pass::Frame), "frame");
  EXPECT_EQ(passName(Pass::Scene), "scene");
  EXPECT_EQ(passName(Pass::Readback), "readback");
}

TEST(Csv, QuotesOnlyWhatNeedsIt) {
  EXPECT_EQ(csvField("plain"), "plain");
  EXPECT_EQ(csvField("llvmpipe (LLVM 15, 256 bits)"), "\"llvmpipe (LLVM 15, 256 bits)\"");
  EXPECT_EQ(csvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csvRow({"a", "b,c", ""}), "a,\"b,c\",\n");
}

TEST(Csv, ParsesWhatItWrites) {
  const std::vector<std::string> fields{"x", "a,b", "q\"uote", "line\nbreak", ""};
  const auto rows = parseCsv(csvRow(fields) + csvRow({"1", "2", "3", "4", "5"}));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0], fields);
  EXPECT_EQ(rows[1].size(), 5u);
  EXPECT_THROW(parseCsv("\"open"), Error);
}

ProfileReport sampleReport() {
  ProfileReport report;
  report.settings = {.device = "llvmpipe (LLVM 15.0.6, 256 bits)",
                     .driverName = "llvmpipe",
                     .driverInfo = "Mesa 22.3.6 (LLVM 15.0.6)",
                     .driverVersion = "0.0.1",
                     .apiVersion = "1.3.230",
                     .lpNumThreads = "2",
                     .width = 640,
                     .height = 360,
                     .triangles = 98304,
                     .model = "builtin:knot",
                     .pipeline = "cel",
                     .levels = 4,
                     .toon = "shade+ramp",
                     .outlineEnabled = true,
                     .outlineWidth = 2.0f,
                     .outlineDepthThreshold = 0.05f,
                     .outlineNormalThreshold = 1.2f,
                     .outlineGrazing = 1.0f,
                     .frames = 3,
                     .warmup = 1,
                     .framesInFlight = 2,
                     .readback = "every frame",
                     .gpuTimestamps = true,
                     .timestampValidBits = 64,
                     .timestampPeriodNs = 1.0};
  for (const char* name : {"frame", "scene", "readback"}) {
    TimingSeries series{.name = name, .clock = "gpu", .samples = {3.0, 1.0, 2.0}};
    series.summary = summarize(series.samples);
    report.series.push_back(series);
  }
  TimingSeries cpu{.name = "cpu", .clock = "cpu", .samples = {0.1, 0.2, 0.3}};
  cpu.summary = summarize(cpu.samples);
  report.series.push_back(cpu);
  return report;
}

TEST(ProfileReport, FormatComesFromTheExtension) {
  EXPECT_EQ(profileFormatFor("a/b.json"), ProfileFormat::Json);
  EXPECT_EQ(profileFormatFor("b.CSV"), ProfileFormat::Csv);
  EXPECT_FALSE(profileFormatFor("b.txt"));
  EXPECT_FALSE(profileFormatFor("json"));
}

TEST(ProfileReport, JsonIsValidAndComplete) {
  const nlohmann::json parsed = nlohmann::json::parse(profileJson(sampleReport()));
  EXPECT_EQ(parsed["device"]["name"], "llvmpipe (LLVM 15.0.6, 256 bits)");
  EXPECT_EQ(parsed["device"]["driver_info"], "Mesa 22.3.6 (LLVM 15.0.6)");
  EXPECT_TRUE(parsed["device"].contains("driver_version"));
  EXPECT_EQ(parsed["environment"]["LP_NUM_THREADS"], "2");
  const nlohmann::json& settings = parsed["settings"];
  EXPECT_EQ(settings["width"], 640);
  EXPECT_EQ(settings["height"], 360);
  EXPECT_EQ(settings["triangles"], 98304);
  EXPECT_EQ(settings["pipeline"], "cel");
  EXPECT_EQ(settings["levels"], 4);
  EXPECT_EQ(settings["toon"], "shade+ramp");
  const nlohmann::json& outline = settings["outline"];
  EXPECT_EQ(outline["enabled"], true);
  EXPECT_EQ(outline["width"], 2.0);
  EXPECT_EQ(outline["color"].size(), 3u);
  for (const char* key : {"depth_threshold", "normal_threshold", "grazing", "mask"})
    EXPECT_TRUE(outline.contains(key)) << key;
  EXPECT_EQ(parsed["timestamps"]["supported"], true);
  for (const char* name : {"frame", "scene", "readback", "cpu"}) {
    SCOPED_TRACE(name);
    const nlohmann::json& series = parsed["timings"][name];
    for (const char* key : {"clock", "count", "min", "median", "p95", "mean", "samples"})
      EXPECT_TRUE(series.contains(key)) << key;
    EXPECT_EQ(series["count"], 3);
    EXPECT_EQ(series["samples"].size(), 3u);
  }
  EXPECT_EQ(parsed["timings"]["scene"]["median"], 2.0);
  EXPECT_EQ(parsed["timings"]["cpu"]["clock"], "cpu");
}

TEST(ProfileReport, UnsetThreadCountIsNull) {
  ProfileReport report = sampleReport();
  report.settings.lpNumThreads.clear();
  const nlohmann::json parsed = nlohmann::json::parse(profileJson(report));
  EXPECT_TRUE(parsed["environment"]["LP_NUM_THREADS"].is_null());
}

TEST(ProfileReport, CsvIsValidAndComplete) {
  const auto rows = parseCsv(profileCsv(sampleReport()));
  ASSERT_EQ(rows.size(), 5u);  // header + 4 series
  const std::vector<std::string>& header = rows[0];
  for (const char* column : {"series", "count", "min", "median", "p95", "mean", "device",
                             "driver_info", "lp_num_threads", "width", "height", "triangles",
                             "pipeline", "levels", "toon", "outline", "outline_width"})
    EXPECT_NE(std::find(header.begin(), header.end(), column), header.end()) << column;
  auto column = [&](const char* name) {
    return std::size_t(std::find(header.begin(), header.end(), name) - header.begin());
  };
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), header.size()) << "row " << i;
    EXPECT_EQ(rows[i][column("device")], "llvmpipe (LLVM 15.0.6, 256 bits)");
    EXPECT_EQ(rows[i][column("lp_num_threads")], "2");
    EXPECT_EQ(rows[i][column("width")], "640");
    EXPECT_EQ(rows[i][column("count")], "3");
    EXPECT_EQ(rows[i][column("toon")], "shade+ramp");
    EXPECT_EQ(rows[i][column("outline")], "on");
    EXPECT_EQ(rows[i][column("outline_width")], "2.0");
  }
  EXPECT_EQ(rows[1][column("series")], "frame");
  EXPECT_EQ(rows[4][column("series")], "cpu");
  EXPECT_EQ(rows[2][column("median")], "2.0000");
}

TEST(ProfileReport, WritesWholeFilesOnly) {
  const TempFolder folder;
  const std::filesystem::path jsonFile = folder.path() / "p.json";
  writeProfile(jsonFile, sampleReport());
  EXPECT_TRUE(nlohmann::json::parse(slurp(jsonFile)).is_object());
  const std::filesystem::path csv = folder.path() / "p.csv";
  writeProfile(csv, sampleReport());
  EXPECT_EQ(parseCsv(slurp(csv)).size(), 5u);
  EXPECT_EQ(folder.entries(), 2u) << "a temporary file was left behind";

  EXPECT_THROW(writeProfile(folder.path() / "p.txt", sampleReport()), Error);
  EXPECT_THROW(writeProfile(folder.path() / "missing" / "p.json", sampleReport()), Error);
  EXPECT_EQ(folder.entries(), 2u);
}

TEST(AtomicFile, ReplacesTheTargetWhole) {
  const TempFolder folder;
  const std::filesystem::path target = folder.path() / "t.txt";
  writeFileAtomically(target, "first");
  writeFileAtomically(target, "second");
  EXPECT_EQ(slurp(target), "second");
  EXPECT_EQ(folder.entries(), 1u);
  try {
    writeFileAtomically(folder.path() / "no" / "t.txt", "x");
    FAIL() << "wrote into a missing folder";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("t.txt"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace celvk
