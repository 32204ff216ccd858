#include "pbs/core/crc32.h"

#include <zlib.h>

namespace pbs {

std::uint32_t Crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc) {
  // zlib's table-driven CRC-32 is the same function (polynomial, reflection, XORs); crc32_z
  // takes a size_t, so a buffer over 4 GiB is not cut short.
  return static_cast<std::uint32_t>(crc32_z(crc, data, size));
}

}  // namespace pbs
