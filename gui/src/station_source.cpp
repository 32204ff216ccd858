// `pbs-gui --backend udp`: the base station loop (Station) on real UDP sockets, for real robots
// or `pbs sim`. Without --refbox the GUI serves its own RefBox emulator on the network config's
// RefBox port and the station connects to it, so the RefBox buttons speak the league's protocol
// over TCP exactly as a real RefBox would.
#include <map>

#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/link/network_config.h"
#include "pbs/core/link/transport.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/refbox/client.h"
#include "pbs/core/refbox/protocol.h"
#include "pbs/core/refbox/server.h"
#include "pbs/core/station.h"
#include "pbs/core/tree_edit.h"
#include "pbs/core/trees.h"
#include "pbs/gui/source.h"
#include "source_util.h"

namespace pbs::gui {
namespace {

/// The team address the emulator uses for "the other team" (any address the /24 rule does not
/// give to us).
constexpr const char* kOtherTeam = "224.16.32.1";

class StationSource final : public Source {
 public:
  explicit StationSource(const StationSourceOptions& o) {
    config_ = LoadStrategyConfigOrDefault(o.config_path);
    PreparePluginHost(host_, config_);
    strategy_ = std::make_unique<Strategy>(config_, host_);
    link::NetworkConfig net = link::LoadNetworkConfigOrDefault(o.network_path);
    link::ApplyPortOffset(net, o.port_offset);
    StationOptions so;
    so.record = o.record;
    so.log_folder = o.log_folder;
    so.strategy_config_path = o.config_path;
    so.network_config_path = o.network_path;
    if (o.refbox.empty()) {
      refbox::ServerOptions ro;
      ro.bind_address = "127.0.0.1";
      ro.port = net.refbox_port;
      server_ = std::make_unique<refbox::Server>(ro);
      so.refbox_host = "127.0.0.1";
      so.refbox_port = server_->Start();
    } else {
      refbox::ClientOptions co;
      refbox::ParseRefboxAddress(o.refbox, &co);
      so.refbox_host = co.host;
      so.refbox_port = co.port;
    }
    station_ = std::make_unique<Station>(so, net, *strategy_, udp_);
    const std::string file = net.file.empty() ? "the network config" : net.file;
    for (int id = 1; id <= 5; ++id) {
      const link::RobotAddress* a = net.Find(id);
      if (a && a->vision_port != 0)
        vision_[static_cast<std::size_t>(id - 1)] =
            link::FormatIpv4(a->vision_address) + ":" + std::to_string(a->vision_port);
      else
        vision_note_ +=
            (vision_note_.empty() ? "no vision_port in " + file + " for robot " : ", ") +
            std::to_string(id);
    }
  }

  bool Idle(double timeout_s) override {
    station_->link().WaitAndDrain(timeout_s);
    return true;
  }
  bool Step() override {
    station_->Step();
    for (const RobotReport& r : station_->reports()) reports_[r.robot_id] = r;
    if (++ticks_ % 25 == 0) reload_error_ = CheckTreeFiles(*strategy_, editor_.get());
    return true;
  }

  void Fill(Frame& f, const ViewRequest& view) override {
    f.source = "udp";
    f.field = config_.field;
    const Decision& d = strategy_->last();
    f.time_s = d.time_s;
    if (ticks_ > 0) {
      f.decision = DecisionToJson(d, *strategy_, /*explain=*/true);
      f.tick_us = d.timing.total;
    }
    for (const auto& [id, r] : reports_) f.reports.push_back(r);
    f.link = station_->link().AllStats();
    for (const link::RobotLinkStats& s : f.link)
      if (s.robot_id >= 1 && s.robot_id <= 5)
        f.pid[static_cast<std::size_t>(s.robot_id - 1)] = station_->link().pid(s.robot_id);
    const StationStatus st = station_->TakeStatus();
    f.refbox_state = st.refbox;
    if (st.refbox_rejected > 0)
      f.refbox_state += " (" + std::to_string(st.refbox_rejected) + " rejected)";
    f.refbox_last_command = st.refbox_last_command;
    f.score = {d.world.game.score_ours, d.world.game.score_theirs};
    f.game_time_s = st.time_s;
    f.loop_us = st.loop_mean_us;
    f.real_time_factor = 1;
    f.log_path = st.log_path;
    f.log_error = st.log_error;
    f.tree_reload_error = reload_error_.empty() ? st.tree_reload_error : reload_error_;
    f.manual = manual_;
    FillPluginFaults(f, *strategy_);
    f.vision = vision_;
    f.vision_note = vision_note_;
    if (view.want_map) FillHeatMap(f, view, ticks_ > 0, *strategy_, *this);
  }

  Strategy* strategy() override { return strategy_.get(); }
  TreeWeightEditor* weights() override {
    if (!editor_) editor_ = std::make_unique<TreeWeightEditor>(strategy_->player_tree());
    return editor_.get();
  }
  std::string SendRefbox(sdk::RefboxCommand command, int team) override {
    if (!server_) return "the RefBox is a real one (--refbox): its buttons are on its own screen";
    const std::vector<std::string> teams = server_->connected_teams();
    if (teams.empty()) return "the base station is not connected to the RefBox emulator yet";
    const std::string target = team < 0 ? "" : team == 0 ? teams.front() : kOtherTeam;
    server_->Send(command, target);
    return "";
  }
  std::string SetManualCommand(int team, int id,
                               std::optional<sdk::SkillCommand> command) override {
    if (team != 0) return "only the embedded simulator lets people drive an opponent robot";
    if (!station_->network_config().Find(id))
      return "robot " + std::to_string(id) + " is not in the network config";
    manual_[static_cast<std::size_t>(id - 1)] = command;
    station_->SetManualCommand(id, command);
    return "";
  }
  link::RobotLink* link() override { return &station_->link(); }
  void ResetCommunication() override { station_->link().Reset(); }
  std::string CloseLog() override {
    if (!station_->recorder()) return "";
    station_->recorder()->Flush();
    return station_->recorder()->path();
  }

 private:
  StrategyConfig config_;
  PluginHost host_;
  link::UdpNetwork udp_;
  std::unique_ptr<Strategy> strategy_;
  std::unique_ptr<refbox::Server> server_;
  std::unique_ptr<Station> station_;
  std::unique_ptr<TreeWeightEditor> editor_;
  std::map<int, RobotReport> reports_;
  std::array<std::optional<sdk::SkillCommand>, 5> manual_{};
  std::uint64_t ticks_ = 0;
  std::string reload_error_;
  std::array<std::string, 5> vision_{};
  std::string vision_note_;
};

}  // namespace

std::unique_ptr<Source> MakeStationSource(const StationSourceOptions& options) {
  return std::make_unique<StationSource>(options);
}

}  // namespace pbs::gui
