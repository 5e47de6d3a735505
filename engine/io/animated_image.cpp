// The two encoders behind AnimatedImageWriter, and the read-back through OpenImageIO's module.
#include "engine/io/animated_image.h"

#include <webp/demux.h>
#include <webp/encode.h>
#include <webp/mux.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <string_view>

#include "engine/core/atomic_file.h"
#include "engine/core/check.h"
#include "engine/core/file_bytes.h"
#include "engine/io/oiio_library.h"

namespace celvk {

std::optional<AnimatedImageFormat> animatedImageFormatFor(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  if (extension == ".gif") return AnimatedImageFormat::Gif;
  if (extension == ".webp") return AnimatedImageFormat::WebP;
  return std::nullopt;
}

std::string animatedImageExtensions() {
  return ".gif or .webp";
}

std::uint32_t gifFrameDelay(std::uint32_t fps) {
  return std::max<std::uint32_t>(
      2, static_cast<std::uint32_t>(std::lround(100.0 / double(std::max<std::uint32_t>(fps, 1)))));
}

// Frames in, the file's bytes out; throws celvk::Error with the reason alone (the writer
// names the file).
class AnimatedImageWriter::Encoder {
 public:
  virtual ~Encoder() = default;
  virtual void add(const RgbaImage& frame) = 0;
  // The whole file; valid while the encoder lives.
  virtual std::string_view finish() = 0;
};

namespace {

class GifEncoder final : public AnimatedImageWriter::Encoder {
 public:
  GifEncoder(std::uint32_t width, std::uint32_t height, std::uint32_t fps)
      : library_(oiioLibrary()) {
    if (!library_.loaded()) throw Error(library_.why);
    char error[512] = {};
    gif_ = library_.beginGif(width, height, gifFrameDelay(fps), error);
    if (!gif_) throw Error(error);
  }
  ~GifEncoder() override { library_.endGif(gif_); }

  void add(const RgbaImage& frame) override {
    char error[512] = {};
    if (!library_.addGifFrame(gif_, frame.pixels.data(), error)) throw Error(error);
  }

  std::string_view finish() override {
    char error[512] = {};
    const std::uint8_t* bytes = nullptr;
    std::size_t size = 0;
    if (!library_.finishGif(gif_, &bytes, &size, error)) throw Error(error);
    return {reinterpret_cast<const char*>(bytes), size};
  }

 private:
  const OiioLibrary& library_;
  GifEncoding* gif_ = nullptr;
};

class WebPEncoder final : public AnimatedImageWriter::Encoder {
 public:
  WebPEncoder(std::uint32_t width, std::uint32_t height, const AnimatedImageSettings& settings)
      : width_(width), height_(height), fps_(settings.fps) {
    WebPAnimEncoderOptions options;
    if (!WebPAnimEncoderOptionsInit(&options)) throw Error("libwebp's version does not match");
    options.anim_params.loop_count = 0;  // forever
    // Lossless frames stay lossless: no lossy sub-rectangles mixed in.
    options.allow_mixed = 0;
    encoder_ = WebPAnimEncoderNew(int(width), int(height), &options);
    if (!encoder_) throw Error("libwebp cannot start an animation of this size");
    if (!WebPConfigInit(&config_)) throw Error("libwebp's version does not match");
    if (settings.webpQuality) {
      config_.lossless = 0;
      config_.quality = *settings.webpQuality;
    } else {
      config_.lossless = 1;
      // Renders are flat bands: the default effort is within a few percent of the highest
      // in size at a fraction of its time.
      config_.quality = 75.0f;
      config_.exact = 1;  // keep the colour under transparent pixels too
    }
    if (!WebPValidateConfig(&config_)) throw Error("libwebp refuses the encoding settings");
  }
  ~WebPEncoder() override {
    WebPDataClear(&data_);
    WebPAnimEncoderDelete(encoder_);
  }

  void add(const RgbaImage& frame) override {
    WebPPicture picture;
    if (!WebPPictureInit(&picture)) throw Error("libwebp's version does not match");
    picture.use_argb = 1;
    picture.width = int(width_);
    picture.height = int(height_);
    if (!WebPPictureImportRGBA(&picture, frame.pixels.data(), int(width_) * 4))
      throw Error("out of memory for a WebP frame");
    const int added = WebPAnimEncoderAdd(encoder_, &picture, timestamp(frames_), &config_);
    WebPPictureFree(&picture);
    if (!added) throw Error(std::string("libwebp: ") + WebPAnimEncoderGetError(encoder_));
    ++frames_;
  }

  std::string_view finish() override {
    if (!WebPAnimEncoderAdd(encoder_, nullptr, timestamp(frames_), nullptr) ||
        !WebPAnimEncoderAssemble(encoder_, &data_))
      throw Error(std::string("libwebp: ") + WebPAnimEncoderGetError(encoder_));
    return {reinterpret_cast<const char*>(data_.bytes), data_.size};
  }

 private:
  // Frame i starts at i / fps seconds, in WebP's milliseconds: durations of 33 and 34 ms
  // alternate at 30 fps, so the animation keeps its rate over any length.
  int timestamp(std::uint32_t frame) const {
    return int(std::llround(double(frame) * 1000.0 / double(fps_)));
  }

  std::uint32_t width_;
  std::uint32_t height_;
  std::uint32_t fps_;
  std::uint32_t frames_ = 0;
  WebPAnimEncoder* encoder_ = nullptr;
  WebPConfig config_{};
  WebPData data_{};
};

}  // namespace

AnimatedImageWriter::AnimatedImageWriter(std::filesystem::path path, AnimatedImageFormat format,
                                         std::uint32_t width, std::uint32_t height,
                                         const AnimatedImageSettings& settings)
    : path_(std::move(path)), width_(width), height_(height) {
  try {
    if (width == 0 || height == 0) throw Error("the frames are empty");
    if (settings.fps == 0) throw Error("a frame rate of 0");
    if (format == AnimatedImageFormat::Gif) {
      if (width > 65535 || height > 65535)
        throw Error("GIF frames are at most 65535 pixels a side");
      encoder_ = std::make_unique<GifEncoder>(width, height, settings.fps);
    } else {
      if (width > WEBP_MAX_DIMENSION || height > WEBP_MAX_DIMENSION)
        throw Error("WebP frames are at most " + std::to_string(WEBP_MAX_DIMENSION) +
                    " pixels a side");
      if (settings.webpQuality &&
          !(*settings.webpQuality >= 0.0f && *settings.webpQuality <= 100.0f))
        throw Error("a WebP quality outside 0..100");
      encoder_ = std::make_unique<WebPEncoder>(width, height, settings);
    }
  } catch (const Error& error) {
    throw Error("cannot write " + path_.string() + ": " + error.what());
  }
}

AnimatedImageWriter::~AnimatedImageWriter() = default;

void AnimatedImageWriter::add(const RgbaImage& frame) {
  try {
    if (finished_) throw Error("a frame after the file was written");
    if (frame.width != width_ || frame.height != height_ ||
        frame.pixels.size() != std::size_t(width_) * height_ * 4)
      throw Error("a " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                  " frame in a " + std::to_string(width_) + "x" + std::to_string(height_) +
                  " animation");
    encoder_->add(frame);
  } catch (const Error& error) {
    throw Error("cannot write " + path_.string() + ": " + error.what());
  }
  ++frames_;
}

void AnimatedImageWriter::finish() {
  std::string_view bytes;
  try {
    if (finished_) throw Error("it was written already");
    if (frames_ == 0) throw Error("no frames to write");
    bytes = encoder_->finish();
  } catch (const Error& error) {
    throw Error("cannot write " + path_.string() + ": " + error.what());
  }
  finished_ = true;
  writeFileAtomically(path_, bytes);  // names the file itself
}

namespace {

// The largest side and the most bytes of frames read back, as for OpenImageIO's reader
// (io/oiio_module.cpp).
constexpr std::uint32_t kMaxReadSide = 16384;
constexpr std::size_t kMaxReadBytes = std::size_t(8) << 30;

bool isWebP(std::string_view bytes) {
  return bytes.size() >= 12 && bytes.substr(0, 4) == "RIFF" && bytes.substr(8, 4) == "WEBP";
}

// Through libwebp's animation decoder, which composes each frame onto the canvas and gives
// its end time: the rate is the frames over the whole duration.
AnimatedImage readWebP(const std::filesystem::path& path, const std::string& bytes) {
  const auto fail = [&](const std::string& why) {
    return Error("cannot read " + path.string() + ": " + why);
  };
  WebPAnimDecoderOptions options;
  if (!WebPAnimDecoderOptionsInit(&options)) throw fail("libwebp's version does not match");
  options.color_mode = MODE_RGBA;
  options.use_threads = 0;
  const WebPData data{reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()};
  const std::unique_ptr<WebPAnimDecoder, void (*)(WebPAnimDecoder*)> decoder(
      WebPAnimDecoderNew(&data, &options), WebPAnimDecoderDelete);
  if (!decoder) throw fail("not a valid WebP file");
  WebPAnimInfo info;
  if (!WebPAnimDecoderGetInfo(decoder.get(), &info)) throw fail("not a valid WebP file");
  if (info.canvas_width > kMaxReadSide || info.canvas_height > kMaxReadSide)
    throw fail("it is " + std::to_string(info.canvas_width) + "x" +
               std::to_string(info.canvas_height) + ", larger than the " +
               std::to_string(kMaxReadSide) + " pixels per side allowed");
  const std::size_t frameBytes = std::size_t(info.canvas_width) * info.canvas_height * 4;
  if (frameBytes * info.frame_count > kMaxReadBytes)
    throw fail("its frames hold more than " + std::to_string(kMaxReadBytes >> 30) +
               " GiB of pixels");
  AnimatedImage animation;
  animation.width = info.canvas_width;
  animation.height = info.canvas_height;
  animation.loopCount = std::int32_t(info.loop_count);
  int end = 0;
  while (WebPAnimDecoderHasMoreFrames(decoder.get())) {
    std::uint8_t* canvas = nullptr;
    if (!WebPAnimDecoderGetNext(decoder.get(), &canvas, &end))
      throw fail("frame " + std::to_string(animation.frames.size()) + " does not decode");
    RgbaImage& frame = animation.frames.emplace_back();
    frame.width = info.canvas_width;
    frame.height = info.canvas_height;
    frame.pixels.assign(canvas, canvas + frameBytes);
  }
  if (end > 0) animation.fps = double(animation.frames.size()) * 1000.0 / double(end);
  return animation;
}

// Through OpenImageIO's module: GIF and every other format it reads.
AnimatedImage readAnimationWithOpenImageIO(const std::filesystem::path& path) {
  const OiioLibrary& library = oiioLibrary();
  if (!library.loaded()) throw Error("cannot read " + path.string() + ": " + library.why);
  AnimationResult result{};
  library.readAnimation(path.c_str(), &result);
  struct Release {
    const OiioLibrary& library;
    AnimationResult& result;
    ~Release() { library.freeAnimation(&result); }
  } release{library, result};
  if (result.error[0] != '\0') throw Error("cannot read " + path.string() + ": " + result.error);
  AnimatedImage animation;
  animation.width = result.width;
  animation.height = result.height;
  animation.loopCount = result.loopCount;
  if (result.fpsDenominator != 0)
    animation.fps = double(result.fpsNumerator) / double(result.fpsDenominator);
  const std::size_t frameBytes = std::size_t(result.width) * result.height * 4;
  animation.frames.resize(result.frameCount);
  for (std::uint32_t i = 0; i < result.frameCount; ++i) {
    RgbaImage& frame = animation.frames[i];
    frame.width = result.width;
    frame.height = result.height;
    frame.pixels.assign(result.pixels + i * frameBytes, result.pixels + (i + 1) * frameBytes);
  }
  return animation;
}

}  // namespace

AnimatedImage readAnimatedImage(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path))
    throw Error("cannot read " + path.string() + ": no such file");
  const std::string bytes = readFileBytes(path);
  if (isWebP(bytes)) return readWebP(path, bytes);
  return readAnimationWithOpenImageIO(path);
}

}  // namespace celvk
