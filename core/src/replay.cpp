#include "pbs/core/replay.h"

#include <chrono>
#include <thread>

#include "pbs/core/json.h"

namespace pbs {

namespace {

// Waits until record time `t` is due: the first record handed over sets the origin.
class Pacer {
 public:
  explicit Pacer(const ReplayOptions& o) : o_(o) {
    if (!o_.now_s)
      o_.now_s = [] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
            .count();
      };
    if (!o_.sleep_s)
      o_.sleep_s = [](double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); };
  }
  /// Returns true when the step from the previous record was a jump, not waited for.
  bool WaitFor(double t) {
    if (o_.speed <= 0) return false;
    bool jump = false;
    if (started_ && t - previous_s_ > kMaxPacedGapS) {
      // A match writes several records a second: a longer silence is a clock that jumped (or a
      // crafted log), and waiting for it could mean waiting for ever. Go on from here.
      jump = true;
      started_ = false;
    }
    previous_s_ = std::max(previous_s_, t);
    if (!started_) {
      started_ = true;
      previous_s_ = origin_record_s_ = t;
      origin_wall_s_ = o_.now_s();
      return jump;
    }
    const double due = origin_wall_s_ + (t - origin_record_s_) / o_.speed;
    const double wait = due - o_.now_s();
    if (wait > 0) o_.sleep_s(std::min(wait, kMaxPacedGapS / o_.speed));
    return false;
  }

 private:
  ReplayOptions o_;
  bool started_ = false;
  double origin_record_s_ = 0, origin_wall_s_ = 0, previous_s_ = 0;
};

bool InRange(const ReplayOptions& o, double t) {
  return t >= o.from_s && t <= o.to_s;
}

}  // namespace

ReplaySummary Replay(LogReader& reader, const ReplayOptions& options,
                     const std::function<void(const LogRecord&)>& on_record) {
  reader.Rewind();
  ReplaySummary summary;
  Pacer pacer(options);
  for (LogRecord r; reader.Next(&r);) {
    if (!InRange(options, r.time_s)) {
      ++summary.skipped;
      continue;
    }
    if (pacer.WaitFor(r.time_s)) ++summary.time_jumps;
    ++summary.records;
    if (r.type == LogRecordType::kDecision) ++summary.ticks;
    on_record(r);
  }
  summary.tail_problem = reader.tail_problem();
  summary.ignored_bytes = reader.ignored_bytes();
  summary.skipped_damaged = reader.skipped().size();
  summary.skipped_bytes = reader.skipped_bytes();
  summary.skipped_summary = reader.SkippedSummary();
  return summary;
}

ReplaySummary ForEachTickInput(LogReader& reader, const ReplayOptions& options,
                               const std::function<void(const RecordedTick&)>& on_tick) {
  RecordedTick tick;
  std::uint64_t index = 0;
  ReplaySummary summary = Replay(reader, options, [&](const LogRecord& r) {
    switch (r.type) {
      case LogRecordType::kPacket:
        tick.packets.push_back(r);
        break;
      case LogRecordType::kRefbox:
        tick.refbox.push_back(r);
        break;
      case LogRecordType::kDecision:
        tick.index = index++;
        tick.time_s = r.time_s;
        tick.recorded_decision = r.payload;
        tick.decision_offset = r.offset;
        on_tick(tick);
        tick = RecordedTick{};
        break;
      default:
        break;
    }
  });
  summary.ticks = index;
  return summary;
}

RerunSummary RerunTicks(
    LogReader& reader, const ReplayOptions& options, const TickFunction& tick,
    const std::function<void(const RecordedTick&, const std::string&, bool)>& on_result) {
  RerunSummary summary;
  summary.replay = ForEachTickInput(reader, options, [&](const RecordedTick& input) {
    const std::string decision = tick(input);
    // nlohmann::json (sorted keys), not the ordered Json: key order must not count.
    nlohmann::json recorded, fresh;
    JsonParseError error;
    const bool readable = TryParseJson(input.recorded_decision, recorded, &error);
    if (!readable || !recorded.is_object()) {
      if (++summary.unreadable == 1)
        summary.first_unreadable =
            reader.path() + ": byte " + std::to_string(input.decision_offset) +
            ": the decision record of tick " + std::to_string(input.index) +
            (readable ? std::string(" is a JSON ") + recorded.type_name() + ", expected an object"
                      : " is not JSON (" + error.message + ")");
      return;
    }
    const bool parsed = TryParseJson(decision, fresh);
    // Stage timings differ from run to run by nature; they are not part of what was decided.
    for (auto* j : {&recorded, &fresh})
      if (j->is_object()) j->erase("timing_us");
    const bool same = parsed ? recorded == fresh : false;
    ++(same ? summary.same : summary.different);
    if (on_result) on_result(input, decision, same);
  });
  return summary;
}

}  // namespace pbs
