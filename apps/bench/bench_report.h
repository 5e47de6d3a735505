// celvk-bench's outputs from one run: the table and the conclusions for stdout, a CSV of
// every configuration's statistics, and a self-contained SVG chart (no scripts, no fonts
// or anything else fetched) with a bar per pass per configuration.
#pragma once

#include <string>

#include "apps/bench/bench_sweep.h"

namespace celvk {

// Device, driver, LP_NUM_THREADS, load, frames: what every figure below depends on.
// `text` with spaces after it up to `width` characters (a table column).
std::string padded(std::string text, std::size_t width);

std::string benchHeader(const BenchRun& run);

// One row per configuration: median and p95 of each pass, and scene time over flat's.
std::string benchTable(const BenchRun& run);

// Ratios over flat, outline over none, exponents against pixels and triangles, the
// targets, and the notes on what was asked for but not measured.
std::string benchConclusions(const BenchRun& run);

// One row per configuration and series; settings repeated on every row.
std::string benchCsv(const BenchRun& run);

std::string benchSvg(const BenchRun& run);

}  // namespace celvk
