#include "pbs/core/link/codec.h"

#include <array>

#include "link/codecs.h"
#include "link/wire.h"
#include "pbs/core/error.h"

namespace pbs::link {

const char* DropReasonName(DropReason reason) {
  switch (reason) {
    case DropReason::kNone:
      return "none";
    case DropReason::kTruncated:
      return "truncated";
    case DropReason::kOversized:
      return "oversized";
    case DropReason::kBadMagic:
      return "bad_magic";
    case DropReason::kBadVersion:
      return "bad_version";
    case DropReason::kBadType:
      return "bad_type";
    case DropReason::kBadChecksum:
      return "bad_checksum";
    case DropReason::kMalformed:
      return "malformed";
    case DropReason::kNotANumber:
      return "not_a_number";
    case DropReason::kNotFinite:
      return "not_finite";
    case DropReason::kOutOfRange:
      return "out_of_range";
    case DropReason::kWrongRobot:
      return "wrong_robot";
    case DropReason::kWrongSender:
      return "wrong_sender";
    case DropReason::kDuplicate:
      return "duplicate";
    case DropReason::kStale:
      return "stale";
    case DropReason::kCount:
      break;
  }
  return "unknown";
}

std::vector<std::string> CodecNames() {
  return {"native", "lar-text"};
}

std::unique_ptr<Codec> MakeCodec(std::string_view name) {
  if (name == "native") return MakeNativeCodec();
  if (name == "lar-text") return MakeLarTextCodec();
  throw Error("unknown codec '" + std::string(name) + "'" + DidYouMean(name, CodecNames()) +
              " (known: native, lar-text)");
}

namespace wire {

std::uint32_t Crc32(std::span<const std::uint8_t> bytes) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::uint8_t b : bytes) crc = table[(crc ^ b) & 0xFFu] ^ (crc >> 8);
  return crc ^ 0xFFFFFFFFu;
}

}  // namespace wire
}  // namespace pbs::link
