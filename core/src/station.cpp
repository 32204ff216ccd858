#include "pbs/core/station.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>
#include <thread>

#include "pbs/core/error.h"
#include "pbs/core/link/transport.h"
#include "pbs/core/refbox/client.h"
#include "pbs/core/refbox/protocol.h"
#include "pbs/core/refbox/world_state.h"
#include "pbs/core/world_json.h"

namespace pbs {

namespace {

double SteadyNowS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

LogChannel ToLogChannel(link::PacketEvent::Channel c) {
  return c == link::PacketEvent::Channel::kDebug ? LogChannel::kDebug : LogChannel::kGame;
}

// What the RefBox is told about our robots: where each is going and the skill it runs.
refbox::WorldStateInput WorldStateFrom(const Decision& d, const std::map<int, double>& battery) {
  refbox::WorldStateInput in;
  in.world = d.world;
  in.intention = d.game_leaf;
  for (const RobotDecision& r : d.robots) {
    refbox::RobotIntent intent;
    intent.id = r.id;
    for (const sdk::TeamRobot& t : d.world.team)
      if (t.id == r.id) intent.target = t.pose;
    if (r.has_target) {
      intent.target.x = r.target.x;
      intent.target.y = r.target.y;
    }
    intent.intention = r.skill;
    if (auto it = battery.find(r.id); it != battery.end()) intent.battery_pct = it->second;
    in.robots.push_back(intent);
  }
  return in;
}

}  // namespace

std::vector<RefboxInput> ToRefboxInputs(const std::vector<refbox::RefboxEvent>& events) {
  std::vector<RefboxInput> out;
  out.reserve(events.size());
  for (const refbox::RefboxEvent& e : events)
    out.push_back(RefboxInput{e.command, e.team, e.robot_id.value_or(-1)});
  return out;
}

std::string TeamAddressFor(std::uint32_t base_station) {
  const std::string team = refbox::TeamAddressForPeer(link::FormatIpv4(base_station));
  return team.empty() ? std::string(refbox::kLoopbackTeam) : team;
}

Station::Station(StationOptions options, link::NetworkConfig network_config, Strategy& strategy,
                 link::Network& network)
    : options_(std::move(options)),
      network_config_(std::move(network_config)),
      strategy_(strategy),
      start_steady_s_(SteadyNowS()) {
  if (!(options_.rate_hz > 0) || options_.rate_hz > 1000)
    throw Error("the station's rate must be in (0, 1000] Hz, got " +
                std::to_string(options_.rate_hz));
  if (options_.record) {
    RecorderOptions ro;
    ro.path = options_.log_path;
    ro.folder = options_.log_folder;
    recorder_ = std::make_unique<Recorder>(
        ro,
        MakeLogHeader(options_.strategy_config_path, options_.network_config_path, "pbs station"));
  }
  link_ = std::make_unique<link::RobotLink>(network_config_, network, [this] { return Now(); });
  if (recorder_) {
    Recorder* rec = recorder_.get();
    link_->SetPacketTap([this, rec](const link::PacketEvent& e) {
      if (!e.outgoing && e.drop != link::DropReason::kNone) {
        ++pending_drops_[{e.robot_id, ToLogChannel(e.channel)}][static_cast<std::size_t>(e.drop)];
        return;
      }
      rec->Packet(e.outgoing ? LogDirection::kOut : LogDirection::kIn, ToLogChannel(e.channel),
                  e.robot_id,
                  std::string_view(reinterpret_cast<const char*>(e.bytes.data()), e.bytes.size()),
                  e.time_s);
    });
  }
  if (options_.use_refbox) {
    refbox::ClientOptions co;
    co.host = options_.refbox_host.empty() ? network_config_.refbox_host : options_.refbox_host;
    co.port = options_.refbox_port != 0 ? options_.refbox_port : network_config_.refbox_port;
    co.team_addresses = network_config_.TeamAddresses();
    co.team_address = co.team_addresses.front();
    if (recorder_) {
      Recorder* rec = recorder_.get();
      co.on_traffic = [rec, this](bool incoming, std::string_view text) {
        rec->Refbox(incoming ? LogDirection::kIn : LogDirection::kOut, text, Now());
      };
    }
    client_ = std::make_unique<refbox::Client>(co);
    client_->Start();
  }
}

Station::~Station() {
  // The client's thread writes RefBox traffic into the log: stop it before the log closes.
  if (client_) client_->Stop();
  client_.reset();
  if (recorder_) recorder_->Flush();
}

void Station::SetManualCommand(int id, std::optional<sdk::SkillCommand> command) {
  if (command)
    manual_[id] = *command;
  else
    manual_.erase(id);
}

double Station::Now() const {
  return SteadyNowS() - start_steady_s_;
}

const Decision& Station::Step() {
  const double start_s = Now();
  TickInput input;
  input.time_s = start_s;
  reports_.clear();
  link_->Poll(reports_);
  input.reports = reports_;
  if (recorder_) {
    for (const auto& [key, counts] : pending_drops_) {
      Json j = Json::object();
      for (std::size_t i = 1; i < counts.size(); ++i)
        if (counts[i] > 0) j[link::DropReasonName(static_cast<link::DropReason>(i))] = counts[i];
      if (!j.empty()) recorder_->Drops(key.second, key.first, j.dump(), start_s);
    }
    pending_drops_.clear();
  }
  for (const RobotReport& r : reports_) battery_pct_[r.robot_id] = r.diagnostics.battery_pct;
  std::size_t events = 0;
  if (client_) {
    const std::vector<refbox::RefboxEvent> taken = client_->TakeEvents();
    events = taken.size();
    input.refbox = ToRefboxInputs(taken);
  }
  const Decision& d = strategy_.Tick(input);
  std::vector<int> commanded;
  for (RobotCommand c : strategy_.Commands()) {
    if (!network_config_.Find(c.robot_id)) continue;
    if (auto m = manual_.find(c.robot_id); m != manual_.end()) c.command = m->second;
    link_->Send(c);
    commanded.push_back(c.robot_id);
  }
  // A robot that reports but is not in the world (it does not know where it is yet) is told to
  // stand still rather than nothing: the seed's Webots controller reports only when commanded.
  for (const link::RobotAddress& a : network_config_.robots) {
    if (std::find(commanded.begin(), commanded.end(), a.id) != commanded.end()) continue;
    if (link_->stats(a.id).state != link::LinkState::kConnected) continue;
    RobotCommand stop;
    stop.robot_id = a.id;
    stop.command.skill_id = sdk::kSkillStop;
    if (auto m = manual_.find(a.id); m != manual_.end()) stop.command = m->second;
    link_->Send(stop);
  }
  if (client_) client_->SetWorldState(WorldStateFrom(d, battery_pct_));
  if (recorder_) {
    Json j = DecisionToJson(d, strategy_);
    j[kRefboxEventsKey] = events;
    recorder_->Decision(j.dump(-1, ' ', false, Json::error_handler_t::replace), Now());
    for (const Json& k : kicks_.Observe(d, strategy_))
      recorder_->Kick(k["kicker"].get<int>(), k.dump(), Now());
  }
  ++ticks_;
  ++period_ticks_;
  refbox_events_ += events;
  const double loop_us = (Now() - start_s) * 1e6;
  tick_sum_us_ += d.timing.total;
  tick_max_us_ = std::max(tick_max_us_, d.timing.total);
  loop_sum_us_ += loop_us;
  loop_max_us_ = std::max(loop_max_us_, loop_us);
  return d;
}

void Station::Run(const std::function<bool()>& keep_running, double duration_s,
                  const std::function<void(const StationStatus&)>& on_status) {
  const double period_s = 1.0 / options_.rate_hz;
  const double begin_s = Now();
  double next_tick_s = begin_s;
  double next_status_s = begin_s + 1.0;
  auto done = [&] {
    return (keep_running && !keep_running()) || (duration_s > 0 && Now() - begin_s >= duration_s);
  };
  while (!done()) {
    const double now = Now();
    if (now < next_tick_s) {
      // Sleep in short slices so that a stop request is seen within a few milliseconds.
      // Read the sockets while waiting, so a flood cannot overflow their buffers between ticks.
      const double wait_s = std::min(next_tick_s - now, 0.01);
      link_->WaitAndDrain(wait_s);
      continue;
    }
    const double lag_us = (now - next_tick_s) * 1e6;
    start_lag_max_us_ = std::max(start_lag_max_us_, lag_us);
    start_lag_run_max_us_ = std::max(start_lag_run_max_us_, lag_us);
    if (now - next_tick_s >= period_s) {
      ++late_ticks_;
      next_tick_s = now;  // skip the missed ticks: a late command is no use to a robot
    }
    Step();
    next_tick_s += period_s;
    if (Now() >= next_status_s) {
      if (on_status) on_status(TakeStatus());
      next_status_s += 1.0;
    }
    // A changed tree file is picked up between ticks (a refusal keeps the old tree).
    if (ticks_ % static_cast<std::uint64_t>(std::max(1.0, options_.rate_hz)) == 0) {
      const std::string refusal = strategy_.ReloadTreesIfChanged();
      if (!refusal.empty()) tree_reload_error_ = refusal;
    }
  }
  if (recorder_) recorder_->Flush();
  if (on_status) on_status(TakeStatus());
}

StationStatus Station::TakeStatus() {
  StationStatus s;
  s.time_s = Now();
  s.ticks = ticks_;
  s.period_ticks = period_ticks_;
  if (period_ticks_ > 0) {
    s.tick_mean_us = tick_sum_us_ / period_ticks_;
    s.loop_mean_us = loop_sum_us_ / period_ticks_;
  }
  s.tick_max_us = tick_max_us_;
  s.loop_max_us = loop_max_us_;
  s.late_ticks = late_ticks_;
  s.start_lag_max_us = start_lag_max_us_;
  s.start_lag_run_max_us = start_lag_run_max_us_;
  s.robots = link_->AllStats();
  if (client_) {
    s.refbox = refbox::ToString(client_->connection());
    const refbox::RefboxState st = client_->state();
    if (st.last_command) s.refbox_last_command = ToString(*st.last_command);
    const refbox::ClientStats cs = client_->stats();
    s.refbox_messages = cs.messages_received;
    s.refbox_rejected = cs.rejected + cs.dropped_oversize;
    s.refbox_last_error = cs.last_error;
  } else {
    s.refbox = "off";
  }
  s.refbox_events = refbox_events_;
  if (recorder_) {
    s.log_path = recorder_->path();
    s.log_records = recorder_->records();
    s.log_error = recorder_->failure();
  }
  s.game_leaf = strategy_.last().game_leaf;
  s.tree_reload_error = tree_reload_error_;
  const PluginFaults& faults = strategy_.faults();
  s.plugin_faults = faults.total();
  s.plugin_faults_by_plugin = faults.by_plugin();
  if (faults.total() > 0) s.last_plugin_fault = FormatFault(faults.last());
  period_ticks_ = 0;
  tick_sum_us_ = tick_max_us_ = loop_sum_us_ = loop_max_us_ = start_lag_max_us_ = 0;
  return s;
}

Json StatusToJson(const StationStatus& s) {
  Json robots = Json::array();
  for (const link::RobotLinkStats& r : s.robots) {
    Json drops = Json::object();
    for (std::size_t i = 1; i < static_cast<std::size_t>(link::DropReason::kCount); ++i)
      if (r.drops[i] > 0)
        drops[link::DropReasonName(static_cast<link::DropReason>(i))] = r.drops[i];
    robots.push_back({{"id", r.robot_id},
                      {"state", link::LinkStateName(r.state)},
                      {"age_s", r.age_s},
                      {"rate_hz", r.rate_hz},
                      {"received", r.received},
                      {"accepted", r.accepted},
                      {"lost", r.lost},
                      {"loss_pct", r.loss_pct},
                      {"comms_quality_pct", r.comms_quality_pct},
                      {"drops", drops},
                      {"commands_sent", r.commands_sent},
                      {"commands_refused", r.commands_refused}});
  }
  const Json refbox_error = s.refbox_last_error.empty() ? Json(nullptr) : Json(s.refbox_last_error);
  Json j{{"time_s", s.time_s},
         {"ticks", s.ticks},
         {"period_ticks", s.period_ticks},
         {"tick_us", {{"mean", s.tick_mean_us}, {"max", s.tick_max_us}}},
         {"loop_us", {{"mean", s.loop_mean_us}, {"max", s.loop_max_us}}},
         {"late_ticks", s.late_ticks},
         {"start_lag_us", {{"max", s.start_lag_max_us}, {"run_max", s.start_lag_run_max_us}}},
         {"game_leaf", s.game_leaf},
         {"refbox",
          {{"connection", s.refbox},
           {"last_command",
            s.refbox_last_command.empty() ? Json(nullptr) : Json(s.refbox_last_command)},
           {"events", s.refbox_events},
           {"messages", s.refbox_messages},
           {"rejected", s.refbox_rejected},
           {"last_error", refbox_error}}},
         {"log",
          {{"path", s.log_path.empty() ? Json(nullptr) : Json(s.log_path)},
           {"records", s.log_records},
           {"error", s.log_error.empty() ? Json(nullptr) : Json(s.log_error)}}},
         {"robots", robots}};
  if (!s.tree_reload_error.empty()) j["tree_reload_error"] = s.tree_reload_error;
  Json by_plugin = Json::object();
  for (const auto& [name, n] : s.plugin_faults_by_plugin) by_plugin[name] = n;
  j["plugin_faults"] = {
      {"total", s.plugin_faults},
      {"by_plugin", by_plugin},
      {"last", s.last_plugin_fault.empty() ? Json(nullptr) : Json(s.last_plugin_fault)}};
  return j;
}

std::string FormatStatus(const StationStatus& s) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(1);
  o << "t=" << s.time_s << " s  ticks " << s.ticks << " (+" << s.period_ticks << ")  tick "
    << s.tick_mean_us << " us mean / " << s.tick_max_us << " max  loop " << s.loop_mean_us << " / "
    << s.loop_max_us << " us  late " << s.late_ticks << "  start lag " << s.start_lag_max_us
    << " us max  refbox " << s.refbox;
  if (!s.refbox_last_command.empty()) o << " (" << s.refbox_last_command << ")";
  if (s.refbox_rejected > 0) o << " " << s.refbox_rejected << " rejected";
  o << "  leaf " << (s.game_leaf.empty() ? "-" : s.game_leaf);
  o << "  log " << (s.log_path.empty() ? "off" : s.log_path) << "\n";
  if (!s.log_error.empty()) o << "  LOG STOPPED (the match goes on): " << s.log_error << "\n";
  for (const link::RobotLinkStats& r : s.robots) {
    o << "  robot " << r.robot_id << "  " << std::left << std::setw(10)
      << link::LinkStateName(r.state) << std::right << " " << std::setw(5) << r.rate_hz
      << " Hz  loss " << r.loss_pct << " %  dropped " << r.drops_total() << "  sent "
      << r.commands_sent;
    if (r.commands_refused > 0) o << "  refused " << r.commands_refused;
    o << "\n";
  }
  if (!s.tree_reload_error.empty()) o << "  tree reload refused: " << s.tree_reload_error << "\n";
  if (s.plugin_faults > 0) {
    o << "  plugin faults " << s.plugin_faults << " (";
    const char* sep = "";
    for (const auto& [name, n] : s.plugin_faults_by_plugin)
      o << sep << name << " " << n, sep = ", ";
    o << "), the tick goes on; last: " << s.last_plugin_fault << "\n";
  }
  return o.str();
}

}  // namespace pbs
