// Sequence bookkeeping of one robot's reports: which arrivals are new, duplicated or stale
// (reordered), how many were lost, with wrap-around (lar-text ids wrap at 128, native at 2^32);
// and the seed team's own comms-quality figure. Not for timing: RobotLink keeps rates and ages.
//
// A number far from the newest (more than `max_ahead` ahead, or further behind than the reorder
// window) is not believed on one datagram: it may be a forgery carrying the robot's address, or
// the robot restarted. It is held as a candidate and dropped (kJump); the next datagram that
// continues from it (at most `max_ahead` after it) confirms the jump and the tracker
// re-synchronises there, counting neither datagram's gap as lost. A datagram continuing the
// current numbering forgets the candidate: the old stream is alive, so the jump was not a
// restart.
#pragma once

#include <bitset>
#include <cstdint>
#include <optional>

namespace pbs::link {

struct SequenceLimits {
  std::uint64_t modulus = 128;  ///< 128 (lar-text) or 2^32 (native)
  /// The largest step forward believed on one datagram (at most modulus / 2 - 1).
  std::uint64_t max_ahead = 63;
  /// How far behind the newest a number is still a reordered (stale) datagram, at most 64.
  std::uint64_t reorder_window = 64;
};

class SequenceTracker {
 public:
  enum class Verdict : std::uint8_t { kNewer, kDuplicate, kStale, kJump };

  explicit SequenceTracker(SequenceLimits limits) : limits_(limits) {}
  /// The limits of a codec with this modulus (docs/network.md).
  static SequenceLimits LimitsFor(std::uint64_t modulus);

  /// Judges one arrival. With `resync` (the robot was lost or silent long, or this is the first
  /// packet) any number is accepted as the new newest and no gap is counted.
  Verdict Observe(std::uint32_t sequence, bool resync);

  std::uint64_t unique() const { return unique_; }    ///< distinct numbers received
  std::uint64_t lost() const { return lost_; }        ///< numbers skipped and never received
  std::uint64_t late() const { return late_; }        ///< received after a newer one (filled a gap)
  std::uint64_t jumps() const { return jumps_; }      ///< datagrams held as unconfirmed jumps
  std::uint64_t resyncs() const { return resyncs_; }  ///< confirmed jumps (restarts)
  /// lost / (lost + unique), 0 before anything arrived.
  double loss_ratio() const {
    const double all = static_cast<double>(lost_ + unique_);
    return all > 0 ? static_cast<double>(lost_) / all : 0;
  }

 private:
  void Restart(std::uint32_t sequence);
  std::uint64_t Ahead(std::uint32_t from, std::uint32_t to) const {
    return (static_cast<std::uint64_t>(to) + limits_.modulus - from) % limits_.modulus;
  }

  SequenceLimits limits_;
  bool started_ = false;
  std::uint32_t newest_ = 0;
  std::uint64_t window_ = 0;  // bit i: newest_ - i received
  std::optional<std::uint32_t> candidate_;
  std::uint64_t unique_ = 0;
  std::uint64_t lost_ = 0;
  std::uint64_t late_ = 0;
  std::uint64_t jumps_ = 0;
  std::uint64_t resyncs_ = 0;
};

/// The seed team's comms quality: every received id (mod 128) is marked; when the ids wrap below
/// 64 after having been above it, quality = marked / 128 x 100 % and the marks reset. Only a
/// newer packet may close a round (a reordered 63 arriving after 64 would close it early).
class CommsQuality {
 public:
  void Mark(std::uint32_t sequence) { marks_.set(sequence % 128); }
  /// Call for each newer packet after Mark(); returns true when a round closed.
  bool Advance(std::uint32_t sequence);
  /// The last closed round's figure, or a negative value before the first round closed.
  double percent() const { return percent_; }

 private:
  std::bitset<128> marks_;
  bool above_ = false;
  double percent_ = -1;
};

}  // namespace pbs::link
