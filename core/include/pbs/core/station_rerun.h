// The other half of a station's log: its strategy ticks re-run on the recorded inputs, to see
// what another config (or code) would have decided at the same moments (`pbs replay --config`,
// the GUI's replay). Not for comparing the decisions (decision_diff.h) or reading logs
// (replay.h).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "pbs/core/link/robot_link.h"
#include "pbs/core/recorder.h"
#include "pbs/core/replay.h"
#include "pbs/core/strategy.h"

namespace pbs {

/// The strategy tick re-run on a station's log: the recorded robot packets go through a robot link
/// on an in-memory network with the recorded times (the same codec, config, sequence checks and
/// diagnostics carry-over as at the match), the recorded RefBox messages are parsed into the same
/// events, and the tick gets the recorded tick time. Wrong-sender drops at the match are not
/// reproduced (the log keeps bytes, not senders).
class StationRerun {
 public:
  /// Reads the network config the header names (its text as recorded). Throws pbs::Error when the
  /// log has none or it does not parse.
  StationRerun(const LogHeader& header, Strategy& strategy);
  ~StationRerun();
  StationRerun(const StationRerun&) = delete;
  StationRerun& operator=(const StationRerun&) = delete;

  /// One recorded tick in, the JSON text of the decision the strategy makes now out.
  std::string Tick(const RecordedTick& input);
  /// The re-run's robot link (its figures as at the recorded moment) and the reports the last
  /// Tick decoded (what a replay window shows in the robots' boxes).
  const link::RobotLink& link() const;
  const std::vector<RobotReport>& reports() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace pbs
