// Builds the Scene celvk-render draws from its flags: a built-in mesh or a model file with
// one light and an auto-framed camera, or a JSON scene file. Loader warnings come back to
// the caller to print; errors are celvk::Error naming the file.
#pragma once

#include <string>
#include <vector>

#include "render/render_options.h"
#include "scene/scene.h"

namespace celvk {

struct RenderScene {
  Scene scene;
  Shading shading = Shading::Cel;
  std::uint32_t levels = 4;
  OutlineSettings outline;
  std::vector<std::string> warnings;
};

// `aspect` is the output's width / height, for framing.
RenderScene buildRenderScene(const RenderOptions& options, float aspect);

}  // namespace celvk
