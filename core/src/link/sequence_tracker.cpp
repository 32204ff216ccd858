#include "pbs/core/link/sequence_tracker.h"

namespace pbs::link {

SequenceTracker::Verdict SequenceTracker::Observe(std::uint32_t sequence, bool resync) {
  if (!started_ || resync) {
    started_ = true;
    newest_ = sequence;
    window_ = 1;
    ++unique_;
    return Verdict::kNewer;
  }
  const std::uint64_t diff = (static_cast<std::uint64_t>(sequence) + modulus_ - newest_) % modulus_;
  if (diff == 0) return Verdict::kDuplicate;
  if (diff < modulus_ / 2) {
    lost_ += diff - 1;
    window_ = diff >= 64 ? 1 : (window_ << diff) | 1;
    newest_ = sequence;
    ++unique_;
    return Verdict::kNewer;
  }
  const std::uint64_t age = modulus_ - diff;  // how many numbers older than the newest
  if (age < 64) {
    const std::uint64_t bit = std::uint64_t{1} << age;
    if (window_ & bit) return Verdict::kDuplicate;
    window_ |= bit;
    ++unique_;
    ++late_;
    if (lost_ > 0) --lost_;
  }
  return Verdict::kStale;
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
