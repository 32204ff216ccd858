// The wire format of the robot link: turns RobotReport, RobotCommand and PidMessage into the bytes
// of one UDP datagram and back. Two codecs exist, picked by name in the network config: `native`
// (the project's compact, versioned, checksummed binary format, docs/protocol-native.md) and
// `lar-text` (the seed team's text datagrams, docs/protocol-lar-text.md). Decoders never trust
// their input: anything malformed is refused with a DropReason the link counts. Not for sockets,
// sequence tracking or robot identity: the transport and the link do that.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "pbs/core/messages.h"

namespace pbs::link {

/// Why a datagram was dropped. Decoders report the first group; the link adds the rest.
enum class DropReason : std::uint8_t {
  kNone = 0,
  kTruncated,    ///< shorter than its format requires (or empty)
  kOversized,    ///< longer than the codec's maximum datagram
  kBadMagic,     ///< native: not our magic number
  kBadVersion,   ///< native: a protocol version we do not speak
  kBadType,      ///< a message type this channel does not carry
  kBadChecksum,  ///< native: CRC-32 mismatch
  kMalformed,    ///< structure wrong: brackets, separators, field counts, trailing bytes, flags
  kNotANumber,   ///< text: a field that is not a number (or not an integer where one is required)
  kNotFinite,    ///< NaN or infinity
  kOutOfRange,   ///< a value no robot can send (a robot 1 km away, confidence above 1, ...)
  kWrongRobot,   ///< native: the robot id inside does not match the channel it came on
  kWrongSender,  ///< came from an address / port not configured for that robot
  kDuplicate,    ///< a sequence number already received
  kStale,        ///< older than the newest already accepted (reordered)
  /// A sequence number too far from the newest to be believed on one datagram (a forgery, or a
  /// robot that restarted): dropped until the next datagram continues from it.
  kJump,
  /// Robot side: the seed base station's start command (all -1), which carries no skill; a
  /// robot keeps doing what it did.
  kNoCommand,
  kCount
};

/// Short stable name of a reason ("bad_checksum"), for printing and for logs.
const char* DropReasonName(DropReason reason);

/// Result of one decode: kNone when the message was filled in.
struct DecodeResult {
  DropReason reason = DropReason::kNone;
  const char* detail = "";  ///< static text saying what was wrong, for debugging
  bool ok() const { return reason == DropReason::kNone; }
};

/// Which way a debug (PID) datagram travels: the robot's answers (kGains, kAck) come from it,
/// requests (kGet, kSet, kSave) go to it. The lar-text set and its echo share one text.
enum class PidDirection : std::uint8_t { kToRobot, kFromRobot };

/// A wire format. Encoders append to `out` (cleared first); decoders fill `out` only when they
/// return ok. Encoders throw pbs::Error for a message the format cannot carry (a NaN argument, a
/// skill id lar-text has no number for); the link counts those as refused sends.
///
/// @code
///   auto codec = pbs::link::MakeCodec("lar-text");
///   std::vector<std::uint8_t> bytes;
///   codec->EncodeCommand(command, bytes);
///   pbs::RobotCommand back;
///   if (!codec->DecodeCommand(bytes, back).ok()) { ... }
/// @endcode
class Codec {
 public:
  virtual ~Codec() = default;
  virtual std::string_view name() const = 0;
  /// Datagrams longer than this are refused unread.
  virtual std::size_t max_datagram_bytes() const = 0;
  /// True when the datagram carries the robot id (native); lar-text robots are known by their
  /// socket only, so the link sets RobotReport::robot_id from the channel.
  virtual bool carries_robot_id() const = 0;
  /// Modulus of the sequence numbers on the wire (2^32 native, 128 lar-text).
  virtual std::uint64_t sequence_modulus() const = 0;

  virtual void EncodeReport(const RobotReport& report, std::vector<std::uint8_t>& out) const = 0;
  virtual DecodeResult DecodeReport(std::span<const std::uint8_t> bytes,
                                    RobotReport& out) const = 0;
  virtual void EncodeCommand(const RobotCommand& command, std::vector<std::uint8_t>& out) const = 0;
  virtual DecodeResult DecodeCommand(std::span<const std::uint8_t> bytes,
                                     RobotCommand& out) const = 0;
  virtual void EncodePid(const PidMessage& message, std::vector<std::uint8_t>& out) const = 0;
  /// The datagram a base station sends a robot it has not heard from, when the format has one
  /// (lar-text: the seed base station's all -1 command, which the seed's Webots controller waits
  /// for before it reports). Returns false when the format needs none (native).
  virtual bool EncodeStart(std::vector<std::uint8_t>& out) const {
    out.clear();
    return false;
  }
  virtual DecodeResult DecodePid(std::span<const std::uint8_t> bytes, PidDirection direction,
                                 PidMessage& out) const = 0;
};

/// "native" or "lar-text"; an unknown name throws pbs::Error with a suggestion.
std::unique_ptr<Codec> MakeCodec(std::string_view name);
/// The names MakeCodec knows.
std::vector<std::string> CodecNames();

/// Limits every decoder enforces on game information (values outside are kOutOfRange).
inline constexpr double kMaxAbsPositionM = 100.0;      ///< any position, absolute or relative
inline constexpr double kMaxAbsDiagnostic = 1.0e6;     ///< any diagnostics value
inline constexpr std::size_t kMaxSeenRobots = 32;      ///< per list (teammates, opponents)
inline constexpr double kMaxAbsSkillArgument = 1.0e4;  ///< any command argument (m, rad, flags)

}  // namespace pbs::link
