// The demo's Scene from its flags: the paper's array of models (built-ins and files, each
// at the origin, one shown at a time) with one light, or a scene file as one model (its
// models are parts of one composition) with its own lights and camera.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "apps/demo/demo_controller.h"
#include "apps/demo/demo_options.h"
#include "engine/io/scene_writer.h"

namespace celvk {

// Where the demo's models came from, so that its state can be saved as a scene file: per
// model of Scene::models, the scene-file models it is made of (one for a --model; all of a
// --scene file's, which the demo shows as one model), each with its range of materials.
struct DemoModelPart {
  SavedModel saved;  // source (absolute, or builtin:NAME), detail, transform
  std::uint32_t firstMaterial = 0;
  std::uint32_t materialCount = 0;
};
struct DemoSources {
  std::vector<std::vector<DemoModelPart>> models;  // one per Scene::models entry
  ToonLookupSource ramp;                           // --ramp, the file's, or one loaded since
  ToonLookupSource xtoon;
  // The scene file's camera "turntable", kept for Save scene (the live view turns only
  // when its turntable is switched on, DemoState::turntable).
  std::optional<float> turntable;
};

struct DemoScene {
  Scene scene;
  DemoSources sources;
  DemoState state;              // the initial pipeline, M, outline and view
  bool modelsFromFlags = true;  // false for a scene file (see DemoController)
  std::vector<std::string> warnings;
};

// Throws celvk::Error naming the file that failed to load.
// `aspect`: the view's width / height, to frame a scene file's camera.
DemoScene buildDemoScene(const DemoOptions& options, float aspect);

// What "Save scene" writes: the model shown with its materials as tuned, the lights, the
// camera, the background, and the pipeline (flat with the lighting off), M, outline, toon
// options (debug view included), shadows and toon lookups, so that celvk-render --scene
// draws the picture the demo's screenshot shows. The wireframe, the winding, the split
// view and the animation's pose are not in the format and are not saved.
SceneFileContents demoSceneContents(const DemoController& controller, const DemoSources& sources);

}  // namespace celvk
