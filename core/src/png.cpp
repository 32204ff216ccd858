#include "pbs/core/png.h"

#include <algorithm>
#include <array>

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
  std::uint32_t a = 1, b = 0;
  for (std::size_t i = 0; i < size; ++i) {
    a = (a + data[i]) % 65521u;
    b = (b + a) % 65521u;
  }
  return (b << 16) | a;
}

std::string EncodePngRgb(int width, int height, const std::vector<std::uint8_t>& rgb) {
  if (width <= 0 || height <= 0 ||
      rgb.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3)
    throw Error("PNG: " + std::to_string(rgb.size()) + " bytes do not make " +
                std::to_string(width) + " x " + std::to_string(height) + " RGB pixels");
  // Raw image data: each scanline starts with filter type 0 (none).
  std::vector<std::uint8_t> raw;
  const std::size_t line = static_cast<std::size_t>(width) * 3;
  raw.reserve((line + 1) * static_cast<std::size_t>(height));
  for (int r = 0; r < height; ++r) {
    raw.push_back(0);
    const auto* row = rgb.data() + line * static_cast<std::size_t>(r);
    raw.insert(raw.end(), row, row + line);
  }
  // zlib stream (RFC 1950) of stored deflate blocks (RFC 1951 3.2.4), at most 65535 bytes each.
  std::string z;
  z.push_back(0x78);
  z.push_back(0x01);
  std::size_t pos = 0;
  do {
    const std::size_t len = std::min<std::size_t>(65535, raw.size() - pos);
    const bool last = pos + len == raw.size();
    z.push_back(last ? 1 : 0);
    z.push_back(static_cast<char>(len & 0xFF));
    z.push_back(static_cast<char>(len >> 8));
    z.push_back(static_cast<char>(~len & 0xFF));
    z.push_back(static_cast<char>((~len >> 8) & 0xFF));
    z.append(reinterpret_cast<const char*>(raw.data() + pos), len);
    pos += len;
  } while (pos < raw.size());
  PutU32(z, Adler32(raw.data(), raw.size()));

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
