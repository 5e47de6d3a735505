// PNG output (encoded in memory, written by temporary file and rename); image input
// converted to RGBA8.
#include "io/image_file.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <string_view>

#include "core/check.h"
#include "io/atomic_file.h"

namespace celvk {

void writePng(const std::filesystem::path& path, const RgbaImage& image) {
  auto fail = [&](const std::string& why) {
    throw Error("cannot write " + path.string() + ": " + why);
  };
  // Encoded in memory, then written by writeFileAtomically, which checks every write: the
  // PNG writer's own file output ignores a full disk and would leave a truncated file.
  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput memory(bytes);
  std::unique_ptr<OIIO::ImageOutput> output = OIIO::ImageOutput::create("png");
  if (!output) fail("OpenImageIO has no PNG writer");
  if (!output->set_ioproxy(&memory)) fail("OpenImageIO's PNG writer cannot write to memory");
  const OIIO::ImageSpec spec(static_cast<int>(image.width), static_cast<int>(image.height), 4,
                             OIIO::TypeDesc::UINT8);
  if (!output->open(path.filename().string(), spec)) fail(output->geterror());
  if (!output->write_image(OIIO::TypeDesc::UINT8, image.pixels.data())) {
    const std::string why = output->geterror();
    output->close();
    fail(why);
  }
  if (!output->close()) fail(output->geterror());
  writeFileAtomically(path,
                      std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

RgbaImage readImage(const std::filesystem::path& path) {
  std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::open(path.string());
  if (!input) throw Error("cannot read image " + path.string() + ": " + OIIO::geterror());
  const OIIO::ImageSpec& spec = input->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    throw Error("cannot read image " + path.string() + ": empty image");
  RgbaImage image;
  image.width = static_cast<uint32_t>(spec.width);
  image.height = static_cast<uint32_t>(spec.height);
  const int channels = spec.nchannels;
  std::vector<uint8_t> source(size_t(image.width) * image.height * channels);
  if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, source.data()))
    throw Error("cannot read image " + path.string() + ": " + input->geterror());
  image.pixels.resize(size_t(image.width) * image.height * 4);
  for (size_t i = 0; i < size_t(image.width) * image.height; ++i) {
    const uint8_t* in = &source[i * channels];
    uint8_t* out = &image.pixels[i * 4];
    if (channels >= 3) {
      out[0] = in[0], out[1] = in[1], out[2] = in[2];
      out[3] = channels >= 4 ? in[3] : 255;
    } else {  // grey, or grey and alpha
      out[0] = out[1] = out[2] = in[0];
      out[3] = channels == 2 ? in[1] : 255;
    }
  }
  return image;
}

}  // namespace celvk
