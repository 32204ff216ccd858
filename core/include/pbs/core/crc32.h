// CRC-32 (IEEE 802.3, the zlib / PNG one: reflected polynomial 0xEDB88320, initial and final
// XOR 0xFFFFFFFF), shared by the native codec, the log format and the PNG writer.
// Pass the previous result as `crc` to continue over more bytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace pbs {

std::uint32_t Crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc = 0);

inline std::uint32_t Crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc = 0) {
  return Crc32(bytes.data(), bytes.size(), crc);
}
inline std::uint32_t Crc32(std::string_view bytes, std::uint32_t crc = 0) {
  return Crc32(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), crc);
}

}  // namespace pbs
