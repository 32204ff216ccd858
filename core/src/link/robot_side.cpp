#include "pbs/core/link/robot_side.h"

#include "pbs/core/error.h"

namespace pbs::link {

RobotSide::RobotSide(const NetworkConfig& network_config, int robot_id, Network& network)
    : id_(robot_id), codec_(MakeCodec(network_config.codec)) {
  NetworkConfig config = network_config;
  if (!config.resolved()) ResolveHosts(config);
  const RobotAddress* a = config.Find(robot_id);
  if (!a) throw Error("no robot " + std::to_string(robot_id) + " in the network config");
  report_socket_ = network.Open(Endpoint{a->address, a->report_source_port});
  command_socket_ = network.Open(Endpoint{a->address, a->command_port});
  debug_socket_ = network.Open(Endpoint{a->address, a->debug_robot_port});
  report_target_ = Endpoint{config.base_station, a->report_port};
  debug_target_ = Endpoint{config.base_station, a->debug_port};
}

void RobotSide::SendReport(const RobotReport& report) {
  RobotReport r = report;
  r.robot_id = id_;
  sequence_ = static_cast<std::uint32_t>((sequence_ + 1) % codec_->sequence_modulus());
  r.sequence = sequence_;
  r.has_diagnostics = report.has_diagnostics && reports_sent_ % diagnostics_every_ == 0;
  ++reports_sent_;
  codec_->EncodeReport(r, scratch_);
  report_socket_->SendTo(scratch_, report_target_);
}

std::size_t RobotSide::PollCommands(std::vector<RobotCommand>& out) {
  Datagram d;
  RobotCommand c;
  std::size_t n = 0;
  while (command_socket_->Receive(d)) {
    const DecodeResult res = codec_->DecodeCommand(d.bytes, c);
    if (res.reason == DropReason::kNoCommand) {
      ++start_commands_;  // nothing to do: keep doing what it did
      continue;
    }
    if (!res.ok()) {
      ++drops_[static_cast<std::size_t>(res.reason)];
      continue;
    }
    c.robot_id = id_;
    out.push_back(c);
    ++n;
  }
  return n;
}

std::size_t RobotSide::ServicePid() {
  Datagram d;
  PidMessage m;
  std::size_t n = 0;
  while (debug_socket_->Receive(d)) {
    const DecodeResult res = codec_->DecodePid(d.bytes, PidDirection::kToRobot, m);
    if (!res.ok()) {
      ++drops_[static_cast<std::size_t>(res.reason)];
      continue;
    }
    ++n;
    PidMessage answer;
    answer.robot_id = id_;
    switch (m.type) {
      case PidMessage::Type::kGet:
        answer.type = PidMessage::Type::kGains;
        answer.all_gains = gains_;
        break;
      case PidMessage::Type::kSet:
        gains_[static_cast<std::size_t>(m.skill - 1)] = m.gains;
        // The seed's Go robot saves its gains when it gets Cover's (skills.go DecodePids, case
        // 5 calls SaveSkillsCalibratedValues); a lar-text robot here does the same.
        if (m.skill == sdk::kSkillCover && !codec_->carries_robot_id()) ++saves_;
        answer.type = PidMessage::Type::kAck;
        answer.skill = m.skill;
        answer.gains = m.gains;
        break;
      case PidMessage::Type::kSave:
        ++saves_;
        continue;
      default:
        continue;
    }
    codec_->EncodePid(answer, scratch_);
    debug_socket_->SendTo(scratch_, debug_target_);
  }
  return n;
}

}  // namespace pbs::link
