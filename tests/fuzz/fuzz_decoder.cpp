// One decoder under libFuzzer: PBS_FUZZ_CODEC names the codec, PBS_FUZZ_MESSAGE_<m> the message
// (report, command, pid). Every input must be decoded or refused with a reason; a crash, a hang,
// a sanitizer report or a reason outside the enum is a finding.
#include <cstdint>
#include <cstdlib>
#include <span>

#include "pbs/core/link/codec.h"

namespace {

void Check(pbs::link::DecodeResult r) {
  if (static_cast<unsigned>(r.reason) >= static_cast<unsigned>(pbs::link::DropReason::kCount))
    std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto codec = pbs::link::MakeCodec(PBS_FUZZ_CODEC);
  const std::span<const std::uint8_t> bytes(data, size);
#if defined(PBS_FUZZ_MESSAGE_report)
  pbs::RobotReport out;
  const auto r = codec->DecodeReport(bytes, out);
  Check(r);
  // What decodes must encode again (the robot side re-sends what it read in the simulator).
  if (r.ok()) {
    std::vector<std::uint8_t> again;
    codec->EncodeReport(out, again);
    pbs::RobotReport twice;
    if (!codec->DecodeReport(again, twice).ok()) std::abort();
  }
#elif defined(PBS_FUZZ_MESSAGE_command)
  pbs::RobotCommand out;
  Check(codec->DecodeCommand(bytes, out));
#elif defined(PBS_FUZZ_MESSAGE_pid)
  pbs::PidMessage out;
  Check(codec->DecodePid(bytes, pbs::link::PidDirection::kToRobot, out));
  Check(codec->DecodePid(bytes, pbs::link::PidDirection::kFromRobot, out));
#else
#error "define PBS_FUZZ_MESSAGE_report, _command or _pid"
#endif
  return 0;
}
