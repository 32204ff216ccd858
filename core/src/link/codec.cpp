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
    case DropReason::kJump:
      return "jump";
    case DropReason::kNoCommand:
      return "no_command";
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

}  // namespace pbs::link
