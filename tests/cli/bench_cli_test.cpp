// celvk-render --profile and celvk-bench as a user runs them: valid and complete JSON, CSV
// and SVG, LP_NUM_THREADS recorded, progress on stderr, one-line errors naming the flag
// with exit code 2 and no file left behind. Durations are never asserted.
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/io/csv.h"
#include "tests/support/run_program.h"
#include "tests/support/test_output.h"

namespace celvk::test {
namespace {

std::size_t lines(const std::string& text) {
  return std::size_t(std::count(text.begin(), text.end(), '\n'));
}

class ProfileCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    folder_ = testOutputDir() / ("cli-profile-" + name);
    std::filesystem::remove_all(folder_);
    std::filesystem::create_directories(folder_);
  }

  // Runs `executable` with `arguments` (already shell-quoted) in `environment`; its output
  // goes outside folder_, so the folder holds only what the program wrote.
  ProcessResult run(const char* executable, const std::string& arguments,
                    const std::string& environment = "") const {
    return runProgram(executable, arguments, environment, folder_);
  }

  // `name` in folder_, shell-quoted (appended piecewise: GCC 12's -Wrestrict misfires on
  // "literal" + std::string).
  std::string path(const std::string& name) const {
    std::string quoted(1, '\'');
    quoted += (folder_ / name).string();
    quoted += '\'';
    return quoted;
  }

  void expectUsageError(const char* executable, const std::string& arguments,
                        const std::string& flag) const {
    const ProcessResult result = run(executable, arguments);
    EXPECT_EQ(result.exitCode, 2) << arguments << "\n" << result.err;
    EXPECT_NE(result.err.find(flag), std::string::npos) << result.err;
    EXPECT_EQ(lines(result.err), 1u) << result.err;
    EXPECT_TRUE(std::filesystem::is_empty(folder_)) << "left files behind for " << arguments;
  }

  std::filesystem::path folder_;
};

TEST_F(ProfileCliTest, RenderWritesAValidCompleteJsonProfile) {
  const ProcessResult result =
      run(CELVK_RENDER_EXE,
          "--validation --size 64x48 --levels 3 --frames 4 --warmup 1 --outline --out " +
              path("r.png") + " --profile " + path("r.json"),
          "LP_NUM_THREADS=2");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_EQ(result.err, "") << "profiling must add no validation or other message";
  EXPECT_EQ(lines(result.out), 2u) << "the PNG's and the profile's paths: " << result.out;

  const nlohmann::json json = nlohmann::json::parse(slurp(folder_ / "r.json"));
  EXPECT_FALSE(json["device"]["name"].get<std::string>().empty());
  EXPECT_TRUE(json["device"].contains("driver_version"));
  EXPECT_TRUE(json["device"].contains("driver_info"));
  EXPECT_EQ(json["environment"]["LP_NUM_THREADS"], "2");
  EXPECT_EQ(json["settings"]["width"], 64);
  EXPECT_EQ(json["settings"]["height"], 48);
  EXPECT_GT(json["settings"]["triangles"].get<std::uint64_t>(), 0u);
  EXPECT_EQ(json["settings"]["pipeline"], "cel");
  EXPECT_EQ(json["settings"]["levels"], 3);
  EXPECT_EQ(json["settings"]["toon"], "none") << "the paper's cel shader";
  EXPECT_EQ(json["settings"]["outline"]["enabled"], true);
  EXPECT_EQ(json["settings"]["outline"]["width"], 2.0);
  EXPECT_EQ(json["settings"]["frames"], 4);
  EXPECT_EQ(json["settings"]["warmup"], 1);
  ASSERT_EQ(json["timestamps"]["supported"], true);
  EXPECT_EQ(json["timings"]["interval"]["count"], 4) << "the warm-up frame's fence precedes";
  for (const char* name : {"frame", "scene", "outline", "readback", "cpu"}) {
    SCOPED_TRACE(name);
    const nlohmann::json& series = json["timings"][name];
    EXPECT_EQ(series["count"], 4);
    EXPECT_EQ(series["samples"].size(), 4u);
    EXPECT_LE(series["min"].get<double>(), series["median"].get<double>());
    EXPECT_LE(series["median"].get<double>(), series["p95"].get<double>());
  }
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder_), {}), 2)
      << "only the PNG and the profile";
}

TEST_F(ProfileCliTest, RenderWritesAValidCompleteCsvProfile) {
  const ProcessResult result =
      run(CELVK_RENDER_EXE, "--size 32x32 --frames 2 --pipeline flat --out " + path("r.png") +
                                " --profile " + path("r.csv"));
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const auto rows = parseCsv(slurp(folder_ / "r.csv"));
  ASSERT_EQ(rows.size(), 6u) << "header, frame, scene, readback, cpu, interval";
  for (const auto& row : rows) EXPECT_EQ(row.size(), rows[0].size());
  EXPECT_EQ(rows[1][0], "frame");
  EXPECT_EQ(rows[2][0], "scene");
  EXPECT_EQ(rows[3][0], "readback");
  EXPECT_EQ(rows[4][0], "cpu");
  EXPECT_EQ(rows[5][0], "interval");
  const auto column = std::find(rows[0].begin(), rows[0].end(), "pipeline") - rows[0].begin();
  EXPECT_EQ(rows[1][std::size_t(column)], "flat");
  const auto toon = std::find(rows[0].begin(), rows[0].end(), "toon") - rows[0].begin();
  EXPECT_EQ(rows[1][std::size_t(toon)], "") << "flat takes no toon options";
}

// The toon settings a cel run was drawn with are in its profile, so that two profiles of
// the same pipeline and M can be told apart.
TEST_F(ProfileCliTest, RenderProfileNamesTheToonFeatures) {
  const ProcessResult result = run(
      CELVK_RENDER_EXE, "--size 32x32 --frames 2 --shade-color 0.2,0.1,0.3 --toon-specular --out " +
                            path("r.png") + " --profile " + path("r.json"));
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const nlohmann::json json = nlohmann::json::parse(slurp(folder_ / "r.json"));
  const std::string toon = json["settings"]["toon"].get<std::string>();
  EXPECT_NE(toon.find("shade"), std::string::npos) << toon;
  EXPECT_NE(toon.find("specular"), std::string::npos) << toon;
}

TEST_F(ProfileCliTest, RenderRefusesABadProfileName) {
  expectUsageError(CELVK_RENDER_EXE, "--out " + path("r.png") + " --profile " + path("r.txt"),
                   "--profile");
  expectUsageError(CELVK_RENDER_EXE,
                   "--out " + path("r.png") + " --profile /nonexistent-folder/p.json", "--profile");
  expectUsageError(CELVK_RENDER_EXE, "--out " + path("r.png") + " --frames 0", "--frames");
  expectUsageError(CELVK_RENDER_EXE, "--out " + path("r.png") + " --warmup -1", "--warmup");
}

TEST_F(ProfileCliTest, QuickBenchPrintsTableRatiosAndWritesCsvAndSvg) {
  const ProcessResult result = run(
      CELVK_BENCH_EXE, "--quick --validation --csv " + path("b.csv") + " --svg " + path("b.svg"),
      "LP_NUM_THREADS=1");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_EQ(result.err.find("validation"), std::string::npos) << result.err;
  // Progress over the 16 configurations (2 pipelines x 2 sizes x 2 meshes x outline off,
  // on): stderr is a pipe, so a line at each tenth of the way, each saying what it measured.
  EXPECT_EQ(result.err.find("configuration 1/16,"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("configuration 2/16, "), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("configuration 16/16, "), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("configuration 4/16, "), std::string::npos) << result.err;
  EXPECT_NE(result.err.find(" left: cel 160x90 knot d=8 + outline, frame "), std::string::npos)
      << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 10) << result.err;
  const ProcessResult quiet = run(CELVK_BENCH_EXE, "--quick --quiet --details 8 --sizes 64x64");
  ASSERT_EQ(quiet.exitCode, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "") << "--quiet prints no progress";
  for (const char* text :
       {"LP_NUM_THREADS 1", "scene/flat", "Each pipeline over flat", "cel within 1.100x of flat",
        "pixels^k", "triangles^k", "Frame with the outline over without it",
        "Outline pass over the scene pass", "peak resident memory "})
    EXPECT_NE(result.out.find(text), std::string::npos) << text << " in\n" << result.out;

  const auto rows = parseCsv(slurp(folder_ / "b.csv"));
  ASSERT_EQ(rows.size(), 1u + 8u * 4u + 8u * 5u)
      << "a row per configuration and series: frame, scene, cpu, interval, and outline with it";
  const auto threads =
      std::find(rows[0].begin(), rows[0].end(), "lp_num_threads") - rows[0].begin();
  const auto peak =
      std::find(rows[0].begin(), rows[0].end(), "peak_resident_mib") - rows[0].begin();
  ASSERT_LT(std::size_t(peak), rows[0].size());
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), rows[0].size());
    EXPECT_EQ(rows[i][std::size_t(threads)], "1");
    // Lavapipe's device memory is the process's: a sweep holds tens of MiB at least.
    EXPECT_GT(std::stod(rows[i][std::size_t(peak)]), 10.0) << rows[i][std::size_t(peak)];
  }

  const std::string svg = slurp(folder_ / "b.svg");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(svg.find("<script"), std::string::npos);
  EXPECT_EQ(svg.find("href"), std::string::npos);
  std::size_t sceneBars = 0;
  for (std::size_t at = svg.find("<title>scene:"); at != std::string::npos;
       at = svg.find("<title>scene:", at + 1))
    ++sceneBars;
  EXPECT_EQ(sceneBars, 16u);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder_), {}), 2);
}

TEST_F(ProfileCliTest, HullOutlineIsProfiledAndSweptBesideSobel) {
  const ProcessResult render = run(
      CELVK_RENDER_EXE,
      "--validation --size 64x48 --frames 2 --outline --outline-mode hull --outline-width-units "
      "world --outline-width 0.05 --out " +
          path("h.png") + " --profile " + path("h.json"));
  ASSERT_EQ(render.exitCode, 0) << render.err;
  EXPECT_EQ(render.err, "");
  const nlohmann::json json = nlohmann::json::parse(slurp(folder_ / "h.json"));
  EXPECT_EQ(json["settings"]["outline"]["mode"], "hull");
  EXPECT_EQ(json["settings"]["outline"]["width_units"], "world");
  EXPECT_FLOAT_EQ(json["settings"]["outline"]["width"].get<float>(), 0.05f);
  EXPECT_EQ(json["timings"]["outline"]["count"], 2) << "the hull pass is timed as the outline";

  // One run measures both modes, so their ratio is within one run.
  const ProcessResult bench = run(CELVK_BENCH_EXE,
                                  "--quick --validation --pipelines flat --sizes 32x32 --details "
                                  "8 --frames 1 --outline on --outline-mode both");
  ASSERT_EQ(bench.exitCode, 0) << bench.err;
  EXPECT_NE(bench.err.find("configuration 2/2, "), std::string::npos) << "Sobel and hull\n"
                                                                      << bench.err;
  EXPECT_NE(bench.err.find("+ hull outline"), std::string::npos) << bench.err;
  EXPECT_NE(bench.out.find("Hull outline pass over the Sobel outline pass (same pipeline, size "
                           "and mesh):\n  flat"),
            std::string::npos)
      << bench.out;
}

TEST_F(ProfileCliTest, BenchSweepsModelFilesWithAndWithoutTheOutline) {
  const std::string model = std::string(CELVK_TEST_DATA_DIR) + "/obj/hexagon.obj";
  const ProcessResult result =
      run(CELVK_BENCH_EXE,
          "--quick --pipelines flat --sizes 32x32 --details 8 --frames 1 --model '" + model + "'");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.err.find("configuration 4/4, "), std::string::npos)
      << "2 meshes x outline off, on\n"
      << result.err;
  EXPECT_NE(result.out.find("hexagon.obj"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("Frame with the outline over without it (same pipeline, size and "
                            "mesh):\n  flat"),
            std::string::npos)
      << result.out;

  const ProcessResult missing =
      run(CELVK_BENCH_EXE, "--quick --pipelines flat --model /nonexistent-folder/m.obj");
  EXPECT_EQ(missing.exitCode, 1) << missing.err;
  EXPECT_NE(missing.err.find("/nonexistent-folder/m.obj"), std::string::npos) << missing.err;
  EXPECT_EQ(lines(missing.err), 1u) << missing.err;
}

TEST_F(ProfileCliTest, BenchErrorsNameTheFlag) {
  expectUsageError(CELVK_BENCH_EXE, "--bogus", "--bogus");
  expectUsageError(CELVK_BENCH_EXE, "--sizes 0x0", "--sizes");
  expectUsageError(CELVK_BENCH_EXE, "--pipelines toon", "--pipelines");
  expectUsageError(CELVK_BENCH_EXE, "--quick --csv /nonexistent-folder/b.csv", "--csv");
  expectUsageError(CELVK_BENCH_EXE, "--quick --svg /nonexistent-folder/b.svg", "--svg");
}

TEST_F(ProfileCliTest, BenchHelpListsTheFlags) {
  const ProcessResult result = run(CELVK_BENCH_EXE, "--help");
  EXPECT_EQ(result.exitCode, 0);
  for (const char* flag :
       {"--quick", "--pipelines", "--sizes", "--details", "--model", "--outline", "--frames",
        "--warmup", "--rounds", "--csv", "--svg", "--no-pipeline-cache"})
    EXPECT_NE(result.out.find(flag), std::string::npos) << flag;
}

}  // namespace
}  // namespace celvk::test
