#include "pbs/core/png.h"

#include <zlib.h>

#include "pbs/core/error.h"

namespace pbs {
namespace {

void PutU32(std::string& out, std::uint32_t v) {
  out.push_back(static_cast<char>(v >> 24));
  out.push_back(static_cast<char>(v >> 16));
  out.push_back(static_cast<char>(v >> 8));
  out.push_back(static_cast<char>(v));
}

void Chunk(std::string& out, const char type[4], const std::string& data) {
  PutU32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t start = out.size();
  out.append(type, 4);
  out += data;
  const auto* p = reinterpret_cast<const std::uint8_t*>(out.data() + start);
  PutU32(out, Crc32(p, out.size() - start));
}

}  // namespace

std::uint32_t Adler32(const std::uint8_t* data, std::size_t size) {
  return static_cast<std::uint32_t>(adler32_z(adler32_z(0, nullptr, 0), data, size));
}

std::string EncodePngRgb(int width, int height, const std::vector<std::uint8_t>& rgb) {
  if (width <= 0 || height <= 0 ||
      rgb.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3)
    throw Error("PNG: " + std::to_string(rgb.size()) + " bytes do not make " +
                std::to_string(width) + " x " + std::to_string(height) + " RGB pixels");
  // Raw image data: each scanline starts with filter type 0 (none); heat maps are smooth or flat
  // over whole regions, which deflate alone compresses well.
  std::vector<std::uint8_t> raw;
  const std::size_t line = static_cast<std::size_t>(width) * 3;
  raw.reserve((line + 1) * static_cast<std::size_t>(height));
  for (int r = 0; r < height; ++r) {
    raw.push_back(0);
    const auto* row = rgb.data() + line * static_cast<std::size_t>(r);
    raw.insert(raw.end(), row, row + line);
  }
  // The zlib stream (RFC 1950: header, deflate, Adler-32) PNG's IDAT holds.
  uLongf z_size = compressBound(static_cast<uLong>(raw.size()));
  std::string z(z_size, '\0');
  const int rc = compress2(reinterpret_cast<Bytef*>(z.data()), &z_size, raw.data(),
                           static_cast<uLong>(raw.size()), Z_BEST_SPEED);
  if (rc != Z_OK)
    throw Error("PNG: zlib could not compress the image (" + std::to_string(rc) + ")");
  z.resize(z_size);

  std::string ihdr;
  PutU32(ihdr, static_cast<std::uint32_t>(width));
  PutU32(ihdr, static_cast<std::uint32_t>(height));
  ihdr += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bits, RGB, deflate, no filter, no interlace

  std::string png("\x89PNG\r\n\x1a\n", 8);
  Chunk(png, "IHDR", ihdr);
  Chunk(png, "IDAT", z);
  Chunk(png, "IEND", "");
  return png;
}

}  // namespace pbs
