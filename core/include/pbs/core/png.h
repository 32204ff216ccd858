// A minimal PNG writer for heat-map images: 8-bit RGB, no filtering, compressed with zlib's
// deflate. Not for reading PNGs or for large photographs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "pbs/core/crc32.h"

namespace pbs {

/// Adler-32 (RFC 1950, as the zlib stream uses it) of `size` bytes (zlib's).
std::uint32_t Adler32(const std::uint8_t* data, std::size_t size);

/// The bytes of a PNG of `width` x `height` pixels from `rgb` (3 bytes per pixel, rows top to
/// bottom).
std::string EncodePngRgb(int width, int height, const std::vector<std::uint8_t>& rgb);

}  // namespace pbs
