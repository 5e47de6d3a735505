// celvk-demo's command line: celvk-render's scene, pipeline and outline flags, plus the
// window's (present mode, compare view, scripted input, benchmark mode). Pure parsing, so
// the unit tests check every message without a window or a GPU.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "apps/common/render_options.h"

namespace celvk {

enum class PresentMode { Fifo, Mailbox, Immediate };
// How frames reach the window. Auto: X11 shared memory on a software device (lavapipe),
// where the swapchain's present copies each frame over the socket; the swapchain elsewhere.
enum class PresentPath { Auto, Swapchain, X11Shm };

struct DemoOptions {
  RenderOptions render;             // --scene, --pipeline, --levels, --size, --outline...
  std::vector<std::string> models;  // every --model, in order: the paper's array of models
  PresentMode presentMode = PresentMode::Fifo;
  bool presentModeGiven = false;
  PresentPath presentPath = PresentPath::Auto;
  bool compare = false;  // start in the split view
  std::array<Shading, 2> compareShadings{Shading::Gouraud, Shading::Cel};
  std::string script;               // scripted input, see demo_script.h
  std::string screenshotDir = ".";  // where the screenshot key writes
  // GLSL watched for shader hot reload; empty: the source tree's shaders/ (known from the
  // build), when it exists. Not watched with --benchmark.
  std::string shaderSource;
  std::uint32_t exitAfter = 0;  // --frames N without --benchmark: quit after N frames
  bool benchmark = false;
  bool paused = false;  // --paused: the animation starts paused (Space plays it)
  // --overlay on|off: the tuning overlay (tuning_overlay.h); unset: on, except with
  // --benchmark (which measures the picture alone unless asked).
  std::optional<bool> overlay;
  bool overlayShown() const { return overlay.value_or(!benchmark); }
  bool headless = false;               // render the compare figure to --out without a window
  std::string out = "celvk-demo.png";  // the headless figure
  bool help = false;
  std::set<std::string> given;
};

// The built-ins shown when no --model or --scene is given.
std::vector<std::string> defaultDemoModels();

// Throws UsageError naming the flag. `arguments` excludes the program name.
DemoOptions parseDemoOptions(const std::vector<std::string>& arguments);

// --help: the flags with their defaults, then the key map.
std::string demoUsage();

}  // namespace celvk
