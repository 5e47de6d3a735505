// Unit tests for celvk-bench without a GPU: its flags and their errors, the analysis on
// synthetic measurements with known ratios and exponents, and the CSV and SVG it writes.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "apps/bench/bench_analysis.h"
#include "apps/bench/bench_options.h"
#include "apps/bench/bench_report.h"
#include "apps/common/process_memory.h"
#include "apps/common/render_options.h"
#include "engine/io/csv.h"
#include "engine/render/gpu_layout.h"

namespace celvk {
namespace {

std::string benchUsageError(const std::vector<std::string>& arguments) {
  try {
    parseBenchOptions(arguments);
  } catch (const UsageError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no UsageError";
  return {};
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t count = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
    ++count;
  return count;
}

TEST(BenchOptions, DefaultSweepCoversTheIssue) {
  const BenchOptions options = parseBenchOptions({});
  EXPECT_EQ(options.pipelines.size(), kShadings.size());
  EXPECT_EQ(options.pipelines.front(), Shading::Flat);
  auto hasSize = [&](std::uint32_t w, std::uint32_t h) {
    return std::any_of(options.sizes.begin(), options.sizes.end(),
                       [&](const VkExtent2D& s) { return s.width == w && s.height == h; });
  };
  EXPECT_TRUE(hasSize(640, 360));
  EXPECT_TRUE(hasSize(1280, 720));
  EXPECT_TRUE(hasSize(1920, 1080));
  ASSERT_GE(options.details.size(), 3u);
  const std::uint32_t largest = *std::max_element(options.details.begin(), options.details.end());
  EXPECT_GE(16ull * largest * largest, 1000000ull) << "the knot must reach 1M triangles";
  EXPECT_EQ(options.outline, OnOffSweep::Both) << "with and without the outline";
}

TEST(BenchOptions, QuickIsSmallAndRefinable) {
  const BenchOptions quick = parseBenchOptions({"--quick"});
  EXPECT_TRUE(quick.quick);
  EXPECT_LE(quick.sizes.size() * quick.details.size() * quick.pipelines.size(), 8u);
  const BenchOptions refined = parseBenchOptions({"--pipelines", "flat,cel,phong", "--quick"});
  EXPECT_EQ(refined.pipelines.size(), 3u);
  EXPECT_EQ(refined.sizes.size(), quick.sizes.size());
  EXPECT_TRUE(quick.pipelineCache);
  EXPECT_FALSE(parseBenchOptions({"--quick", "--no-pipeline-cache"}).pipelineCache);
}

// Toon options are benchmarked as pipelines of their own, so each shows its ratio over flat.
TEST(BenchOptions, ToonOptionsAreSeparatePipelines) {
  const BenchOptions options =
      parseBenchOptions({"--pipelines", "flat,cel,cel+band-aa,cel-pixel+band-aa"});
  ASSERT_EQ(options.pipelines.size(), 4u);
  EXPECT_EQ(options.pipelines[1], BenchPipeline(Shading::Cel));
  EXPECT_EQ(options.pipelines[2], BenchPipeline(Shading::Cel, TOON_BAND_AA));
  EXPECT_EQ(benchPipelineName(options.pipelines[2]), "cel+band-aa");
  EXPECT_EQ(benchPipelineName(options.pipelines[3]), "cel-pixel+band-aa");
}

TEST(BenchOptions, ListsAndCounts) {
  const BenchOptions options = parseBenchOptions(
      {"--sizes=64x32,128x64", "--details", "8,16,32", "--frames", "5", "--warmup=0", "--rounds",
       "3", "--outline", "both", "--model", "a.gltf", "--csv", "o.csv", "--svg", "o.svg"});
  ASSERT_EQ(options.sizes.size(), 2u);
  EXPECT_EQ(options.sizes[1].width, 128u);
  EXPECT_EQ(options.details, (std::vector<std::uint32_t>{8, 16, 32}));
  EXPECT_EQ(options.frames, 5u);
  EXPECT_EQ(options.warmup, 0u);
  EXPECT_EQ(options.rounds, 3u);
  EXPECT_EQ(options.outline, OnOffSweep::Both);
  EXPECT_EQ(options.modelFiles, (std::vector<std::string>{"a.gltf"}));
  EXPECT_EQ(options.csv, "o.csv");
  EXPECT_EQ(options.svg, "o.svg");
}

TEST(BenchOptions, ErrorsNameTheFlagOnOneLine) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--pipelines", "flat,toon"}, "--pipelines"},
      {{"--pipelines", "phong+band-aa"}, "--pipelines"},
      {{"--pipelines", "cel+sparkle"}, "--pipelines"},
      {{"--pipelines", "cel+"}, "--pipelines"},
      {{"--sizes", "0x10"}, "--sizes"},
      {{"--sizes", "640x360,"}, "--sizes"},
      {{"--details", "4"}, "--details"},
      {{"--frames", "0"}, "--frames"},
      {{"--rounds", "x"}, "--rounds"},
      {{"--outline", "maybe"}, "--outline"},
      {{"--outline-mode", "stencil"}, "--outline-mode"},
      {{"--csv"}, "--csv"},
      {{"--bogus"}, "--bogus"},
      {{"--quick=1"}, "--quick"},
  };
  for (const auto& [arguments, flag] : cases) {
    const std::string message = benchUsageError(arguments);
    EXPECT_NE(message.find(flag), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  EXPECT_NE(benchUsage().find("--svg"), std::string::npos);
}

// Synthetic run: scene time = triangles * 1e-4 + pixels * 1e-5, scaled per pipeline.
BenchRun syntheticRun(double celFactor) {
  BenchRun run;
  run.device.name = "test device, with a comma";
  run.lpNumThreads = "2";
  run.peakResidentMiB = 812.4;
  run.frames = 5;
  run.warmup = 1;
  run.rounds = 1;
  run.framesInFlight = 2;
  run.levels = 4;
  run.gpuTimestamps = true;
  run.notes.push_back("--model x.obj: not measured");
  for (const std::uint64_t triangles : {10000ull, 40000ull}) {
    for (const VkExtent2D size : {VkExtent2D{640, 360}, VkExtent2D{1280, 720}}) {
      for (const Shading pipeline : {Shading::Flat, Shading::Cel}) {
        const double pixels = double(size.width) * size.height;
        const double scale = pipeline == Shading::Cel ? celFactor : 1.0;
        BenchMeasurement m;
        m.config = {.pipeline = pipeline,
                    .size = size,
                    .mesh = "knot d=" + std::to_string(triangles),
                    .triangles = triangles};
        for (const char* name : {"frame", "scene", "cpu"}) {
          const double time = scale * (name == std::string("cpu") ? 0.1 : pixels * 1e-5);
          TimingSeries series{.name = name,
                              .clock = name == std::string("cpu") ? "cpu" : "gpu",
                              .samples = {time, time, time}};
          series.summary = summarize(series.samples);
          m.series.push_back(series);
        }
        run.measurements.push_back(m);
      }
    }
  }
  return run;
}

TEST(BenchAnalysis, RatiosOverFlatComeFromTheSameConfiguration) {
  const BenchRun run = syntheticRun(1.05);
  const std::vector<RatioSummary> ratios = ratiosOverFlat(run.measurements, "scene");
  ASSERT_EQ(ratios.size(), 1u);
  EXPECT_EQ(ratios[0].pipeline, Shading::Cel);
  EXPECT_EQ(ratios[0].configurations, 4u);
  EXPECT_NEAR(ratios[0].geometricMean, 1.05, 1e-9);
  EXPECT_NEAR(ratios[0].min, 1.05, 1e-9);
  EXPECT_NEAR(ratios[0].max, 1.05, 1e-9);
  EXPECT_TRUE(outlineRatios(run.measurements, "scene").empty());
}

TEST(BenchOptions, OutlineModes) {
  EXPECT_EQ(parseBenchOptions({}).outlineModes, std::vector<OutlineMode>{OutlineMode::Sobel});
  EXPECT_EQ(parseBenchOptions({"--outline-mode", "hull"}).outlineModes,
            std::vector<OutlineMode>{OutlineMode::Hull});
  EXPECT_EQ(parseBenchOptions({"--outline-mode=both"}).outlineModes,
            (std::vector<OutlineMode>{OutlineMode::Sobel, OutlineMode::Hull}));
}

TimingSeries constantSeries(const char* name, double time) {
  TimingSeries series{.name = name, .clock = "gpu", .samples = {time, time}};
  series.summary = summarize(series.samples);
  return series;
}

TEST(BenchAnalysis, RatiosArePairedRoundByRound) {
  // The machine ran 5x slower in round 2. The pooled medians (flat 10, cel 52.5) would say
  // 5.25x; within each round cel is 1.05x flat.
  std::vector<BenchMeasurement> measurements(2);
  measurements[0].config = {.pipeline = Shading::Flat, .size = {64, 64}, .mesh = "m"};
  measurements[0].series = {constantSeries("scene", 10.0)};
  measurements[0].rounds = {{constantSeries("scene", 10.0)},
                            {constantSeries("scene", 50.0)},
                            {constantSeries("scene", 10.0)}};
  measurements[1].config = {.pipeline = Shading::Cel, .size = {64, 64}, .mesh = "m"};
  measurements[1].series = {constantSeries("scene", 52.5)};
  measurements[1].rounds = {{constantSeries("scene", 10.5)},
                            {constantSeries("scene", 52.5)},
                            {constantSeries("scene", 10.5)}};
  const std::vector<RatioSummary> ratios = ratiosOverFlat(measurements, "scene");
  ASSERT_EQ(ratios.size(), 1u);
  EXPECT_NEAR(ratios[0].geometricMean, 1.05, 1e-9);
}

TEST(BenchAnalysis, ExponentsAreFittedPerRound) {
  // Two sizes, time exactly linear in pixels within each round, the second round 4x slower:
  // pooled across rounds the slow round's small size would bend the fit.
  std::vector<BenchMeasurement> measurements(2);
  const VkExtent2D sizes[2] = {{100, 100}, {200, 200}};
  for (int i = 0; i < 2; ++i) {
    const double pixels = double(sizes[i].width) * sizes[i].height;
    measurements[i].config = {.pipeline = Shading::Flat, .size = sizes[i], .mesh = "m"};
    measurements[i].series = {constantSeries("scene", i == 0 ? 4e-3 * pixels : 1e-3 * pixels)};
    measurements[i].rounds = {{constantSeries("scene", 1e-3 * pixels)},
                              {constantSeries("scene", 4e-3 * pixels)},
                              {constantSeries("scene", 1e-3 * pixels)}};
  }
  const std::vector<ExponentFit> fits = pixelExponents(measurements, "scene");
  ASSERT_EQ(fits.size(), 1u);
  EXPECT_NEAR(fits[0].exponent, 1.0, 1e-9);
}

TEST(BenchAnalysis, ExponentsAgainstPixelsAndTriangles) {
  const BenchRun run = syntheticRun(1.0);
  const std::vector<ExponentFit> pixels = pixelExponents(run.measurements, "scene");
  ASSERT_EQ(pixels.size(), 4u);  // 2 pipelines x 2 meshes
  for (const ExponentFit& fit : pixels) EXPECT_NEAR(fit.exponent, 1.0, 1e-9);
  const std::vector<ExponentFit> triangles = triangleExponents(run.measurements, "scene");
  ASSERT_EQ(triangles.size(), 4u);  // 2 pipelines x 2 sizes
  for (const ExponentFit& fit : triangles) EXPECT_NEAR(fit.exponent, 0.0, 1e-9);
}

TEST(BenchReport, ConclusionsStateTargetsAndWhatIsMissing) {
  const std::string met = benchConclusions(syntheticRun(1.05));
  EXPECT_NE(met.find("cel within 1.100x of flat on the scene pass: geometric mean 1.050x"),
            std::string::npos)
      << met;
  EXPECT_NE(met.find(": met"), std::string::npos) << met;
  EXPECT_NE(met.find("Frame with the outline over without it (same pipeline, size and mesh): not "
                     "measured (needs --outline both)"),
            std::string::npos)
      << met;
  EXPECT_NE(met.find("--model x.obj: not measured"), std::string::npos) << met;
  EXPECT_NE(met.find("LP_NUM_THREADS 2"), std::string::npos) << met;
  const std::string missed = benchConclusions(syntheticRun(1.5));
  EXPECT_NE(missed.find("NOT met"), std::string::npos) << missed;
}

TEST(BenchReport, CsvHasARowPerConfigurationAndSeries) {
  const BenchRun run = syntheticRun(1.05);
  const auto rows = parseCsv(benchCsv(run));
  ASSERT_EQ(rows.size(), 1 + run.measurements.size() * 3);
  for (const auto& row : rows) EXPECT_EQ(row.size(), rows[0].size());
  const auto column = [&](const char* name) {
    return std::size_t(std::find(rows[0].begin(), rows[0].end(), name) - rows[0].begin());
  };
  ASSERT_LT(column("lp_num_threads"), rows[0].size());
  EXPECT_EQ(rows[1][column("lp_num_threads")], "2");
  EXPECT_EQ(rows[1][column("device")], "test device, with a comma");
  EXPECT_EQ(rows[1][column("pixels")], "230400");
  ASSERT_LT(column("peak_resident_mib"), rows[0].size());
  EXPECT_EQ(rows[1][column("peak_resident_mib")], "812.4");
  EXPECT_NE(benchHeader(run).find("\npeak resident memory 812 MiB\n"), std::string::npos)
      << benchHeader(run);
}

TEST(BenchReport, SvgIsSelfContainedWithABarPerPass) {
  const BenchRun run = syntheticRun(1.05);
  const std::string svg = benchSvg(run);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(svg.find("<script"), std::string::npos);
  EXPECT_EQ(svg.find("href"), std::string::npos);
  EXPECT_EQ(occurrences(svg, "http"), 1u) << "only the SVG namespace may name a URL";
  // One bar per configuration and series, each with a tooltip.
  EXPECT_EQ(occurrences(svg, "<title>scene:"), run.measurements.size());
  EXPECT_EQ(occurrences(svg, "<title>frame:"), run.measurements.size());
  EXPECT_EQ(occurrences(svg, "<title>cpu:"), run.measurements.size());
  EXPECT_EQ(occurrences(svg, "<text"), occurrences(svg, "</text>"));
  EXPECT_NE(svg.find("test device, with a comma"), std::string::npos);
}

TEST(BenchAnalysis, HullIsComparedWithSobelInTheSameConfiguration) {
  // Cel at 64x64 on "m": no outline, Sobel and hull; the hull pass is 0.4x the Sobel pass.
  std::vector<BenchMeasurement> measurements(4);
  measurements[0].config = {.pipeline = Shading::Cel, .size = {64, 64}, .mesh = "m"};
  measurements[0].series = {constantSeries("frame", 10.0)};
  measurements[1].config = {
      .pipeline = Shading::Cel, .size = {64, 64}, .mesh = "m", .outline = true};
  measurements[1].series = {constantSeries("frame", 20.0), constantSeries("outline", 10.0)};
  measurements[2].config = {.pipeline = Shading::Cel,
                            .size = {64, 64},
                            .mesh = "m",
                            .outline = true,
                            .outlineMode = OutlineMode::Hull};
  measurements[2].series = {constantSeries("frame", 14.0), constantSeries("outline", 4.0)};
  // Another mesh's Sobel run must not be paired with this hull run.
  measurements[3].config = {
      .pipeline = Shading::Cel, .size = {64, 64}, .mesh = "other", .outline = true};
  measurements[3].series = {constantSeries("frame", 99.0), constantSeries("outline", 99.0)};
  const std::vector<RatioSummary> pass = hullOverSobelRatios(measurements, "outline");
  ASSERT_EQ(pass.size(), 1u);
  EXPECT_EQ(pass[0].configurations, 1u);
  EXPECT_NEAR(pass[0].geometricMean, 0.4, 1e-9);
  EXPECT_EQ(pass[0].maxAt, "64x64 m hull");
  const std::vector<RatioSummary> sobel = outlineRatios(measurements, "frame");
  ASSERT_EQ(sobel.size(), 1u);
  EXPECT_NEAR(sobel[0].geometricMean, 2.0, 1e-9);
  const std::vector<RatioSummary> hull = outlineRatios(measurements, "frame", OutlineMode::Hull);
  ASSERT_EQ(hull.size(), 1u);
  EXPECT_NEAR(hull[0].geometricMean, 1.4, 1e-9);
}

// The high-water mark only grows: after 64 MiB are touched it holds at least that much,
// whatever earlier tests held.
TEST(ProcessMemory, PeakResidentCountsTouchedMemory) {
  const double before = peakResidentMiB();
  EXPECT_GT(before, 1.0);
  std::vector<char> block(std::size_t(64) << 20, 1);
  EXPECT_EQ(block[block.size() / 2], 1);  // keeps the writes
  const double after = peakResidentMiB();
  EXPECT_GE(after, before);
  EXPECT_GE(after, 64.0);
}

}  // namespace
}  // namespace celvk
