// The demo's Scene from its flags: the paper's array of models (built-ins and files, each
// at the origin, one shown at a time) with one light, or a scene file as one model (its
// models are parts of one composition) with its own lights and camera.
#pragma once

#include <string>
#include <vector>

#include "demo/demo_controller.h"
#include "demo/demo_options.h"

namespace celvk {

struct DemoScene {
  Scene scene;
  DemoState state;              // the initial pipeline, M, outline and view
  bool modelsFromFlags = true;  // false for a scene file (see DemoController)
  std::vector<std::string> warnings;
};

// Throws celvk::Error naming the file that failed to load.
// `aspect`: the view's width / height, to frame a scene file's camera.
DemoScene buildDemoScene(const DemoOptions& options, float aspect);

}  // namespace celvk
