// Image files: PNG written with libpng and read back exactly; another format stb_image reads
// (BMP); a format only OpenImageIO reads (TIFF), through the module io/image_file.cpp loads
// on first use; and the one-line errors naming the file.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/core/check.h"
#include "engine/io/image_file.h"
#include "tests/unit/loader_test_support.h"

namespace celvk::test {
namespace {

RgbaImage gradient(std::uint32_t width, std::uint32_t height) {
  RgbaImage image;
  image.width = width;
  image.height = height;
  image.pixels.resize(std::size_t(width) * height * 4);
  for (std::uint32_t y = 0; y < height; ++y)
    for (std::uint32_t x = 0; x < width; ++x) {
      std::uint8_t* p = &image.pixels[(std::size_t(y) * width + x) * 4];
      p[0] = std::uint8_t(x * 7 + y);
      p[1] = std::uint8_t(y * 13);
      p[2] = std::uint8_t(255 - x * 3);
      p[3] = std::uint8_t((x + y) * 29);  // alpha varies too: it must survive
    }
  return image;
}

void put16(std::string& bytes, std::uint32_t value) {
  bytes += char(value & 0xff);
  bytes += char((value >> 8) & 0xff);
}

void put32(std::string& bytes, std::uint32_t value) {
  put16(bytes, value & 0xffff);
  put16(bytes, value >> 16);
}

// A 24-bit uncompressed BMP of `image`'s colours: rows bottom-up, BGR, padded to 4 bytes.
std::string bmpOf(const RgbaImage& image) {
  const std::uint32_t row = (image.width * 3 + 3) / 4 * 4;
  std::string bytes = "BM";
  put32(bytes, 54 + row * image.height);
  put32(bytes, 0);
  put32(bytes, 54);
  put32(bytes, 40);
  put32(bytes, image.width);
  put32(bytes, image.height);
  put16(bytes, 1);
  put16(bytes, 24);
  for (int i = 0; i < 6; ++i) put32(bytes, 0);
  for (std::uint32_t y = image.height; y-- > 0;) {
    for (std::uint32_t x = 0; x < image.width; ++x) {
      const std::uint8_t* p = &image.pixels[(std::size_t(y) * image.width + x) * 4];
      bytes += char(p[2]);
      bytes += char(p[1]);
      bytes += char(p[0]);
    }
    bytes.append(row - image.width * 3, '\0');
  }
  return bytes;
}

// A little-endian uncompressed RGB TIFF, one strip: a format stb_image does not read.
std::string tiffOf(const RgbaImage& image) {
  std::string bytes = "II*";
  bytes += '\0';
  put32(bytes, 8);  // the IFD follows the header
  constexpr std::uint32_t kEntries = 9;
  const std::uint32_t bitsAt = 8 + 2 + kEntries * 12 + 4;
  const std::uint32_t pixelsAt = bitsAt + 6;
  const std::uint32_t pixelBytes = image.width * image.height * 3;
  put16(bytes, kEntries);
  auto entry = [&](std::uint32_t tag, std::uint32_t type, std::uint32_t count,
                   std::uint32_t value) {
    put16(bytes, tag);
    put16(bytes, type);
    put32(bytes, count);
    put32(bytes, value);
  };
  constexpr std::uint32_t kShort = 3, kLong = 4;
  entry(256, kLong, 1, image.width);   // ImageWidth
  entry(257, kLong, 1, image.height);  // ImageLength
  entry(258, kShort, 3, bitsAt);       // BitsPerSample: 8, 8, 8 at bitsAt
  entry(259, kShort, 1, 1);            // Compression: none
  entry(262, kShort, 1, 2);            // PhotometricInterpretation: RGB
  entry(273, kLong, 1, pixelsAt);      // StripOffsets
  entry(277, kShort, 1, 3);            // SamplesPerPixel
  entry(278, kLong, 1, image.height);  // RowsPerStrip
  entry(279, kLong, 1, pixelBytes);    // StripByteCounts
  put32(bytes, 0);                     // no next IFD
  for (int i = 0; i < 3; ++i) put16(bytes, 8);
  for (std::size_t i = 0; i < std::size_t(image.width) * image.height; ++i)
    bytes.append(reinterpret_cast<const char*>(&image.pixels[i * 4]), 3);
  return bytes;
}

RgbaImage opaque(RgbaImage image) {
  for (std::size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 255;
  return image;
}

std::string errorOf(const std::filesystem::path& path) {
  try {
    readImage(path);
  } catch (const Error& error) {
    return error.what();
  }
  return "";
}

TEST(ImageFile, PngRoundTripKeepsEveryByteAlphaIncluded) {
  test_support::ScratchDir scratch;
  for (const auto& [width, height] : {std::pair{1u, 1u}, std::pair{37u, 5u}, std::pair{3u, 64u}}) {
    const RgbaImage image = gradient(width, height);
    const std::filesystem::path file = scratch.path() / "round.png";
    writePng(file, image);
    const RgbaImage read = readImage(file);
    EXPECT_EQ(read.width, width);
    EXPECT_EQ(read.height, height);
    EXPECT_EQ(read.pixels, image.pixels);
  }
}

TEST(ImageFile, BmpIsReadByStbImage) {
  test_support::ScratchDir scratch;
  const RgbaImage image = opaque(gradient(5, 3));
  const RgbaImage read = readImage(scratch.write("colours.bmp", bmpOf(image)));
  EXPECT_EQ(read.width, 5u);
  EXPECT_EQ(read.pixels, image.pixels);
}

TEST(ImageFile, TiffIsReadThroughTheOpenImageIOModule) {
  test_support::ScratchDir scratch;
  const RgbaImage image = opaque(gradient(4, 6));
  const RgbaImage read = readImage(scratch.write("colours.tif", tiffOf(image)));
  EXPECT_EQ(read.width, 4u);
  EXPECT_EQ(read.height, 6u);
  EXPECT_EQ(read.pixels, image.pixels);
}

TEST(ImageFile, UnreadableFilesAreOneLineNamingTheFile) {
  test_support::ScratchDir scratch;
  const std::filesystem::path missing = scratch.path() / "missing.png";
  EXPECT_EQ(errorOf(missing).rfind("cannot read image " + missing.string() + ": ", 0), 0u)
      << errorOf(missing);
  const std::filesystem::path empty = scratch.write("empty.png", "");
  EXPECT_EQ(errorOf(empty), "cannot read image " + empty.string() + ": the file is empty");
  const std::filesystem::path text = scratch.write("text.png", "not a picture\n");
  const std::string error = errorOf(text);
  EXPECT_EQ(error.rfind("cannot read image " + text.string() + ": ", 0), 0u) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  // A PNG signature over garbage is a corrupt PNG, said so (OpenImageIO is not asked).
  const std::filesystem::path corrupt =
      scratch.write("corrupt.png", std::string("\x89PNG\r\n\x1a\n", 8) + "garbage");
  EXPECT_EQ(errorOf(corrupt), "cannot read image " + corrupt.string() + ": not a valid PNG file");
  // A header claiming 100000 x 100000 pixels is refused before anything is allocated.
  std::string huge = std::string("\x89PNG\r\n\x1a\n", 8) + std::string("\0\0\0\x0dIHDR", 8);
  put32(huge, 0);
  put32(huge, 0);
  huge[16] = char(0x00), huge[17] = char(0x01), huge[18] = char(0x86), huge[19] = char(0xa0);
  huge[20] = char(0x00), huge[21] = char(0x01), huge[22] = char(0x86), huge[23] = char(0xa0);
  const std::filesystem::path big = scratch.write("big.png", huge);
  EXPECT_NE(errorOf(big).find("100000x100000, larger than"), std::string::npos) << errorOf(big);
}

TEST(ImageFile, WritingIntoAMissingFolderNamesThePathAndLeavesNothing) {
  test_support::ScratchDir scratch;
  const std::filesystem::path file = scratch.path() / "no-such-folder" / "x.png";
  try {
    writePng(file, gradient(2, 2));
    FAIL() << "expected an error";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find(file.string()), std::string::npos) << error.what();
  }
  EXPECT_FALSE(std::filesystem::exists(file));
}

}  // namespace
}  // namespace celvk::test
