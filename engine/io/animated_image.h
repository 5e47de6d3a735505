// Animated GIF and WebP files of rendered frames (celvk-render --sequence FILE.gif, the
// demo's Record), written whole or not at all, and read back frame by frame.
// GIF goes through OpenImageIO's writer (in its module, io/oiio_module.h): a palette of its
// own for each frame, Floyd-Steinberg dithered, frame delays in GIF's hundredths of a second.
// WebP goes through libwebp's animation encoder: lossless by default, lossy at a quality.
// Both loop forever. The encoded file is held in memory and written by temporary file and
// rename (core/atomic_file.h), since neither encoder checks its own writes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/scene/rgba_image.h"

namespace celvk {

enum class AnimatedImageFormat { Gif, WebP };

// The format a file name asks for by its extension (.gif, .webp, in any case).
std::optional<AnimatedImageFormat> animatedImageFormatFor(const std::filesystem::path& path);

// The extensions animatedImageFormatFor knows, for messages: ".gif or .webp".
std::string animatedImageExtensions();

struct AnimatedImageSettings {
  std::uint32_t fps = 24;
  // WebP only: lossy at this quality (0..100); absent, lossless (every pixel kept exactly).
  std::optional<float> webpQuality;
};

// A GIF frame's delay in hundredths of a second at `fps`: the nearest, and at least 2,
// since browsers slow a shorter delay down to 10. So a GIF plays at 100 / delay frames a
// second: 24 fps as 25, 30 as 33.3, 60 as 50.
std::uint32_t gifFrameDelay(std::uint32_t fps);

class AnimatedImageWriter {
 public:
  // Nothing is written before finish(). Throws celvk::Error naming the file when its
  // encoder cannot start (for GIF: when OpenImageIO's module cannot be loaded).
  AnimatedImageWriter(std::filesystem::path path, AnimatedImageFormat format, std::uint32_t width,
                      std::uint32_t height, const AnimatedImageSettings& settings);
  ~AnimatedImageWriter();
  AnimatedImageWriter(const AnimatedImageWriter&) = delete;
  AnimatedImageWriter& operator=(const AnimatedImageWriter&) = delete;

  // The next frame, shown 1 / fps seconds after the one before; its size must be the
  // writer's. Throws celvk::Error naming the file.
  void add(const RgbaImage& frame);
  // Writes the file whole (at least one frame added); throws celvk::Error naming it, and
  // then no file is left. The writer takes no frame afterwards.
  void finish();

  std::uint32_t frameCount() const { return frames_; }
  std::uint32_t width() const { return width_; }
  std::uint32_t height() const { return height_; }

  class Encoder;  // GIF or WebP (animated_image.cpp)

 private:
  std::filesystem::path path_;
  std::uint32_t width_;
  std::uint32_t height_;
  std::uint32_t frames_ = 0;
  bool finished_ = false;
  std::unique_ptr<Encoder> encoder_;
};

// An animated image as its frames, each the whole picture at its time.
struct AnimatedImage {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  double fps = 0.0;             // the file's frame rate; 0 when it does not give one
  std::int32_t loopCount = -1;  // 0: forever; -1 when the file does not say
  std::vector<RgbaImage> frames;
};

// Reads every frame of an animated WebP (through libwebp, which gives its frame times) or
// GIF (or any image OpenImageIO reads, through its module; a still is one frame). A WebP's
// fps is its frames over its whole duration. Throws celvk::Error naming the file.
AnimatedImage readAnimatedImage(const std::filesystem::path& path);

}  // namespace celvk
