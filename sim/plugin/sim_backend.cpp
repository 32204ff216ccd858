// The `sim` backend (SPEC "Simulator"): the simulated world in-process, faster than real time.
// Poll() hands over our robots' report datagrams encoded by the codec, Send() takes command
// datagrams and decodes them with it, Advance(dt) runs the world on a simulated clock. The
// options are the backend's section of the network config:
//   {"codec": "native"|"lar-text", "seed": 1, "opponent": "ball-chaser"|"static",
//    "referee": false, "config": "strategy.json"}
// Our robots run every skill plugin found (the default plugin folders, PBS_PLUGIN_PATH and the
// strategy config's plugin_paths; the built-ins linked into this library otherwise), with the
// strategy config's parameter overrides (`config`: a strategy config file, default the default
// config); the opponent's robots run them with the manifests' parameters.
#include <algorithm>
#include <array>
#include <memory>
#include <string>

#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/json.h"
#include "pbs/core/link/codec.h"
#include "pbs/core/plugin_host.h"
#include "pbs/sdk/backend.h"
#include "pbs/sim/sim_session.h"

namespace pbs::sim {
namespace {

class SimBackendSession final : public sdk::BackendSession {
 public:
  SimBackendSession(std::unique_ptr<link::Codec> codec, const SimSessionOptions& options,
                    std::unique_ptr<PluginHost> host, const StrategyConfig& config)
      : codec_(std::move(codec)),
        host_(std::move(host)),
        session_(options, LoadSkills(*host_, config), LoadSkills(*host_)) {}

  void Poll(std::vector<sdk::Datagram>& out) override {
    for (RobotReport& r : reports_) {
      r.sequence = ++sequence_[static_cast<std::size_t>(r.robot_id - 1)] %
                   static_cast<std::uint32_t>(
                       std::min<std::uint64_t>(codec_->sequence_modulus(), 0xFFFFFFFFu));
      sdk::Datagram d;
      d.robot_id = r.robot_id;
      d.time_s = r.time_s;
      codec_->EncodeReport(r, d.bytes);
      out.push_back(std::move(d));
    }
    reports_.clear();
  }

  void Send(int robot_id, const std::vector<std::uint8_t>& bytes) override {
    RobotCommand c;
    const link::DecodeResult r = codec_->DecodeCommand(bytes, c);
    if (!r.ok() || robot_id < 1 || robot_id > kRobotsPerTeam ||
        (codec_->carries_robot_id() && c.robot_id != robot_id)) {
      ++dropped_;  // a robot ignores what it cannot read
      return;
    }
    session_.SetCommand(robot_id, c.command);
  }

  void Advance(double dt_s) override {
    if (dt_s > 0) session_.Advance(dt_s, reports_);
  }
  double Now() const override { return session_.now_s(); }

 private:
  std::unique_ptr<link::Codec> codec_;
  std::unique_ptr<PluginHost> host_;
  SimSession session_;
  std::vector<RobotReport> reports_;
  std::array<std::uint32_t, kRobotsPerTeam> sequence_{};
  std::uint64_t dropped_ = 0;
};

class SimBackend final : public sdk::Backend {
 public:
  std::unique_ptr<sdk::BackendSession> Open(const std::string& options_json,
                                            const sdk::Params&) const override {
    Json j = options_json.empty() ? Json::object() : ParseJson(options_json, "sim backend options");
    JsonObject o(j, "sim backend options", "");
    const std::string codec = o.String("codec", "native");
    SimSessionOptions s;
    s.seed = static_cast<std::uint32_t>(o.Integer("seed", 1, 0, 2147483647));
    const std::string opponent = o.String("opponent", "ball-chaser");
    s.referee = o.Bool("referee", false);
    const StrategyConfig config = LoadStrategyConfigOrDefault(o.String("config", ""));
    o.Finish();
    if (opponent == "ball-chaser")
      s.opponent = OpponentKind::kBallChaser;
    else if (opponent == "static")
      s.opponent = OpponentKind::kStatic;
    else
      throw Error("sim backend options: /opponent: expected ball-chaser or static, not '" +
                  opponent + "'" + DidYouMean(opponent, {"ball-chaser", "static"}));
    auto host = std::make_unique<PluginHost>();
    PreparePluginHost(*host, config);
    host->AddStaticPlugins();
    return std::make_unique<SimBackendSession>(link::MakeCodec(codec), s, std::move(host), config);
  }
};

}  // namespace
}  // namespace pbs::sim

PBS_REGISTER_PLUGIN(pbs::sim::SimBackend, "sim")
