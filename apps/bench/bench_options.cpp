// Flag table and checks for celvk-bench; values are comma-separated lists where a sweep
// takes several.
#include "apps/bench/bench_options.h"

#include <algorithm>
#include <functional>
#include <sstream>
#include <string_view>

#include "apps/common/parse.h"
#include "apps/common/render_options.h"
#include "engine/render/hull_outline_pass.h"
#include "engine/scene/toon.h"

namespace celvk {
namespace {

std::string_view sweepName(OnOffSweep sweep) {
  return sweep == OnOffSweep::Off ? "off" : sweep == OnOffSweep::On ? "on" : "both";
}

OnOffSweep parseSweep(const std::string& flag, const std::string& value) {
  if (value == "off") return OnOffSweep::Off;
  if (value == "on") return OnOffSweep::On;
  if (value == "both") return OnOffSweep::Both;
  throw UsageError(flag + ": '" + value + "' is not off, on or both");
}

constexpr std::uint32_t kMaxKnotDetail = 1024;  // as celvk-render's --detail
constexpr std::uint32_t kMaxBenchFrames = 100000;

std::vector<std::string> splitList(const std::string& value) {
  std::vector<std::string> items;
  std::string item;
  std::istringstream stream(value);
  while (std::getline(stream, item, ',')) items.push_back(item);
  if (!value.empty() && value.back() == ',') items.push_back("");
  return items;
}

// Appends `item` to a comma-separated `list` (appending, not operator+, which trips GCC
// 12's -Wrestrict false positive).
void appendItem(std::string& list, std::string_view item) {
  if (!list.empty()) list += ',';
  list += item;
}

std::string pipelineList() {
  std::string list;
  for (const ShadingInfo& info : kShadings) appendItem(list, info.name);
  return list;
}

std::string sizeText(const VkExtent2D& size) {
  return std::to_string(size.width) + "x" + std::to_string(size.height);
}

std::uint32_t countValue(const std::string& flag, const std::string& value, std::uint32_t min,
                         std::uint32_t max) {
  const std::optional<std::uint32_t> count = parseUnsigned(value);
  if (!count || *count < min || *count > max)
    throw UsageError(flag + ": '" + value + "' is not an integer in " + std::to_string(min) + ".." +
                     std::to_string(max));
  return *count;
}

using Flag = FlagSpec<BenchOptions>;

const std::vector<Flag>& flags() {
  static const std::vector<Flag> table = {
      {"--quick", "", "a seconds-long sweep (for tests); other flags refine it",
       [](auto&) { return std::string(); }, [](BenchOptions&, auto&, auto&) {}},
      {"--pipelines", "LIST", "pipelines to compare; ratios are over flat",
       [](const BenchOptions& o) {
         std::string list;
         for (const BenchPipeline& p : o.pipelines) appendItem(list, benchPipelineName(p));
         return list;
       },
       [](BenchOptions& o, const std::string& flag, const std::string& value) {
         o.pipelines.clear();
         for (const std::string& name : splitList(value)) {
           // NAME or NAME+OPTION+...: a cel pipeline with toon options.
           const std::size_t plus = name.find('+');
           const std::optional<Shading> shading = findShading(name.substr(0, plus));
           if (!shading)
             throw UsageError(flag + ": unknown pipeline '" + name + "' (known: " + pipelineList() +
                              ", and cel or cel-pixel +" + toonFeatureList() + ")");
           BenchPipeline pipeline{*shading};
           for (std::size_t at = plus; at != std::string::npos;) {
             const std::size_t next = name.find('+', at + 1);
             const std::string option = name.substr(at + 1, next - at - 1);
             const std::optional<std::uint32_t> bit = findToonFeature(option);
             if (!takesToonOptions(*shading) || !bit)
               throw UsageError(flag + ": '" + name + "': toon options (" + toonFeatureList() +
                                ") go after cel or cel-pixel only");
             pipeline.toon |= *bit;
             at = next;
           }
           if (std::find(o.pipelines.begin(), o.pipelines.end(), pipeline) == o.pipelines.end())
             o.pipelines.push_back(pipeline);
         }
       }},
      {"--sizes", "LIST", "image sizes WxH",
       [](const BenchOptions& o) {
         std::string list;
         for (const VkExtent2D& s : o.sizes) appendItem(list, sizeText(s));
         return list;
       },
       [](BenchOptions& o, const std::string& flag, const std::string& value) {
         o.sizes.clear();
         for (const std::string& item : splitList(value)) {
           const std::optional<VkExtent2D> size = parseExtent(item);
           if (!size || size->width > kMaxImageSide || size->height > kMaxImageSide)
             throw UsageError(flag + ": '" + item + "' is not WIDTHxHEIGHT with both in 1.." +
                              std::to_string(kMaxImageSide));
           o.sizes.push_back(*size);
         }
       }},
      {"--details", "LIST", "built-in knot tessellations d (16 d^2 triangles; 256: 1,048,576)",
       [](const BenchOptions& o) {
         std::string list;
         for (std::uint32_t d : o.details) appendItem(list, std::to_string(d));
         return list;
       },
       [](BenchOptions& o, const std::string& flag, const std::string& value) {
         o.details.clear();
         for (const std::string& item : splitList(value)) {
           // Below 8 the knot's tubular count is clamped, so the triangle formula breaks.
           o.details.push_back(countValue(flag, item, 8, kMaxKnotDetail));
         }
       }},
      {"--model", "FILE", "also sweep a model file: .gltf, .glb, .vrm or .obj (repeatable)",
       [](auto&) { return std::string("none"); },
       [](BenchOptions& o, const std::string& flag, const std::string& value) {
         if (value.empty()) throw UsageError(flag + ": the file name is empty");
         o.modelFiles.push_back(value);
       }},
      {"--outline", "off|on|both", "without the outline pass, with it (default settings), or both",
       [](const BenchOptions& o) { return std::string(sweepName(o.outline)); },
       [](BenchOptions& o, const std::string& flag, const std::string& value) {
         o.outline = parseSweep(flag, value);
       }},
      {"--shadows", "off|on|both",
       "without cast shadows, with them (one map per casting light, six for a point light), or "
       "both",
       [](const BenchOptions& o) { return std::string(sweepName(o.shadows)); },
       [](BenchOptions& o, const std::string& flag, const std::string& value) {
         o.shadows = parseSweep(flag, value);
       }},
      {"--shadow-resolution", "N", "texels per side of each shadow map",
       [](const BenchOptions& o) { return std::to_string(o.shadowResolution); },
       [](BenchOptions& o, const std::string& flag, const std::string& value) {
         o.shadowResolution = countValue(flag, value, kMinShadowResolution, kMaxShadowResolution);
       }},
      {"--light", "point|spot|directional", "the type of the scenes' one light",
       [](const BenchOptions& o) { return std::string(lightTypeName(o.light)); },
       [](BenchOptions& o, const std::string& flag, const std::string& value) {
         const std::optional<LightType> type = findLightType(value);
         if (!type) throw UsageError(flag + ": '" + value + "' is not point, spot or directional");
         o.light = *type;
       }},
      {"--outline-mode", "sobel|hull|both", "the outline measured where it is on",
       [](const BenchOptions& o) {
         return o.outlineModes.size() == 2 ? std::string("both")
                                           : std::string(outlineModeName(o.outlineModes[0]));
       },
       [](BenchOptions& o, const std::string& flag, const std::string& value) {
         if (value == "both")
           o.outlineModes = {OutlineMode::Sobel, OutlineMode::Hull};
         else if (const std::optional<OutlineMode> mode = outlineModeFromName(value))
           o.outlineModes = {*mode};
         else
           throw UsageError(flag + ": '" + value + "' is not sobel, hull or both");
       }},
      {"--frames", "N", "measured frames per configuration and round",
       [](const BenchOptions& o) { return std::to_string(o.frames); },
       [](BenchOptions& o, const std::string& flag, const std::string& value) {
         o.frames = countValue(flag, value, 1, kMaxBenchFrames);
       }},
      {"--warmup", "N", "frames before the measured ones, per configuration and round",
       [](const BenchOptions& o) { return std::to_string(o.warmup); },
       [](BenchOptions& o, const std::string& flag, const std::string& value) {
         o.warmup = countValue(flag, value, 0, kMaxBenchFrames);
       }},
      {"--rounds", "N", "passes over the pipelines, interleaved so drift hits all alike",
       [](const BenchOptions& o) { return std::to_string(o.rounds); },
       [](BenchOptions& o, const std::string& flag, const std::string& value) {
         o.rounds = countValue(flag, value, 1, 1000);
       }},
      {"--frames-in-flight", "N", "frame slots the CPU may run ahead by",
       [](const BenchOptions& o) { return std::to_string(o.framesInFlight); },
       [](BenchOptions& o, const std::string& flag, const std::string& value) {
         o.framesInFlight = countValue(flag, value, 1, 4);
       }},
      {"--levels", "M", "cel shading levels",
       [](const BenchOptions& o) { return std::to_string(o.levels); },
       [](BenchOptions& o, const std::string& flag, const std::string& value) {
         o.levels = countValue(flag, value, 1, kMaxLevels);
       }},
      {"--csv", "FILE", "write every configuration's statistics as CSV",
       [](auto&) { return std::string("none"); },
       [](BenchOptions& o, const std::string& flag, const std::string& value) {
         if (value.empty()) throw UsageError(flag + ": the file name is empty");
         o.csv = value;
       }},
      {"--svg", "FILE", "write a self-contained SVG chart with bars per pass",
       [](auto&) { return std::string("none"); },
       [](BenchOptions& o, const std::string& flag, const std::string& value) {
         if (value.empty()) throw UsageError(flag + ": the file name is empty");
         o.svg = value;
       }},
      {"--device", "SELECTOR", "Vulkan device by index or name substring (or CELVK_DEVICE)",
       [](const BenchOptions& o) { return o.device.empty() ? std::string("automatic") : o.device; },
       [](BenchOptions& o, const std::string& flag, const std::string& value) {
         if (value.empty()) throw UsageError(flag + ": the selector is empty");
         o.device = value;
       }},
      {"--shader-dir", "DIR", "folder of the compiled SPIR-V (or CELVK_SHADER_DIR)",
       [](const BenchOptions& o) {
         return o.shaderDir.empty() ? std::string("the build's") : o.shaderDir;
       },
       [](BenchOptions& o, const std::string& flag, const std::string& value) {
         if (value.empty()) throw UsageError(flag + ": the folder name is empty");
         o.shaderDir = value;
       }},
      {"--validation", "", "enable the validation layer (slow: for checking, not timing)",
       [](const BenchOptions& o) { return std::string(o.validation ? "on" : "off"); },
       [](BenchOptions& o, auto&, auto&) { o.validation = true; }},
      {"--no-pipeline-cache", "",
       "neither load nor save the pipeline cache in $XDG_CACHE_HOME/celvk (or ~/.cache/celvk)",
       [](const BenchOptions& o) { return std::string(o.pipelineCache ? "off" : "on"); },
       [](BenchOptions& o, auto&, auto&) { o.pipelineCache = false; }},
      {"--quiet", "",
       "no progress on stderr (by default one line rewritten on a terminal, else a line every "
       "tenth of the sweep)",
       [](const BenchOptions& o) { return std::string(o.quiet ? "on" : "off"); },
       [](BenchOptions& o, auto&, auto&) { o.quiet = true; }},
      {"--help", "", "print this help and exit", [](auto&) { return std::string(); },
       [](BenchOptions& o, auto&, auto&) { o.help = true; }},
  };
  return table;
}

}  // namespace

std::string benchPipelineName(const BenchPipeline& pipeline) {
  std::string name(shadingName(pipeline.shading));
  if (pipeline.toon != 0) name += "+" + toonFeatureNames(pipeline.toon);
  return name;
}

BenchOptions defaultBenchOptions(bool quick) {
  BenchOptions options;
  options.quick = quick;
  if (quick) {
    options.pipelines = {Shading::Flat, Shading::Cel};
    options.sizes = {{160, 90}, {320, 180}};
    options.details = {8, 16};
    options.frames = 3;
    options.warmup = 1;
    options.rounds = 1;
    return options;
  }
  for (const ShadingInfo& info : kShadings) options.pipelines.push_back(info.shading);
  options.sizes = {{640, 360}, {1280, 720}, {1920, 1080}};
  options.details = {32, 64, 128, 256};
  return options;
}

BenchOptions parseBenchOptions(const std::vector<std::string>& arguments) {
  const bool quick = std::find(arguments.begin(), arguments.end(), "--quick") != arguments.end();
  BenchOptions options = defaultBenchOptions(quick);
  applyFlags(flags(), arguments, options, "model files go after --model");
  if (options.pipelines.empty()) throw UsageError("--pipelines: the list is empty");
  if (options.sizes.empty()) throw UsageError("--sizes: the list is empty");
  if (options.details.empty() && options.modelFiles.empty())
    throw UsageError("--details: the list is empty and no --model is given");
  return options;
}

std::string benchUsage() {
  const BenchOptions defaults = defaultBenchOptions(false);
  std::ostringstream text;
  text << "usage: celvk-bench [flags]\n"
          "Sweeps pipelines x sizes x meshes headless, timing every pass with GPU timestamps;\n"
          "prints a table and the ratios of each pipeline over flat and the exponents of time\n"
          "against pixels and triangles, all measured in this one run. Progress goes to stderr.\n"
          "Set LP_NUM_THREADS (lavapipe's threads) and keep the machine otherwise idle.\n\n";
  text << flagHelp(flags(), defaults);
  text << "\nPipelines: " << pipelineList()
       << "\nExit codes: 0 success, 1 benchmark failed, 2 bad flag or value.\n";
  return text.str();
}

}  // namespace celvk
