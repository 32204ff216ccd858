// The embedded default source: the in-process simulated match (sim::Match), PBS as team 0
// behind the robot link's codec, ticked at the robots' rate by the runner.
#include <chrono>
#include <map>

#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/link/network_config.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/recorder.h"
#include "pbs/core/tree_edit.h"
#include "pbs/core/trees.h"
#include "pbs/gui/source.h"
#include "pbs/sim/camera.h"
#include "pbs/sim/match.h"
#include "source_util.h"
#ifdef PBS_HAVE_VISION
#include "pbs/vision/server.h"
#endif

namespace pbs::gui {
namespace {

sim::OpponentKind OpponentOf(const std::string& name) {
  if (name == "pbs") return sim::OpponentKind::kPbs;
  if (name == "ball-chaser") return sim::OpponentKind::kBallChaser;
  if (name == "static") return sim::OpponentKind::kStatic;
  throw UsageError("--opponent: expected pbs, ball-chaser or static, not '" + name + "'" +
                   DidYouMean(name, {"pbs", "ball-chaser", "static"}));
}

class SimSource final : public Source {
 public:
  explicit SimSource(const SimSourceOptions& o) {
    sim::MatchOptions mo;
    mo.seed = o.seed;
    mo.duration_s = o.duration_s;
    mo.codec = o.codec;
    mo.opponent = OpponentOf(o.opponent);
    mo.ours = LoadStrategyConfigOrDefault(o.config_path);
    mo.theirs = mo.ours;
    PreparePluginHost(host_, mo.ours);
    if (o.record) {
      RecorderOptions ro;
      ro.folder = o.log_folder;
      LogHeader header = MakeLogHeader(o.config_path, "",
                                       "pbs-gui embedded match --seed " + std::to_string(o.seed));
      // The match's in-memory link config, so the log replays through the same link and codec.
      header.network_config_text = link::MatchNetworkJson(o.codec).dump(2);
      recorder_ = std::make_unique<Recorder>(ro, header);
      mo.recorder = recorder_.get();
    }
#ifdef PBS_HAVE_VISION
    mo.cameras = &feed_;
#endif
    match_ = std::make_unique<sim::Match>(mo, host_, host_);
    StartCameras();
  }

  bool Step() override {
    const auto a = std::chrono::steady_clock::now();
    const bool more = match_->Tick();
    loop_us_ =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - a).count();
    for (const RobotReport& r : match_->reports()) reports_[r.robot_id] = r;
    if (++ticks_ % 25 == 0) reload_error_ = CheckTreeFiles(*match_->strategy(0), editor_.get());
    return more;
  }

  void Fill(Frame& f, const ViewRequest& view) override {
    f.source = "sim";
    Strategy& s = *match_->strategy(0);
    f.field = s.config().field;
    f.time_s = match_->state().time_s;
    if (const Decision* d = match_->decision(0)) {
      f.decision = DecisionToJson(*d, s, /*explain=*/true);  // opponents' influence lines
      f.tick_us = d->timing.total;
    }
    for (const auto& [id, r] : reports_) f.reports.push_back(r);
    f.link = match_->link().AllStats();
    for (int id = 1; id <= 5; ++id)
      f.pid[static_cast<std::size_t>(id - 1)] = match_->link().pid(id);
    f.refbox_state = "embedded";
    f.refbox_last_command = LastRefboxCommand(f.decision);
    f.score = {match_->referee().score()[0], match_->referee().score()[1]};
    f.half = match_->referee().half();
    f.game_time_s = match_->state().time_s;
    f.loop_us = loop_us_;
    f.real_time_factor = match_->stats().real_time_factor();
    f.log_path = recorder_ ? recorder_->path() : "";
    f.log_error = recorder_ ? recorder_->failure() : "";
    f.tree_reload_error = reload_error_;
    f.finished = match_->finished();
    f.manual = manual_;
    FillPluginFaults(f, s);
    for (int id = 1; id <= 5; ++id) f.truth.push_back({1, id, match_->state().robot(1, id).pose});
    f.vision = vision_;
    f.vision_note = vision_note_;
    if (view.want_map) FillHeatMap(f, view, match_->decision(0) != nullptr, s, *this);
  }

  Strategy* strategy() override {
    return match_->strategy(0);
  }
  TreeWeightEditor* weights() override {
    if (!editor_) editor_ = std::make_unique<TreeWeightEditor>(match_->strategy(0)->player_tree());
    return editor_.get();
  }
  std::string SendRefbox(sdk::RefboxCommand command, int team) override {
    match_->SendRefbox(command, team);
    return "";
  }
  std::string SetManualCommand(int team, int id,
                               std::optional<sdk::SkillCommand> command) override {
    match_->SetManualCommand(team, id, command);
    if (team == 0) manual_[static_cast<std::size_t>(id - 1)] = command;
    return "";
  }
  link::RobotLink* link() override {
    return &match_->link();
  }
  void ResetCommunication() override {
    match_->link().Reset();
  }
  std::string CloseLog() override {
    if (!recorder_) return "";
    recorder_->Flush();
    return recorder_->path();
  }

 private:
  // Our robots' simulated cameras, served on a free loopback port for the Vision tab (and any
  // other client); rendered only for the streams asked for.
  void StartCameras() {
#ifdef PBS_HAVE_VISION
    cameras_ = std::make_unique<sim::SimCameras>(feed_);
    vision::ServerOptions so;
    so.listen = {"127.0.0.1:0"};
    try {
      vision_server_ = std::make_unique<vision::Server>(*cameras_, so);
      vision_.fill("127.0.0.1:" + std::to_string(vision_server_->ports()[0]));
    } catch (const Error& e) {
      vision_note_ = e.what();
    }
#else
    vision_note_ = "built without the vision service: " PBS_VISION_MISSING " were not found";
#endif
  }

  PluginHost host_;
  std::unique_ptr<Recorder> recorder_;
  sim::CameraFeed feed_;  // outlives the match that publishes into it
  std::unique_ptr<sim::Match> match_;
#ifdef PBS_HAVE_VISION
  std::unique_ptr<sim::SimCameras> cameras_;
  std::unique_ptr<vision::Server> vision_server_;  // stops before the cameras go
#endif
  std::array<std::string, 5> vision_{};
  std::string vision_note_;
  std::unique_ptr<TreeWeightEditor> editor_;
  std::map<int, RobotReport> reports_;
  std::array<std::optional<sdk::SkillCommand>, 5> manual_{};
  std::uint64_t ticks_ = 0;
  double loop_us_ = 0;
  std::string reload_error_;
};

}  // namespace

std::unique_ptr<Source> MakeSimSource(const SimSourceOptions& options) {
  return std::make_unique<SimSource>(options);
}

}  // namespace pbs::gui
