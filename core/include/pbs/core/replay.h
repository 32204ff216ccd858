// Playing a match log back: the records in order with their times (paced like the match, or
// faster, or as fast as possible), and grouped into the inputs of each strategy tick — the hook
// through which a replay re-runs the strategy on recorded inputs with another config. Not for
// reading the file format (recorder.h) nor for running the strategy (the strategy tick does).
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "pbs/core/recorder.h"

namespace pbs {

/// Between two records a replay waits at most this long (in log time): a longer silence is a
/// clock that jumped, and pacing goes on from the later record (ReplaySummary::time_jumps).
inline constexpr double kMaxPacedGapS = 10;

struct ReplayOptions {
  /// 1 plays at the match's pace, 2 twice as fast; 0 (the default) as fast as possible.
  double speed = 0;
  double from_s = 0;                                      ///< records before this time are skipped
  double to_s = std::numeric_limits<double>::infinity();  ///< and after this one
  /// The clock, replaceable in tests: seconds on any monotonic scale, and a sleep.
  std::function<double()> now_s;
  std::function<void(double seconds)> sleep_s;
};

struct ReplaySummary {
  std::uint64_t records = 0;     ///< handed to the callback
  std::uint64_t skipped = 0;     ///< outside [from_s, to_s]
  std::uint64_t ticks = 0;       ///< decision records (ForEachTickInput: ticks handed over)
  std::uint64_t time_jumps = 0;  ///< steps longer than kMaxPacedGapS that were not waited for
  std::string tail_problem;      ///< from the reader
  std::uint64_t ignored_bytes = 0;
  std::uint64_t skipped_damaged = 0, skipped_bytes = 0;  ///< LogReader::skipped()
  std::string skipped_summary;                           ///< LogReader::SkippedSummary()
};

/// Hands every record after the header to `on_record`, in file order, waiting between records
/// so that their times are kept (scaled by speed).
ReplaySummary Replay(LogReader& reader, const ReplayOptions& options,
                     const std::function<void(const LogRecord&)>& on_record);

/// What one strategy tick saw: every packet and RefBox message recorded since the previous
/// decision, and the decision the recorded tick made.
struct RecordedTick {
  std::uint64_t index = 0;            ///< 0, 1, 2, ... in the log
  double time_s = 0;                  ///< the decision record's time
  std::vector<LogRecord> packets;     ///< robot-link packets, both directions, in order
  std::vector<LogRecord> refbox;      ///< RefBox messages, both directions, in order
  std::string recorded_decision;      ///< the decision record's JSON text
  std::uint64_t decision_offset = 0;  ///< where the decision record is in the file
};

/// The re-run hook: hands each tick's inputs to `on_tick` in order (paced as Replay()). A
/// strategy tick fed these inputs (packets decoded by the codec, RefBox messages parsed into
/// events) re-runs the match; comparing its decision with recorded_decision shows what another
/// config changes. Records after the last decision are not a tick and are not handed over.
ReplaySummary ForEachTickInput(LogReader& reader, const ReplayOptions& options,
                               const std::function<void(const RecordedTick&)>& on_tick);

/// The strategy tick as a re-run sees it: the inputs of one recorded tick in, the JSON text of
/// the decision it makes out. The strategy tick provides one (with its own config and state);
/// `pbs replay --config` is wired to it once the tick is in the build.
using TickFunction = std::function<std::string(const RecordedTick& input)>;

struct RerunSummary {
  ReplaySummary replay;
  std::uint64_t same = 0;       ///< ticks whose new decision equals the recorded one
  std::uint64_t different = 0;  ///< the others
  /// Ticks whose recorded decision is not a JSON object: re-run, but not compared.
  std::uint64_t unreadable = 0;
  /// "LOG: byte 5120: the decision record of tick 3 is a JSON array, expected an object", for
  /// the first of them ("" when none).
  std::string first_unreadable;
};

/// Re-runs a log: every tick's inputs go to `tick`, and its decision is compared with the
/// recorded one (as JSON values, so key order and spacing do not count, and without the
/// top-level "timing_us", which no two runs share). A recorded decision that is not a JSON object
/// is counted in `unreadable` and not compared. `on_result` (optional) sees each compared tick
/// with the new decision and whether it is the same.
///
/// @code
///   LogReader reader("match.pbslog");
///   RerunSummary s = RerunTicks(reader, {}, [&](const RecordedTick& in) { return MyTick(in); });
///   std::cout << s.different << " of " << s.same + s.different << " ticks decide otherwise\n";
/// @endcode
RerunSummary RerunTicks(
    LogReader& reader, const ReplayOptions& options, const TickFunction& tick,
    const std::function<void(const RecordedTick& input, const std::string& decision, bool same)>&
        on_result = nullptr);

}  // namespace pbs
