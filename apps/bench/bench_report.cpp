// Text with fixed-width columns, CSV through io/csv, SVG written by hand: one panel per
// mesh and size (its own scale, so a 16K-triangle knot is as readable as a 1M one), one
// row per pipeline, one bar per pass.
#include "apps/bench/bench_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "apps/bench/bench_analysis.h"
#include "engine/io/csv.h"

namespace celvk {
namespace {

constexpr double kCelTarget = 1.10;        // cel within 1.10x of flat on the scene pass
constexpr double kExponentTarget = 1.10;   // time at most linear in pixels and triangles
constexpr double kOtherCpuWarning = 0.05;  // other processes' share of the CPUs worth a warning
constexpr double kShadowTarget = 1.30;     // a frame with shadows within 1.30x of without

// A pipeline's name in an 11-character column, or one character wider than a long name
// ("cel-pixel+band-aa"), so names never run into the next column.
std::string pipelineCell(const BenchPipeline& pipeline) {
  const std::string name = benchPipelineName(pipeline);
  return padded(name, std::max<std::size_t>(11, name.size() + 1));
}

std::string rightAligned(const std::string& text, std::size_t width) {
  return text.size() < width ? std::string(width - text.size(), ' ') + text : text;
}

std::string threadsText(const BenchRun& run) {
  return run.lpNumThreads.empty() ? std::string("unset (lavapipe's default: one per CPU)")
                                  : run.lpNumThreads;
}

std::string ratioText(double ratio) {
  return formatNumber(ratio, 3) + "x";
}

std::string summaryCell(const BenchMeasurement& m, const char* series, bool p95) {
  const TimingSeries* found = m.find(series);
  if (!found || found->summary.count == 0) return "-";
  return formatNumber(p95 ? found->summary.p95 : found->summary.median, 3);
}

const BenchMeasurement* flatOf(const BenchRun& run, const BenchMeasurement& m) {
  for (const BenchMeasurement& c : run.measurements)
    if (c.config.pipeline == Shading::Flat && c.config.size.width == m.config.size.width &&
        c.config.size.height == m.config.size.height && c.config.mesh == m.config.mesh &&
        sameExtraPasses(c.config, m.config))
      return &c;
  return nullptr;
}

std::string xmlEscaped(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string fixed(double value, int decimals = 1) {
  return formatNumber(value, decimals);
}

// 1, 2 or 5 times a power of ten, giving about `ticks` intervals over [0, range].
double niceStep(double range, int ticks) {
  if (range <= 0.0) return 1.0;
  const double raw = range / ticks;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double fraction = raw / magnitude;
  const double nice = fraction <= 1.0 ? 1.0 : fraction <= 2.0 ? 2.0 : fraction <= 5.0 ? 5.0 : 10.0;
  return nice * magnitude;
}

const char* seriesColor(std::string_view name) {
  if (name == "frame") return "#4c72b0";
  if (name == "scene") return "#55a868";
  if (name == "readback") return "#c44e52";
  if (name == "cpu") return "#8172b2";
  if (name == "interval") return "#ccb974";
  if (name == "outline") return "#dd8452";
  return "#937860";  // a pass added later gets a colour of its own in the legend
}

// Where a series sorts: the GPU passes in frame order (kPasses), then the CPU series.
std::size_t seriesRank(std::string_view name) {
  for (std::size_t i = 0; i < kPasses.size(); ++i)
    if (kPasses[i].name == name) return i;
  return kPasses.size() + (name == "interval" ? 1 : 0);
}

// The series names of `measurements`, GPU passes first in frame order.
std::vector<std::string> seriesNames(const std::vector<const BenchMeasurement*>& measurements) {
  std::vector<std::string> names;
  for (const BenchMeasurement* m : measurements)
    for (const TimingSeries& s : m->series)
      if (std::find(names.begin(), names.end(), s.name) == names.end()) names.push_back(s.name);
  std::stable_sort(names.begin(), names.end(), [](const std::string& a, const std::string& b) {
    return seriesRank(a) < seriesRank(b);
  });
  return names;
}

std::string legendLabel(const std::string& name) {
  if (name == "cpu") return "cpu (CPU work)";
  if (name == "interval") return "interval (frame period)";
  return name;
}

// The targets are about the shading pipelines, so they are judged on the configurations
// without the outline when there are any (the outline adds a target to the scene pass).
std::vector<BenchMeasurement> targetMeasurements(const BenchRun& run) {
  std::vector<BenchMeasurement> plain;
  for (const BenchMeasurement& m : run.measurements)
    if (!m.config.outline) plain.push_back(m);
  return plain.empty() ? run.measurements : plain;
}

std::vector<std::string> targetLines(const BenchRun& run) {
  std::vector<std::string> lines;
  const std::string threads = "LP_NUM_THREADS " + threadsText(run);
  const std::vector<BenchMeasurement> measured = targetMeasurements(run);
  bool celFound = false;
  for (const RatioSummary& r : ratiosOverFlat(measured, "scene")) {
    if (r.pipeline != Shading::Cel) continue;
    celFound = true;
    lines.push_back("cel within " + ratioText(kCelTarget) +
                    " of flat on the scene pass: geometric mean " + ratioText(r.geometricMean) +
                    " over " + std::to_string(r.configurations) + " configurations (min " +
                    ratioText(r.min) + ", max " + ratioText(r.max) + " at " + r.maxAt +
                    "): " + (r.geometricMean <= kCelTarget ? "met" : "NOT met") +
                    (r.max <= kCelTarget ? ", in every configuration" : "") + "; " + threads);
  }
  if (!celFound)
    lines.push_back("cel within 1.100x of flat: not measured (needs cel and flat in --pipelines)");
  // Judged on every configuration: the target is the Venus, cel + outline one.
  for (const RatioSummary& r : shadowRatios(run.measurements, "frame"))
    lines.push_back(benchPipelineName(r.pipeline) + ": frame with shadows within " +
                    ratioText(kShadowTarget) + " of without: geometric mean " +
                    ratioText(r.geometricMean) + ", max " + ratioText(r.max) + " at " + r.maxAt +
                    ": " + (r.max <= kShadowTarget ? "met" : "NOT met") + "; " + threads);
  auto exponentLine = [&](const std::string& what, const std::vector<ExponentFit>& fitted) {
    if (fitted.empty()) {
      lines.push_back("scene time linear in " + what + ": not measured (needs two or more " +
                      (what == "pixels" ? "sizes" : "meshes") + ")");
      return;
    }
    const auto worst = std::max_element(
        fitted.begin(), fitted.end(),
        [](const ExponentFit& a, const ExponentFit& b) { return a.exponent < b.exponent; });
    lines.push_back("scene time linear in " + what + " (exponent <= " + fixed(kExponentTarget, 2) +
                    "): largest exponent " + fixed(worst->exponent, 3) + " (" +
                    benchPipelineName(worst->pipeline) + ", " + worst->heldFixed + ") of " +
                    std::to_string(fitted.size()) + " fits: " +
                    (worst->exponent <= kExponentTarget ? "met" : "NOT met") + "; " + threads);
  };
  exponentLine("pixels", pixelExponents(measured, "scene"));
  exponentLine("triangles", triangleExponents(measured, "scene"));
  return lines;
}

}  // namespace

std::string padded(std::string text, std::size_t width) {
  if (text.size() < width) text += std::string(width - text.size(), ' ');
  return text;
}

std::string benchHeader(const BenchRun& run) {
  std::ostringstream text;
  text << "celvk-bench on " << run.device.name << ", " << run.device.driverInfo << " (driver "
       << run.device.driverName << " " << run.device.driverVersion << ", Vulkan "
       << run.device.apiVersion << ")"
       << (run.device.freedMemoryKept ? "; malloc keeps freed memory (CELVK_KEEP_FREED_MEMORY)"
                                      : "")
       << "\n"
       << "LP_NUM_THREADS " << threadsText(run) << "; load average " << run.loadBefore
       << " before, " << run.loadAfter << " after, " << run.cpus << " CPUs; "
       << (run.otherCpuShare < 0.0
               ? std::string("CPU use of other processes unknown")
               : "other processes used " + formatNumber(100.0 * run.otherCpuShare, 1) +
                     " % of the CPU time")
       << "; " << formatNumber(run.seconds, 0) << " s\n"
       << run.frames << " measured frames after " << run.warmup << " warm-up, x " << run.rounds
       << " round(s), " << run.framesInFlight << " frames in flight, M = " << run.levels
       << ", no readback; times in ms, GPU timestamps "
       << (run.gpuTimestamps ? "on" : "OFF (CPU times only)") << "\n"
       << "peak resident memory " << formatNumber(run.peakResidentMiB, 0) << " MiB\n";
  // Other work competing for the CPUs makes lavapipe's times (and their ratios) unreliable.
  if (run.otherCpuShare > kOtherCpuWarning)
    text << "warning: other processes used more than " << formatNumber(100.0 * kOtherCpuWarning, 0)
         << " % of the CPU time during the run; treat these figures as noisy\n";
  return text.str();
}

std::string benchTable(const BenchRun& run) {
  std::ostringstream text;
  text << padded("pipeline", 11) << padded("size", 10) << padded("mesh", 13)
       << rightAligned("triangles", 10) << rightAligned("scene", 10) << rightAligned("p95", 9)
       << rightAligned("outline", 9) << rightAligned("shadow", 9) << rightAligned("frame", 10)
       << rightAligned("p95", 9) << rightAligned("cpu", 8) << rightAligned("scene/flat", 12)
       << "\n";
  for (const BenchMeasurement& m : run.measurements) {
    std::string ratio = "-";
    const BenchMeasurement* flat = flatOf(run, m);
    if (flat)
      if (const std::optional<double> r = pairedRatio(m, *flat, "scene", "scene"))
        ratio = ratioText(*r);
    text << pipelineCell(m.config.pipeline) << padded(sizeLabel(m.config.size), 10)
         << padded(m.config.mesh +
                       (!m.config.outline                           ? ""
                        : m.config.outlineMode == OutlineMode::Hull ? "+h"
                                                                    : "+o") +
                       (m.config.shadows ? "+s" : ""),
                   13)
         << rightAligned(std::to_string(m.config.triangles), 10)
         << rightAligned(summaryCell(m, "scene", false), 10)
         << rightAligned(summaryCell(m, "scene", true), 9)
         << rightAligned(summaryCell(m, "outline", false), 9)
         << rightAligned(summaryCell(m, "shadow", false), 9)
         << rightAligned(summaryCell(m, "frame", false), 10)
         << rightAligned(summaryCell(m, "frame", true), 9)
         << rightAligned(summaryCell(m, "cpu", false), 8) << rightAligned(ratio, 12) << "\n";
  }
  return text.str();
}

std::string benchConclusions(const BenchRun& run) {
  std::ostringstream text;
  text << "Each pipeline over flat (median times, same size and mesh, this run):\n";
  for (const char* series : {"scene", "frame"}) {
    const std::vector<RatioSummary> ratios = ratiosOverFlat(run.measurements, series);
    if (ratios.empty()) {
      text << "  " << series << ": not available (flat not in --pipelines, or no " << series
           << " times)\n";
      continue;
    }
    for (const RatioSummary& r : ratios)
      text << "  " << padded(series, 6) << pipelineCell(r.pipeline) << "geomean "
           << ratioText(r.geometricMean) << "  min " << ratioText(r.min) << "  max "
           << ratioText(r.max) << " (" << r.maxAt << "), " << r.configurations
           << " configurations\n";
  }
  auto ratioLines = [&](const char* title, const std::vector<RatioSummary>& ratios,
                        const char* missing) {
    text << title << ":";
    if (ratios.empty()) {
      text << " " << missing << "\n";
      return;
    }
    text << "\n";
    for (const RatioSummary& r : ratios)
      text << "  " << pipelineCell(r.pipeline) << "geomean " << ratioText(r.geometricMean)
           << "  min " << ratioText(r.min) << "  max " << ratioText(r.max) << " (" << r.maxAt
           << "), " << r.configurations << " configurations\n";
  };
  ratioLines("Frame with the outline over without it (same pipeline, size and mesh)",
             outlineRatios(run.measurements, "frame"), "not measured (needs --outline both)");
  if (!outlineRatios(run.measurements, "frame", OutlineMode::Hull).empty())
    ratioLines("Frame with the hull outline over without it (same pipeline, size and mesh)",
               outlineRatios(run.measurements, "frame", OutlineMode::Hull), "");
  ratioLines("Hull outline pass over the Sobel outline pass (same pipeline, size and mesh)",
             hullOverSobelRatios(run.measurements, "outline"),
             "not measured (needs --outline-mode both)");
  ratioLines("Frame with the hull outline over with the Sobel outline",
             hullOverSobelRatios(run.measurements, "frame"),
             "not measured (needs --outline-mode both)");
  ratioLines("Frame with shadows over without them (same pipeline, size, mesh and outline)",
             shadowRatios(run.measurements, "frame"), "not measured (needs --shadows both)");
  ratioLines("Outline pass over the scene pass of the same frame",
             seriesRatios(run.measurements, "outline", "scene"),
             "not measured (needs --outline on or both)");

  auto exponents = [&](const char* title, const std::vector<ExponentFit>& fitted) {
    text << "Exponent k of scene time ~ " << title << "^k (least squares, log-log):";
    if (fitted.empty()) {
      text << " not available (needs two or more distinct values)\n";
      return;
    }
    text << "\n";
    for (const ExponentFit& fit : fitted)
      text << "  " << pipelineCell(fit.pipeline) << padded(fit.heldFixed, 24)
           << fixed(fit.exponent, 3) << "  (" << fit.points << " points)\n";
  };
  exponents("pixels", pixelExponents(run.measurements, "scene"));
  exponents("triangles", triangleExponents(run.measurements, "scene"));

  text << "Targets:\n";
  for (const std::string& line : targetLines(run)) text << "  " << line << "\n";
  if (!run.notes.empty()) {
    text << "Not measured:\n";
    for (const std::string& note : run.notes) text << "  " << note << "\n";
  }
  return text.str();
}

std::string benchCsv(const BenchRun& run) {
  std::string text = csvRow({"pipeline",    "width",
                             "height",      "pixels",
                             "mesh",        "triangles",
                             "outline",     "series",
                             "clock",       "unit",
                             "count",       "min",
                             "median",      "p95",
                             "mean",        "device",
                             "driver_info", "lp_num_threads",
                             "frames",      "warmup",
                             "rounds",      "frames_in_flight",
                             "levels",      "peak_resident_mib"});
  for (const BenchMeasurement& m : run.measurements) {
    for (const TimingSeries& s : m.series) {
      text += csvRow({benchPipelineName(m.config.pipeline),
                      std::to_string(m.config.size.width),
                      std::to_string(m.config.size.height),
                      std::to_string(std::uint64_t(m.config.size.width) * m.config.size.height),
                      m.config.mesh,
                      std::to_string(m.config.triangles),
                      !m.config.outline                           ? "off"
                      : m.config.outlineMode == OutlineMode::Hull ? "hull"
                                                                  : "on",
                      s.name,
                      s.clock,
                      "ms",
                      std::to_string(s.summary.count),
                      formatNumber(s.summary.min),
                      formatNumber(s.summary.median),
                      formatNumber(s.summary.p95),
                      formatNumber(s.summary.mean),
                      run.device.name,
                      run.device.driverInfo,
                      run.lpNumThreads,
                      std::to_string(run.frames),
                      std::to_string(run.warmup),
                      std::to_string(run.rounds),
                      std::to_string(run.framesInFlight),
                      std::to_string(run.levels),
                      formatNumber(run.peakResidentMiB, 1)});
    }
  }
  return text;
}

std::string benchSvg(const BenchRun& run) {
  constexpr int kWidth = 980;
  constexpr int kLabelWidth = 130;
  constexpr int kPlotLeft = kLabelWidth + 10;
  constexpr int kPlotWidth = kWidth - kPlotLeft - 80;
  constexpr int kBar = 9;
  constexpr int kBarGap = 2;
  constexpr int kRowGap = 8;
  constexpr int kLine = 16;
  std::vector<const BenchMeasurement*> all;
  for (const BenchMeasurement& m : run.measurements) all.push_back(&m);
  const std::vector<std::string> names = seriesNames(all);

  std::ostringstream body;
  int y = 28;
  // Long lines wrap at a word boundary (SVG text does not wrap by itself).
  auto textLine = [&](const std::string& line, const char* weight = "normal", int size = 12) {
    constexpr std::size_t kColumns = 150;
    std::string rest = line;
    while (!rest.empty()) {
      std::size_t cut = rest.size();
      if (cut > kColumns) {
        cut = rest.rfind(' ', kColumns);
        if (cut == std::string::npos || cut == 0) cut = kColumns;
      }
      body << "<text x=\"12\" y=\"" << y << "\" font-size=\"" << size << "\" font-weight=\""
           << weight << "\">" << xmlEscaped(rest.substr(0, cut)) << "</text>\n";
      y += kLine;
      std::string next;
      if (cut < rest.size()) next = std::string(4, ' ') + rest.substr(cut + 1);
      rest = std::move(next);
    }
  };
  textLine("celvk-bench: median time per pass (bar) and p95 (black tick), milliseconds", "bold",
           15);
  y += 4;
  std::istringstream header(benchHeader(run));
  for (std::string line; std::getline(header, line);) textLine(line);
  for (const std::string& line : targetLines(run)) textLine(line);
  for (const RatioSummary& r : outlineRatios(run.measurements, "frame"))
    textLine(benchPipelineName(r.pipeline) + ": frame with the outline over without it " +
             ratioText(r.geometricMean) + " (geometric mean of " +
             std::to_string(r.configurations) + " configurations)");
  for (const std::string& note : run.notes) textLine("not measured: " + note);

  // Legend.
  int x = 12;
  for (const std::string& name : names) {
    body << "<rect x=\"" << x << "\" y=\"" << y - 9 << "\" width=\"12\" height=\"10\" fill=\""
         << seriesColor(name) << "\"/><text x=\"" << x + 16 << "\" y=\"" << y
         << "\" font-size=\"12\">" << xmlEscaped(legendLabel(name)) << "</text>\n";
    x += 30 + 7 * int(legendLabel(name).size());  // about 7 px a character at 12 px
  }
  y += kLine;

  // One panel per mesh and size, in sweep order.
  std::vector<std::pair<std::string, std::string>> panels;  // mesh, size
  for (const BenchMeasurement& m : run.measurements) {
    const std::pair<std::string, std::string> key{m.config.mesh + extraPassesLabel(m.config),
                                                  sizeLabel(m.config.size)};
    if (std::find(panels.begin(), panels.end(), key) == panels.end()) panels.push_back(key);
  }
  for (const auto& [mesh, size] : panels) {
    std::vector<const BenchMeasurement*> rows;
    double maxValue = 0.0;
    for (const BenchMeasurement& m : run.measurements) {
      if (m.config.mesh + extraPassesLabel(m.config) != mesh || sizeLabel(m.config.size) != size)
        continue;
      rows.push_back(&m);
      for (const TimingSeries& s : m.series) maxValue = std::max(maxValue, s.summary.p95);
    }
    const double step = niceStep(maxValue, 5);
    const double axisMax = std::max(step, std::ceil(maxValue / step) * step);
    auto xOf = [&](double value) { return kPlotLeft + value / axisMax * kPlotWidth; };

    y += 10;
    body << "<text x=\"12\" y=\"" << y << "\" font-size=\"13\" font-weight=\"bold\">"
         << xmlEscaped(mesh + " (" + std::to_string(rows.front()->config.triangles) +
                       " triangles) at " + size)
         << "</text>\n";
    y += 8;
    const int top = y;
    const std::vector<std::string> panelNames = seriesNames(rows);  // no empty bar slots
    const int rowHeight = int(panelNames.size()) * (kBar + kBarGap) + kRowGap;
    for (const BenchMeasurement* m : rows) {
      body << "<text x=\"" << kLabelWidth << "\" y=\"" << y + rowHeight / 2 + 2
           << "\" font-size=\"12\" text-anchor=\"end\">"
           << xmlEscaped(benchPipelineName(m->config.pipeline)) << "</text>\n";
      int barY = y + kRowGap / 2;
      for (const std::string& name : panelNames) {
        if (const TimingSeries* s = m->find(name); s && s->summary.count > 0) {
          const double end = xOf(s->summary.median);
          body << "<rect x=\"" << kPlotLeft << "\" y=\"" << barY << "\" width=\""
               << fixed(end - kPlotLeft) << "\" height=\"" << kBar << "\" fill=\""
               << seriesColor(name) << "\"><title>" << xmlEscaped(name) << ": median "
               << formatNumber(s->summary.median, 3) << " ms, p95 "
               << formatNumber(s->summary.p95, 3) << " ms, min " << formatNumber(s->summary.min, 3)
               << " ms, " << s->summary.count << " frames</title></rect>\n";
          const double p95 = xOf(s->summary.p95);
          body << "<line x1=\"" << fixed(end) << "\" x2=\"" << fixed(p95) << "\" y1=\""
               << barY + kBar / 2 << "\" y2=\"" << barY + kBar / 2
               << "\" stroke=\"#000\" stroke-width=\"0.75\"/>\n";
          body << "<line x1=\"" << fixed(p95) << "\" x2=\"" << fixed(p95) << "\" y1=\"" << barY
               << "\" y2=\"" << barY + kBar << "\" stroke=\"#000\" stroke-width=\"1.5\"/>\n";
          body << "<text x=\"" << fixed(std::max(end, p95) + 4) << "\" y=\"" << barY + kBar - 1
               << "\" font-size=\"9\">" << formatNumber(s->summary.median, 2) << "</text>\n";
        }
        barY += kBar + kBarGap;
      }
      y += rowHeight;
    }
    // Axis with ticks and grid lines.
    body << "<line x1=\"" << kPlotLeft << "\" x2=\"" << kPlotLeft + kPlotWidth << "\" y1=\"" << y
         << "\" y2=\"" << y << "\" stroke=\"#444\"/>\n";
    for (double tick = 0.0; tick <= axisMax + step * 0.01; tick += step) {
      const double tx = xOf(tick);
      body << "<line x1=\"" << fixed(tx) << "\" x2=\"" << fixed(tx) << "\" y1=\"" << top
           << "\" y2=\"" << y + 4 << "\" stroke=\"#ccc\" stroke-width=\"0.5\"/>\n"
           << "<text x=\"" << fixed(tx) << "\" y=\"" << y + 15
           << "\" font-size=\"10\" text-anchor=\"middle\">"
           << formatNumber(tick, step < 1.0 ? (step < 0.1 ? 2 : 1) : 0) << "</text>\n";
    }
    body << "<text x=\"" << kPlotLeft + kPlotWidth + 18 << "\" y=\"" << y + 15
         << "\" font-size=\"10\">ms</text>\n";
    y += 24;
  }
  y += 10;

  std::ostringstream svg;
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << y
      << "\" viewBox=\"0 0 " << kWidth << " " << y
      << "\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n"
      << body.str() << "</svg>\n";
  return svg.str();
}

}  // namespace celvk
