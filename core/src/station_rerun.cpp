#include "pbs/core/station_rerun.h"

#include <deque>
#include <map>

#include "pbs/core/decision_diff.h"
#include "pbs/core/error.h"
#include "pbs/core/link/transport.h"
#include "pbs/core/refbox/protocol.h"
#include "pbs/core/station.h"

namespace pbs {

struct StationRerun::Impl {
  // Host names get stand-in addresses: the re-run's network is in memory, any address will do.
  static link::NetworkConfig Offline(link::NetworkConfig c) {
    link::ResolveHosts(c, /*offline=*/true);
    return c;
  }

  Strategy& strategy;
  link::NetworkConfig config;
  link::MemoryNetwork network;
  link::ManualClock clock;
  std::unique_ptr<link::RobotLink> link;
  std::map<int, std::unique_ptr<link::DatagramSocket>> senders;  // by robot id
  refbox::Parser parser;
  std::deque<refbox::RefboxEvent> pending;
  std::vector<RobotReport> reports;

  Impl(Strategy& s, link::NetworkConfig c)
      : strategy(s), config(Offline(std::move(c))), parser(config.TeamAddresses()) {
    link = std::make_unique<link::RobotLink>(config, network, clock.clock());
    // Each robot's reports come from where the config says it sends them, so the link's sender
    // check passes as it did for the robot at the match.
    for (const link::RobotAddress& a : config.robots)
      senders[a.id] = network.Open({a.address, a.report_source_port});
  }
};

StationRerun::StationRerun(const LogHeader& header, Strategy& strategy) {
  if (header.network_config_text.empty())
    throw Error("the log's header has no network config (not written by pbs station?)");
  const std::string name =
      header.network_config_path.empty() ? "(log header)" : header.network_config_path;
  link::NetworkConfig config =
      link::ParseNetworkConfig(ParseJson(header.network_config_text, name), name);
  impl_ = std::make_unique<Impl>(strategy, std::move(config));
  strategy.Reset();
}

StationRerun::~StationRerun() = default;

const link::RobotLink& StationRerun::link() const {
  return *impl_->link;
}

const std::vector<RobotReport>& StationRerun::reports() const {
  return impl_->reports;
}

std::string StationRerun::Tick(const RecordedTick& input) {
  Impl& im = *impl_;
  for (const LogRecord& r : input.refbox) {
    if (r.direction != LogDirection::kIn) continue;
    if (auto e = im.parser.Parse(r.payload)) im.pending.push_back(std::move(*e));
  }
  nlohmann::json recorded;
  if (!TryParseJson(input.recorded_decision, recorded)) recorded = nullptr;
  const nlohmann::json& time = DecisionMember(recorded, "time");
  const double tick_s = time.is_number() ? time.get<double>() : input.time_s;
  // The station polled once per tick, so every report of the tick carries that poll's time.
  double poll_s = tick_s;
  bool any = false;
  for (const LogRecord& r : input.packets) {
    if (r.direction != LogDirection::kIn || r.channel != LogChannel::kGame) continue;
    auto it = im.senders.find(r.robot_id);
    if (it == im.senders.end()) continue;
    if (!any) poll_s = r.time_s;
    any = true;
    it->second->SendTo(
        std::span(reinterpret_cast<const std::uint8_t*>(r.payload.data()), r.payload.size()),
        im.link->report_endpoint(r.robot_id));
  }
  im.clock.Set(poll_s);
  im.reports.clear();
  im.link->Poll(im.reports);
  TickInput in;
  in.time_s = tick_s;
  in.reports = im.reports;
  const nlohmann::json& n_json = DecisionMember(recorded, kRefboxEventsKey);
  const std::size_t n = n_json.is_number_unsigned() ? n_json.get<std::size_t>() : im.pending.size();
  std::vector<refbox::RefboxEvent> events;
  for (std::size_t i = 0; i < n && !im.pending.empty(); ++i) {
    events.push_back(std::move(im.pending.front()));
    im.pending.pop_front();
  }
  in.refbox = ToRefboxInputs(events);
  const Decision& d = im.strategy.Tick(in);
  Json j = DecisionToJson(d, im.strategy);
  // Only where the recorded record has the count (a station's): a match's records have none.
  if (n_json.is_number_unsigned()) j[kRefboxEventsKey] = events.size();
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

}  // namespace pbs
