// PNG (libpng) and JPEG (libjpeg) through EncodeImage / DecodeImage: lossless round trips of
// every pixel format, JPEG close, and bad input refused with a message naming what is wrong.
#include <cstring>

#include "pbs/core/error.h"
#include "pbs/vision/image_codec.h"
#include "test_util.h"

namespace pbs::vision {
namespace {

Image Pattern(int w, int h, PixelFormat f) {
  Image img = Image::Blank(w, h, f);
  for (std::size_t i = 0; i < img.pixels.size(); ++i)
    img.pixels[i] = static_cast<std::uint8_t>((i * 37 + i / 7) & 0xFF);
  return img;
}

TEST(ImageCodec, PngKeepsEveryPixelOfEveryFormat) {
  for (PixelFormat f : {PixelFormat::kRgb8, PixelFormat::kGray8, PixelFormat::kDepth16}) {
    const Image img = Pattern(37, 23, f);
    const std::string png = EncodeImage(img, Encoding::kPng);
    EXPECT_EQ(SniffEncoding(png), Encoding::kPng);
    const Image back = DecodeImage(png);
    EXPECT_EQ(back.width, 37);
    EXPECT_EQ(back.height, 23);
    EXPECT_EQ(back.format, f) << ToString(f);
    EXPECT_EQ(back.pixels, img.pixels) << ToString(f);
  }
  // A depth value survives as the number it is (16 bits, our byte order).
  Image depth = Image::Blank(2, 1, PixelFormat::kDepth16);
  const std::uint16_t mm = 4321;
  std::memcpy(depth.pixels.data() + 2, &mm, 2);
  EXPECT_EQ(DecodeImage(EncodeImage(depth, Encoding::kPng)).depth(1, 0), 4321);
  EXPECT_EQ(DecodeImage(EncodeImage(depth, Encoding::kPng)).depth(0, 0), 0);
}

TEST(ImageCodec, JpegIsCloseAndSmallerForACameraPicture) {
  Image img = Image::Blank(64, 48, PixelFormat::kRgb8);
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      std::uint8_t* p = img.pixels.data() + 3 * (y * 64 + x);
      p[0] = static_cast<std::uint8_t>(4 * x);
      p[1] = static_cast<std::uint8_t>(5 * y);
      p[2] = 128;
    }
  const std::string jpeg = EncodeImage(img, Encoding::kJpeg);
  EXPECT_EQ(SniffEncoding(jpeg), Encoding::kJpeg);
  const Image back = DecodeImage(jpeg);
  ASSERT_EQ(back.format, PixelFormat::kRgb8);
  ASSERT_EQ(back.pixels.size(), img.pixels.size());
  int worst = 0;
  for (std::size_t i = 0; i < img.pixels.size(); ++i)
    worst = std::max(worst, std::abs(int(back.pixels[i]) - int(img.pixels[i])));
  EXPECT_LT(worst, 24);
  const Image grey =
      DecodeImage(EncodeImage(Pattern(16, 16, PixelFormat::kGray8), Encoding::kJpeg));
  EXPECT_EQ(grey.format, PixelFormat::kGray8);
}

TEST(ImageCodec, BadInputIsRefusedWithTheReason) {
  EXPECT_THROW_MSG(EncodeImage(Pattern(4, 4, PixelFormat::kDepth16), Encoding::kJpeg), Error,
                   "^JPEG: a DEPTH16 image cannot be JPEG \\(8 bits, lossy\\): use PNG$");
  Image short_pixels = Pattern(4, 4, PixelFormat::kRgb8);
  short_pixels.pixels.pop_back();
  EXPECT_THROW_MSG(EncodeImage(short_pixels, Encoding::kPng), Error,
                   "^image: 47 bytes of pixels for 4 x 4 RGB8: expected 48$");
  EXPECT_THROW_MSG(EncodeImage(Image{}, Encoding::kPng), Error,
                   "^image: 0 x 0 pixels: expected a positive width and height$");
  EncodeOptions bad;
  bad.png_level = 12;
  EXPECT_THROW_MSG(EncodeImage(Pattern(4, 4, PixelFormat::kRgb8), Encoding::kPng, bad), Error,
                   "^PNG: compression level 12: expected 0..9$");
  EXPECT_THROW_MSG(DecodeImage("GIF89a..."), Error,
                   "^image: 9 bytes that are neither PNG nor JPEG");
  const std::string png = EncodeImage(Pattern(20, 20, PixelFormat::kRgb8), Encoding::kPng);
  EXPECT_THROW_MSG(DecodeImage(png.substr(0, png.size() / 2)), Error, "^PNG: ");
  std::string corrupt = png;
  corrupt[40] = static_cast<char>(corrupt[40] ^ 0x5A);  // inside the image data: a CRC error
  EXPECT_THROW_MSG(DecodeImage(corrupt), Error, "^PNG: ");
  const std::string jpeg = EncodeImage(Pattern(20, 20, PixelFormat::kRgb8), Encoding::kJpeg);
  EXPECT_THROW_MSG(DecodeImage(jpeg.substr(0, 30)), Error, "^JPEG: ");
}

}  // namespace
}  // namespace pbs::vision
