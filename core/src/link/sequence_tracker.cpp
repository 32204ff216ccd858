#include "pbs/core/link/sequence_tracker.h"

#include <algorithm>

namespace pbs::link {

SequenceLimits SequenceTracker::LimitsFor(std::uint64_t modulus) {
  SequenceLimits l;
  l.modulus = modulus;
  if (modulus <= 256) {
    // lar-text: 7-bit ids. Forward steps of up to 63 are believed (the seed's Webots controller
    // counts simulation steps, not reports, so its ids leap by tens between two reports); a
    // reordering deeper than 16 reports (0.64 s at 25 Hz) is not one, it is a jump.
    l.max_ahead = modulus / 2 - 1;
    l.reorder_window = std::min<std::uint64_t>(16, modulus / 2);
  } else {
    // native: 32-bit numbers. 4096 reports is 164 s at 25 Hz, far past any timeout: a bigger
    // step on one datagram is not a robot that lost some reports.
    l.max_ahead = std::min<std::uint64_t>(4096, modulus / 2 - 1);
    l.reorder_window = 64;
  }
  return l;
}

void SequenceTracker::Restart(std::uint32_t sequence) {
  started_ = true;
  newest_ = sequence;
  window_ = 1;
  candidate_.reset();
  ++unique_;
}

SequenceTracker::Verdict SequenceTracker::Observe(std::uint32_t sequence, bool resync) {
  if (!started_ || resync) {
    Restart(sequence);
    return Verdict::kNewer;
  }
  const std::uint64_t ahead = Ahead(newest_, sequence);
  if (ahead == 0) return Verdict::kDuplicate;
  if (ahead <= limits_.max_ahead) {
    lost_ += ahead - 1;
    window_ = ahead >= 64 ? 1 : (window_ << ahead) | 1;
    newest_ = sequence;
    candidate_.reset();
    ++unique_;
    return Verdict::kNewer;
  }
  const std::uint64_t age = limits_.modulus - ahead;  // how many numbers older than the newest
  if (age <= limits_.reorder_window && age < 64) {
    const std::uint64_t bit = std::uint64_t{1} << age;
    if (window_ & bit) return Verdict::kDuplicate;
    window_ |= bit;
    ++unique_;
    ++late_;
    if (lost_ > 0) --lost_;
    return Verdict::kStale;
  }
  if (age <= limits_.reorder_window) return Verdict::kStale;  // older than the bitmap reaches
  // A jump. Believed when it continues an earlier jump, never on its own.
  if (candidate_) {
    const std::uint64_t after = Ahead(*candidate_, sequence);
    if (after > 0 && after <= limits_.max_ahead) {
      Restart(sequence);
      ++resyncs_;
      return Verdict::kNewer;
    }
  }
  candidate_ = sequence;
  ++jumps_;
  return Verdict::kJump;
}

bool CommsQuality::Advance(std::uint32_t sequence) {
  const std::uint32_t id = sequence % 128;
  if (id >= 64) {
    above_ = true;
    return false;
  }
  if (!above_) return false;
  // This id is already marked and belongs to the new round.
  marks_.reset(id);
  percent_ = static_cast<double>(marks_.count()) / 128.0 * 100.0;
  marks_.reset();
  marks_.set(id);
  above_ = false;
  return true;
}

}  // namespace pbs::link
