// The GPU copies of a scene's toon lookups (scene/toon_lookup.h), bound in set 0 at
// BINDING_TOON_RAMP and BINDING_TOON_XTOON. The ramp is RGBA32F read with texelFetch, so
// its factors are exact (a stop of 0.25 is 0.25, as toonify()'s band) and > 1 is allowed;
// the X-Toon map is RGBA8 UNORM sampled bilinear with clamped edges (its factors are
// clamped to 0..1), since an X-Toon map is a smooth image that bilinear filtering keeps smooth.
#pragma once

#include "engine/render/gpu_texture.h"
#include "engine/scene/scene.h"

namespace celvk {

class Context;

struct ToonTextures {
  GpuTexture ramp;
  GpuTexture xtoon;
};

// The scene's lookups, or the built-in defaults where it has none. Throws celvk::Error
// when one is larger than the device allows.
ToonTextures uploadToonTextures(const Context& context, const Scene& scene);

}  // namespace celvk
