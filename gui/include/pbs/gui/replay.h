// `pbs-gui --replay LOG`: a match log played back as a Source, so every tab shows the recorded
// moment as it was. The recorded decision records are what the tabs draw (Frame::decision); the
// robots' reports and link figures are decoded again from the recorded packets through a robot
// link on an in-memory network (StationRerun), and the strategy is re-run on the recorded inputs
// with the log's own config, so the heat maps and trees (Strategy::MapOf, which a log does not
// hold) reflect that moment. "Re-run" puts what the strategy decides now, with the weights and
// trees as they are edited, beside what was decided (Frame::rerun_decision).
//
// Not for reading the file format (recorder.h) nor for the re-run itself (station.h); no Qt (the
// replay bar, replay_bar.h, drives it through Runner actions). One thread calls the methods
// (the runner's worker), except the ones said to be constant after construction.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "pbs/core/config.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/recorder.h"
#include "pbs/core/replay.h"
#include "pbs/gui/source.h"

namespace pbs {
class StationRerun;
}

namespace pbs::gui {

/// Something worth jumping to in a log.
struct ReplayEvent {
  enum class Kind : std::uint8_t { kGoal, kRefbox, kRobotLost };
  std::int64_t tick = 0;  ///< index of the tick that saw it
  double time_s = 0;      ///< that tick's log time
  Kind kind = Kind::kRefbox;
  std::string text;  ///< "RefBox KICKOFF ours", "goal: 1 : 0", "robot 3 lost"
};
/// "goal", "refbox", "robot-lost".
const char* ToString(ReplayEvent::Kind kind);

struct ReplaySourceOptions {
  std::string log_path;
  /// The strategy config of the re-run; "" for the log's own (the file its header names, or the
  /// default config when the header names none).
  std::string config_path;
};

class ReplaySource final : public Source {
 public:
  /// Reads the whole log into an index of ticks and prepares the re-run at its start (nothing
  /// shown yet: the first Step shows tick 0). Throws pbs::Error naming the file: not a PBS log,
  /// a log without a single decision record, a config that does not load.
  explicit ReplaySource(const ReplaySourceOptions& options);
  ~ReplaySource() override;

  // --- constant after construction (any thread) ----------------------------------------
  std::int64_t tick_count() const { return static_cast<std::int64_t>(ticks_.size()); }
  /// The log time of tick `i` (clamped to the log).
  double TimeOf(std::int64_t i) const;
  /// The tick at or just before log time `time_s`.
  std::int64_t TickAt(double time_s) const;
  /// Goals, RefBox commands and robots lost, in tick order.
  const std::vector<ReplayEvent>& events() const { return events_; }
  /// The first event after / the last before tick `from` (-1 when there is none).
  std::int64_t NextEvent(std::int64_t from) const;
  std::int64_t PreviousEvent(std::int64_t from) const;
  const LogHeader& header() const { return header_; }
  const std::string& path() const { return path_; }

  // --- the worker's ----------------------------------------------------------------------
  /// The tick shown (-1 before the first Step).
  std::int64_t position() const { return position_; }
  /// Shows tick `tick` (clamped): forward re-runs the ticks in between, backward restarts the
  /// re-run from the log's start (Strategy::Reset and a fresh link) and runs up to it.
  void Seek(std::int64_t tick);
  /// On: re-runs from the start to the tick shown with the weights and trees as they are now
  /// (tree files edited on disk are reloaded first) and from then on fills
  /// Frame::rerun_decision; pressing it again restarts the re-run with newer weights. Off: only
  /// the recorded decisions are shown (the strategy still runs, for the maps).
  void SetRerun(bool on);
  bool rerun() const { return rerun_on_; }
  /// Wall milliseconds and ticks the last Seek or SetRerun took.
  double last_seek_ms() const { return last_seek_ms_; }
  std::int64_t last_seek_ticks() const { return last_seek_ticks_; }
  /// The JSON text of what the strategy decided at the tick shown ("" before the first).
  const std::string& fresh_decision() const { return fresh_; }
  const std::string& recorded_decision() const;

  // --- Source ----------------------------------------------------------------------------
  bool Step() override;  ///< the next tick; false at the end of the log
  void Fill(Frame& frame, const ViewRequest& view) override;
  double period_s() const override { return period_s_; }
  Strategy* strategy() override { return strategy_.get(); }
  TreeWeightEditor* weights() override;
  std::string SendRefbox(sdk::RefboxCommand command, int team) override;
  std::string SetManualCommand(int team, int id, std::optional<sdk::SkillCommand> command) override;

 private:
  void Index(LogReader& reader);
  void Restart();
  void RunTo(std::int64_t tick);

  std::string path_;
  LogHeader header_;  ///< as recorded, with the network config the re-run decodes with
  std::vector<RecordedTick> ticks_;
  std::vector<ReplayEvent> events_;
  std::vector<int> half_;  ///< by tick: 0 before a half command, 1, 2
  std::string note_;
  double period_s_ = 0.04;
  StrategyConfig config_;
  PluginHost host_;
  std::unique_ptr<Strategy> strategy_;
  std::unique_ptr<StationRerun> rerun_;
  std::unique_ptr<TreeWeightEditor> editor_;
  std::map<int, RobotReport> reports_;
  std::int64_t position_ = -1;
  std::string fresh_;
  bool rerun_on_ = false;
  std::string rerun_weights_;  ///< the editor's text when the re-run started
  double last_seek_ms_ = 0;
  std::int64_t last_seek_ticks_ = 0;
  double step_us_ = 0;
};

}  // namespace pbs::gui
