// libpng and libjpeg report errors by longjmp. Each library call sequence therefore runs in a
// function of its own whose locals are plain data (no destructors are skipped by the jump), and
// its result is turned into a pbs::Error by the caller.
#include "pbs/vision/image_codec.h"

#include <png.h>
// jpeglib.h needs FILE and size_t first.
#include <jpeglib.h>
#include <setjmp.h>
#include <cstdio>
#include <cstring>

#include "pbs/core/error.h"

namespace pbs::vision {
namespace {

constexpr unsigned char kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};

// --- PNG --------------------------------------------------------------------------------

struct PngContext {
  std::string* out = nullptr;         // write: the file grows here
  const unsigned char* in = nullptr;  // read: the file
  std::size_t in_size = 0, in_at = 0;
  char message[256] = {0};
};

void PngError(png_structp png, png_const_charp text) {
  auto* c = static_cast<PngContext*>(png_get_error_ptr(png));
  std::snprintf(c->message, sizeof c->message, "%s", text);
  png_longjmp(png, 1);
}

void PngWarning(png_structp, png_const_charp) {}

void PngWrite(png_structp png, png_bytep data, png_size_t n) {
  auto* c = static_cast<PngContext*>(png_get_io_ptr(png));
  c->out->append(reinterpret_cast<const char*>(data), n);
}

void PngFlush(png_structp) {}

void PngRead(png_structp png, png_bytep data, png_size_t n) {
  auto* c = static_cast<PngContext*>(png_get_io_ptr(png));
  if (c->in_size - c->in_at < n) png_error(png, "the file ends early (truncated)");
  std::memcpy(data, c->in + c->in_at, n);
  c->in_at += n;
}

bool WritePng(const Image& image, int level, PngContext* c) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, c, PngError, PngWarning);
  if (!png) {
    std::snprintf(c->message, sizeof c->message, "out of memory");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, c, PngWrite, PngFlush);
  png_set_compression_level(png, level);
  // Sub and Up are cheap and catch what a camera picture and a depth image have: runs along a
  // row, and smooth surfaces from row to row.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB | PNG_FILTER_UP);
  const int colour = image.format == PixelFormat::kRgb8 ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_GRAY;
  const int depth = image.format == PixelFormat::kDepth16 ? 16 : 8;
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), depth, colour, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_write_info(png, info);
  if (depth == 16) {
    const std::uint16_t probe = 1;
    unsigned char first = 0;
    std::memcpy(&first, &probe, 1);
    if (first == 1) png_set_swap(png);  // PNG is big-endian, the pixels are in ours
  }
  const std::size_t stride = static_cast<std::size_t>(image.width) * image.bytes_per_pixel();
  for (int y = 0; y < image.height; ++y)
    png_write_row(png, const_cast<png_bytep>(image.pixels.data() + stride * y));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

struct PngHeader {
  png_uint_32 width = 0, height = 0;
  int format = 0;  // 0 rgb8, 1 gray8, 2 gray16
};

// Reads the file into `pixels`, which the caller sized by `header` once the first call (with
// pixels null) returned it.
bool ReadPng(PngContext* c, PngHeader* header, unsigned char* pixels, std::size_t capacity) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, c, PngError, PngWarning);
  if (!png) {
    std::snprintf(c->message, sizeof c->message, "out of memory");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  c->in_at = 0;
  png_set_read_fn(png, c, PngRead);
  png_read_info(png, info);
  const int colour = png_get_color_type(png, info);
  const int bit_depth = png_get_bit_depth(png, info);
  png_set_strip_alpha(png);
  if (colour == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  const bool grey = colour == PNG_COLOR_TYPE_GRAY || colour == PNG_COLOR_TYPE_GRAY_ALPHA;
  if (grey && bit_depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (!(grey && bit_depth == 16)) png_set_strip_16(png);
  png_read_update_info(png, info);
  header->width = png_get_image_width(png, info);
  header->height = png_get_image_height(png, info);
  header->format = !grey ? 0 : bit_depth == 16 ? 2 : 1;
  if (pixels) {
    if (header->format == 2) {
      const std::uint16_t probe = 1;
      unsigned char first = 0;
      std::memcpy(&first, &probe, 1);
      if (first == 1) png_set_swap(png);
    }
    const std::size_t stride = png_get_rowbytes(png, info);
    if (stride * header->height > capacity) png_error(png, "unexpected row size");
    for (png_uint_32 y = 0; y < header->height; ++y)
      png_read_row(png, pixels + stride * y, nullptr);
    png_read_end(png, nullptr);
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

// --- JPEG -------------------------------------------------------------------------------

struct JpegError {
  jpeg_error_mgr manager;
  jmp_buf jump;
  char message[JMSG_LENGTH_MAX] = {0};
};

void JpegExit(j_common_ptr cinfo) {
  auto* e = reinterpret_cast<JpegError*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, e->message);
  longjmp(e->jump, 1);
}

void JpegSilent(j_common_ptr, int) {}

// Decoding: a warning (a premature end, corrupt data) means a broken picture, not a grey one.
void JpegStrict(j_common_ptr cinfo, int level) {
  if (level < 0) JpegExit(cinfo);
}

// `out` and `out_size` come back from libjpeg's memory destination (malloc'ed, freed by us).
bool WriteJpeg(const Image& image, int quality, JpegError* err, unsigned char** out,
               unsigned long* out_size) {
  jpeg_compress_struct cinfo;
  cinfo.err = jpeg_std_error(&err->manager);
  err->manager.error_exit = JpegExit;
  err->manager.emit_message = JpegSilent;
  if (setjmp(err->jump)) {
    jpeg_destroy_compress(&cinfo);
    return false;
  }
  jpeg_create_compress(&cinfo);
  jpeg_mem_dest(&cinfo, out, out_size);
  cinfo.image_width = static_cast<JDIMENSION>(image.width);
  cinfo.image_height = static_cast<JDIMENSION>(image.height);
  const bool rgb = image.format == PixelFormat::kRgb8;
  cinfo.input_components = rgb ? 3 : 1;
  cinfo.in_color_space = rgb ? JCS_RGB : JCS_GRAYSCALE;
  jpeg_set_defaults(&cinfo);
  jpeg_set_quality(&cinfo, quality, TRUE);
  cinfo.dct_method = JDCT_ISLOW;
  jpeg_start_compress(&cinfo, TRUE);
  const std::size_t stride = static_cast<std::size_t>(image.width) * image.bytes_per_pixel();
  while (cinfo.next_scanline < cinfo.image_height) {
    JSAMPROW row = const_cast<JSAMPROW>(image.pixels.data() + stride * cinfo.next_scanline);
    jpeg_write_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_compress(&cinfo);
  jpeg_destroy_compress(&cinfo);
  return true;
}

struct JpegHeader {
  JDIMENSION width = 0, height = 0;
  int components = 0;
};

bool ReadJpeg(const unsigned char* data, std::size_t size, JpegError* err, JpegHeader* header,
              unsigned char* pixels, std::size_t capacity) {
  jpeg_decompress_struct cinfo;
  cinfo.err = jpeg_std_error(&err->manager);
  err->manager.error_exit = JpegExit;
  err->manager.emit_message = JpegStrict;
  if (setjmp(err->jump)) {
    jpeg_destroy_decompress(&cinfo);
    return false;
  }
  jpeg_create_decompress(&cinfo);
  jpeg_mem_src(&cinfo, const_cast<unsigned char*>(data), static_cast<unsigned long>(size));
  jpeg_read_header(&cinfo, TRUE);
  cinfo.out_color_space = cinfo.jpeg_color_space == JCS_GRAYSCALE ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_start_decompress(&cinfo);
  header->width = cinfo.output_width;
  header->height = cinfo.output_height;
  header->components = cinfo.output_components;
  if (pixels) {
    const std::size_t stride = static_cast<std::size_t>(cinfo.output_width) *
                               static_cast<std::size_t>(cinfo.output_components);
    if (stride * cinfo.output_height > capacity) {
      std::snprintf(err->message, sizeof err->message, "unexpected image size");
      jpeg_destroy_decompress(&cinfo);
      return false;
    }
    while (cinfo.output_scanline < cinfo.output_height) {
      JSAMPROW row = pixels + stride * cinfo.output_scanline;
      jpeg_read_scanlines(&cinfo, &row, 1);
    }
    jpeg_finish_decompress(&cinfo);
  }
  jpeg_destroy_decompress(&cinfo);
  return true;
}

void CheckImage(const Image& image) {
  if (image.width <= 0 || image.height <= 0)
    throw Error("image: " + std::to_string(image.width) + " x " + std::to_string(image.height) +
                " pixels: expected a positive width and height");
  const std::size_t want = static_cast<std::size_t>(image.width) *
                           static_cast<std::size_t>(image.height) * image.bytes_per_pixel();
  if (image.pixels.size() != want)
    throw Error("image: " + std::to_string(image.pixels.size()) + " bytes of pixels for " +
                std::to_string(image.width) + " x " + std::to_string(image.height) + " " +
                ToString(image.format) + ": expected " + std::to_string(want));
}

}  // namespace

Encoding SniffEncoding(std::string_view bytes) {
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), kPngSignature, 8) == 0) return Encoding::kPng;
  if (bytes.size() >= 3 && static_cast<unsigned char>(bytes[0]) == 0xFF &&
      static_cast<unsigned char>(bytes[1]) == 0xD8 && static_cast<unsigned char>(bytes[2]) == 0xFF)
    return Encoding::kJpeg;
  throw Error("image: " + std::to_string(bytes.size()) +
              " bytes that are neither PNG nor JPEG (no PNG or JPEG signature at byte 0)");
}

std::string EncodeImage(const Image& image, Encoding encoding, const EncodeOptions& options) {
  CheckImage(image);
  if (encoding == Encoding::kPng) {
    if (options.png_level < 0 || options.png_level > 9)
      throw Error("PNG: compression level " + std::to_string(options.png_level) +
                  ": expected 0..9");
    std::string out;
    out.reserve(image.pixels.size() / 2);
    PngContext c;
    c.out = &out;
    if (!WritePng(image, options.png_level, &c)) throw Error(std::string("PNG: ") + c.message);
    return out;
  }
  if (image.format == PixelFormat::kDepth16)
    throw Error("JPEG: a DEPTH16 image cannot be JPEG (8 bits, lossy): use PNG");
  if (options.jpeg_quality < 1 || options.jpeg_quality > 100)
    throw Error("JPEG: quality " + std::to_string(options.jpeg_quality) + ": expected 1..100");
  JpegError err;
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  const bool ok = WriteJpeg(image, options.jpeg_quality, &err, &buffer, &size);
  std::string out;
  if (ok) out.assign(reinterpret_cast<const char*>(buffer), size);
  std::free(buffer);
  if (!ok) throw Error(std::string("JPEG: ") + err.message);
  return out;
}

Image DecodeImage(std::string_view bytes) {
  const Encoding encoding = SniffEncoding(bytes);
  Image image;
  if (encoding == Encoding::kPng) {
    PngContext c;
    c.in = reinterpret_cast<const unsigned char*>(bytes.data());
    c.in_size = bytes.size();
    PngHeader h;
    if (!ReadPng(&c, &h, nullptr, 0)) throw Error(std::string("PNG: ") + c.message);
    image = Image::Blank(static_cast<int>(h.width), static_cast<int>(h.height),
                         h.format == 0   ? PixelFormat::kRgb8
                         : h.format == 1 ? PixelFormat::kGray8
                                         : PixelFormat::kDepth16);
    if (!ReadPng(&c, &h, image.pixels.data(), image.pixels.size()))
      throw Error(std::string("PNG: ") + c.message);
    return image;
  }
  JpegError err;
  JpegHeader h;
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  if (!ReadJpeg(data, bytes.size(), &err, &h, nullptr, 0))
    throw Error(std::string("JPEG: ") + err.message);
  image = Image::Blank(static_cast<int>(h.width), static_cast<int>(h.height),
                       h.components == 1 ? PixelFormat::kGray8 : PixelFormat::kRgb8);
  if (!ReadJpeg(data, bytes.size(), &err, &h, image.pixels.data(), image.pixels.size()))
    throw Error(std::string("JPEG: ") + err.message);
  return image;
}

}  // namespace pbs::vision
