// celvk-bench: the pipeline sweep. Thin: parse flags, check the outputs are writable, run
// the sweep (progress on stderr), print the table and conclusions, write CSV and SVG.
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <new>

#include "apps/bench/bench_options.h"
#include "apps/bench/bench_report.h"
#include "apps/bench/bench_sweep.h"
#include "apps/common/output_path.h"
#include "apps/common/render_options.h"
#include "engine/core/atomic_file.h"

int main(int argc, char** argv) {
  try {
    const celvk::BenchOptions options =
        celvk::parseBenchOptions(std::vector<std::string>(argv + 1, argv + argc));
    if (options.help) {
      std::cout << celvk::benchUsage();
      return 0;
    }
    if (!options.csv.empty()) celvk::checkWritableOutput("--csv", options.csv);
    if (!options.svg.empty()) celvk::checkWritableOutput("--svg", options.svg);

    const celvk::BenchRun run =
        celvk::runBench(options, std::cerr, celvk::progressStyleFor(options.quiet, STDERR_FILENO));
    std::cout << celvk::benchHeader(run) << "\n"
              << celvk::benchTable(run) << "\n"
              << celvk::benchConclusions(run);
    if (!options.csv.empty()) {
      celvk::writeFileAtomically(options.csv, celvk::benchCsv(run));
      std::cout << "CSV: " << std::filesystem::absolute(options.csv).string() << "\n";
    }
    if (!options.svg.empty()) {
      celvk::writeFileAtomically(options.svg, celvk::benchSvg(run));
      std::cout << "chart: " << std::filesystem::absolute(options.svg).string() << "\n";
    }
    return 0;
  } catch (const celvk::UsageError& error) {
    std::cerr << "celvk-bench: " << error.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    // Last resort: what allocates in proportion to the input says what it needed itself.
    std::cerr << "celvk-bench: out of memory (try smaller --sizes or --details)\n";
    return 1;
  } catch (const std::exception& error) {
    std::cerr << "celvk-bench: " << error.what() << "\n";
    return 1;
  }
}
