#include "pbs/sim/match.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <iomanip>
#include <sstream>
#include <thread>

#include "pbs/core/calibration.h"
#include "pbs/core/cpu_time.h"
#include "pbs/core/error.h"
#include "pbs/core/link/clock.h"
#include "pbs/core/link/codec.h"
#include "pbs/core/link/network_config.h"
#include "pbs/core/link/robot_link.h"
#include "pbs/core/link/robot_side.h"
#include "pbs/core/link/transport.h"
#include "pbs/core/percentile.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/recorder.h"
#include "pbs/core/refbox/protocol.h"
#include "pbs/core/strategy.h"
#include "pbs/sim/camera.h"
#include "pbs/sim/opponents.h"
#include "pbs/sim/perception.h"
#include "pbs/sim/robot_runner.h"
#include "pbs/sim/sim_session.h"

namespace pbs::sim {
namespace {

// Each team's RefBox address: team 0 is the base station on loopback; team 1 the next one.
constexpr const char* kTeamAddress[kTeams] = {refbox::kLoopbackTeam, "224.16.32.128"};

link::NetworkConfig MatchNetwork(const std::string& codec) {
  return link::ParseNetworkConfig(link::MatchNetworkJson(codec, kRobotsPerTeam), "(match network)");
}

double Seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// One job at a time on a thread of its own, handed over and awaited every tick (some 30,000
// times a match), so the hand-over spins briefly before it sleeps: a tick is about 100 us, a
// sleeping thread takes tens of microseconds to wake. The job's exception is rethrown by Wait.
class TeamThread {
 public:
  TeamThread() : thread_([this] { Loop(); }) {}
  ~TeamThread() {
    Post(kStop);
    thread_.join();
  }
  TeamThread(const TeamThread&) = delete;
  TeamThread& operator=(const TeamThread&) = delete;

  void Start(std::function<void()> job) {
    job_ = std::move(job);
    Post(kJob);
  }
  void Wait() {
    AwaitNot(kJob);
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  }
  double cpu_s() const { return cpu_s_; }  // read after Wait

 private:
  enum State : int { kIdle, kJob, kStop };
  static constexpr int kSpins = 20000;

  void Post(State s) {
    state_.store(s, std::memory_order_release);
    state_.notify_one();
  }
  // Until the state is no longer `s`: spinning first, then asleep.
  void AwaitNot(State s) {
    for (int spin = 0; state_.load(std::memory_order_acquire) == s; ++spin)
      if (spin >= kSpins) state_.wait(s, std::memory_order_acquire);
  }
  void Loop() {
    for (;;) {
      AwaitNot(kIdle);
      if (state_.load(std::memory_order_acquire) == kStop) return;
      const double cpu0 = ThreadCpuSeconds();
      try {
        job_();
      } catch (...) {
        error_ = std::current_exception();
      }
      cpu_s_ += ThreadCpuSeconds() - cpu0;
      Post(kIdle);
    }
  }

  std::atomic<int> state_{kIdle};
  std::function<void()> job_;
  std::exception_ptr error_;
  double cpu_s_ = 0;
  std::thread thread_;  // last: started once the members it uses exist
};

// Only a self-play match has a second strategy to tick beside the first.
bool TeamsOnTwoThreads(const MatchOptions& o) {
  return o.team_threads && o.opponent == OpponentKind::kPbs;
}

}  // namespace

const char* ToString(OpponentKind kind) {
  switch (kind) {
    case OpponentKind::kPbs:
      return "pbs";
    case OpponentKind::kBallChaser:
      return "ball-chaser";
    case OpponentKind::kStatic:
      return "static";
    case OpponentKind::kZone:
      return "zone";
    case OpponentKind::kPress:
      return "press";
  }
  return "?";
}

double MatchStats::possession_pct(int team) const {
  const double a = teams[0].possession_s, b = teams[1].possession_s;
  if (a + b <= 0) return 50;
  return 100 * (team == 0 ? a : b) / (a + b);
}

struct Match::Impl {
  KickEventLog kicks;  // our kicks for the log's kick records (calibration)
  struct PendingPass {
    bool active = false;
    int team = 0, receiver = 0;
  };

  Impl(const MatchOptions& o, PluginHost& ours_host, PluginHost& theirs_host)
      : options(Checked(o)),
        strategies{std::make_unique<Strategy>(options.ours, ours_host),
                   options.opponent == OpponentKind::kPbs
                       ? std::make_unique<Strategy>(options.theirs, theirs_host)
                       : nullptr},
        world(SimConfig{}, o.seed),
        eyes(MakePerception(o), world.config(), o.seed * 2654435761u + 1),
        runner(world, eyes, RobotSkills(ours_host)),
        referee(RefereeOptions(o), world.config()),
        net_config(MatchNetwork(o.codec)),
        link(net_config, network, clock.clock()),
        parsers{refbox::Parser(kTeamAddress[0]), refbox::Parser(kTeamAddress[1])} {
    options.referee = referee.config();
    if (options.opponent != OpponentKind::kPbs)
      yardstick = MakeOpponentTeam(options.opponent, options.seed);
    for (int id = 1; id <= kRobotsPerTeam; ++id) {
      sides.push_back(std::make_unique<link::RobotSide>(net_config, id, network));
      sides.back()->set_report_target(link.report_endpoint(id));
      sides.back()->set_debug_target(link.debug_endpoint(id));
    }
    if (options.recorder) {
      link.SetPacketTap([this](const link::PacketEvent& e) {
        options.recorder->Packet(
            e.outgoing ? LogDirection::kOut : LogDirection::kIn,
            e.channel == link::PacketEvent::Channel::kDebug ? LogChannel::kDebug
                                                            : LogChannel::kGame,
            e.robot_id,
            std::string_view(reinterpret_cast<const char*>(e.bytes.data()), e.bytes.size()),
            clock.now());
      });
    }
    steps_per_tick = std::max<int>(
        1, static_cast<int>(std::lround(1.0 / options.tick_hz / world.config().step_s)));
    // Every tick's time is kept: room for all of them now, not a reallocation between ticks.
    for (auto& v : tick_us)
      v.reserve(static_cast<std::size_t>(options.duration_s * options.tick_hz) + 64);
    if (TeamsOnTwoThreads(options)) team_thread = std::make_unique<TeamThread>();
  }

  static const MatchOptions& Checked(const MatchOptions& o) {
    if (!(o.duration_s > 0) || !std::isfinite(o.duration_s))
      throw Error("match: the duration must be a positive number of seconds");
    if (o.half_s < 0 || o.half_s > o.duration_s)
      throw Error("match: a half must be between 0 and the duration");
    if (!(o.tick_hz > 0) || o.tick_hz > 200)
      throw Error("match: the tick rate must be in (0, 200] Hz");
    link::MakeCodec(o.codec);  // throws for an unknown codec, with a suggestion
    return o;
  }
  /// Each team's robots run the skills its strategy hands out (with its config's parameters); a
  /// baseline opponent's robots run the skills of our host with their manifests' parameters.
  TeamSkills RobotSkills(PluginHost& ours_host) const {
    return {strategies[0]->skills(),
            strategies[1] ? strategies[1]->skills() : LoadSkills(ours_host)};
  }
  static PerceptionConfig MakePerception(const MatchOptions& o) {
    PerceptionConfig p;
    p.noise = o.perception_noise;
    return p;
  }
  static RefereeConfig RefereeOptions(const MatchOptions& o) {
    RefereeConfig r = o.referee;
    r.duration_s = o.duration_s;
    r.half_s = o.half_s;
    return r;
  }

  // --- one physics step's bookkeeping -----------------------------------------------------
  void CountStep(double step_s) {
    const SimState& s = world.State();
    const bool playing = referee.playing();
    if (playing) {
      stats.in_play_s += step_s;
      if (s.ball.holder_team >= 0)
        stats.teams[static_cast<std::size_t>(s.ball.holder_team)].possession_s += step_s;
    }
    if (!playing) {
      pass.active = kick.active = false;  // a stoppage ends a kick in flight
      last_played = -1;
    }
    if (pass.active && s.ball.holder_team >= 0) {
      if (s.ball.holder_team == pass.team && s.ball.holder_id == pass.receiver)
        ++stats.teams[static_cast<std::size_t>(pass.team)].passes_completed;
      pass.active = false;
    }
    if (kick.active && s.ball.holder_team >= 0) {
      if (s.ball.holder_team != kick.team)
        ++stats.teams[static_cast<std::size_t>(s.ball.holder_team)].interceptions;
      kick.active = false;
    }
    if (s.last_goal.count != goals_seen) {
      // An own goal: the conceding team held or kicked the ball last (a deflection or a save
      // is a touch, not play); with neither since the restart, it touched it last.
      goals_seen = s.last_goal.count;
      const int conceding = 1 - s.last_goal.scoring_team;
      const int by = last_played >= 0 ? last_played : s.ball.last_touch_team;
      if (playing && by == conceding) ++stats.teams[static_cast<std::size_t>(conceding)].own_goals;
    }
    if (s.ball.holder_team >= 0) last_played = s.ball.holder_team;
    for (int t = 0; t < kTeams; ++t)
      for (int id = 1; id <= kRobotsPerTeam; ++id) {
        if (!s.robot(t, id).kicked) continue;
        TeamStats& ts = stats.teams[static_cast<std::size_t>(t)];
        ++ts.kicks;
        kick = {true, t, 0};
        last_played = t;
        const sdk::SkillCommand& c = runner.command(t, id);
        if (c.skill_id != sdk::kSkillKick) continue;
        if (c.args[2] != 0) {
          ++ts.shots;
        } else {
          ++ts.passes_tried;
          pass = {true, t,
                  receivers[static_cast<std::size_t>(t)][static_cast<std::size_t>(id - 1)]};
        }
      }
  }

  // --- RefBox messages --------------------------------------------------------------------
  void DeliverRefbox(double t) {
    for (auto& in : refbox_in) in.clear();
    for (const RefereeCall& call : calls) {
      const std::string target = call.team < 0 ? "" : kTeamAddress[call.team];
      const std::string text = refbox::CommandMessage(call.command, target);
      std::string framed = text;
      framed.push_back('\0');
      for (int team = 0; team < kTeams; ++team) {
        if (team == 0 && options.recorder) options.recorder->Refbox(LogDirection::kIn, text, t);
        messages.clear();
        framers[static_cast<std::size_t>(team)].Feed(framed, &messages);
        for (const std::string& m : messages) {
          ++stats.refbox_messages;
          auto event = parsers[static_cast<std::size_t>(team)].Parse(m);
          if (!event) {
            ++stats.refbox_rejected;
            continue;
          }
          RefboxInput in{event->command, event->team, event->robot_id.value_or(-1)};
          refbox_in[static_cast<std::size_t>(team)].push_back(in);
        }
      }
    }
    calls.clear();
  }

  // --- the teams --------------------------------------------------------------------------
  void NoteReceivers(int team, const Decision& d) {
    auto& rec = receivers[static_cast<std::size_t>(team)];
    rec.fill(0);
    for (const RobotDecision& r : d.robots) {
      const int next = r.intent.receiver;
      if (r.intent.kind != sdk::BallIntent::Kind::kPass || next < 0 ||
          next >= static_cast<int>(d.world.team.size()))
        continue;
      if (r.id >= 1 && r.id <= kRobotsPerTeam)
        rec[static_cast<std::size_t>(r.id - 1)] = d.world.team[static_cast<std::size_t>(next)].id;
    }
  }

  // Each team's tick times in its own vector: with team_threads the two are timed at once.
  // Its CPU time too: a tick whose wall time is far above it was preempted (another process,
  // the virtual machine), not slow.
  const Decision& TimedTick(int team, const TickInput& in) {
    const auto a = std::chrono::steady_clock::now();
    const double cpu0 = ThreadCpuSeconds();
    const Decision& d = strategies[static_cast<std::size_t>(team)]->Tick(in);
    // Both clocks read before the times are stored: a growing vector's copy is not the tick's.
    const double wall_us = Seconds(a, std::chrono::steady_clock::now()) * 1e6;
    const double cpu_us = (ThreadCpuSeconds() - cpu0) * 1e6;
    const auto i = static_cast<std::size_t>(team);
    tick_us[i].push_back(static_cast<float>(wall_us));
    tick_max_cpu_us[i] = std::max(tick_max_cpu_us[i], cpu_us);
    return d;
  }

  void TickOurs(double t) {
    for (const SimReport& r : pending)
      if (r.team == 0) sides[static_cast<std::size_t>(r.report.robot_id - 1)]->SendReport(r.report);
    clock.Set(t);
    TickInput in;
    in.time_s = t;
    in.refbox = refbox_in[0];
    link.Poll(in.reports);
    stats.reports_delivered += in.reports.size();
    const Decision& d = TimedTick(0, in);
    last_reports.swap(in.reports);  // kept for the GUI without a copy per tick
    NoteReceivers(0, d);
    const double dt = 1.0 / options.tick_hz;
    stats.phase_s[ToString(d.phase)] += dt;
    stats.leaf_s[d.game_leaf.empty() ? "(none)" : d.game_leaf] += dt;
    if (options.recorder) {
      options.recorder->Decision(DecisionToJson(d, *strategies[0]).dump(), t);
      for (const Json& k : kicks.Observe(d, *strategies[0]))
        options.recorder->Kick(k["kicker"].get<int>(), k.dump(), t);
    }
    for (RobotCommand c : strategies[0]->Commands()) {
      if (c.robot_id >= 1 && c.robot_id <= kRobotsPerTeam) {
        if (const auto& m = manual[0][static_cast<std::size_t>(c.robot_id - 1)]) c.command = *m;
      }
      link.Send(c);
    }
    for (auto& side : sides) {
      commands.clear();
      side->PollCommands(commands);
      side->ServicePid();  // the debug channel answers like a robot's (gains are not simulated)
      for (const RobotCommand& c : commands) {
        runner.SetCommand(0, c.robot_id, c.command);
        ++stats.commands_delivered;
      }
    }
  }

  // Team 1's input: its robots' reports of this tick, handed over directly (docs/simulator.md).
  void TheirInput(double t) {
    theirs_in.time_s = t;
    theirs_in.refbox = refbox_in[1];
    theirs_in.reports.clear();
    for (const SimReport& r : pending)
      if (r.team == 1) {
        theirs_in.reports.push_back(r.report);
        theirs_in.reports.back().time_s = t;
      }
  }
  // What team 1's tick decided, given to its robots (after the tick, on the caller's thread).
  void ApplyTheirs(const Decision& d) {
    NoteReceivers(1, d);
    for (const RobotCommand& c : strategies[1]->Commands())
      runner.SetCommand(1, c.robot_id, c.command);
  }

  void TickTheirs(double t) {
    if (options.opponent == OpponentKind::kPbs) {
      TheirInput(t);
      ApplyTheirs(TimedTick(1, theirs_in));
      return;
    }
    yardstick->Command(world.State(), world.config(), 1, referee.playing(), runner);
    for (int id = 1; id <= kRobotsPerTeam; ++id)
      receivers[1][static_cast<std::size_t>(id - 1)] = yardstick->PassReceiver(id);
  }

  void ApplyManualTheirs() {
    for (int id = 1; id <= kRobotsPerTeam; ++id)
      if (const auto& m = manual[1][static_cast<std::size_t>(id - 1)]) runner.SetCommand(1, id, *m);
  }

  bool Tick() {
    if (referee.finished()) return false;
    const auto wall0 = std::chrono::steady_clock::now();
    const double cpu0 = ThreadCpuSeconds();
    const double step_s = world.config().step_s;
    pending.clear();
    for (const RefereeCall& call : manual_calls) referee.Manual(world, call, calls);
    manual_calls.clear();
    for (int k = 0; k < steps_per_tick; ++k) {
      referee.Update(world, calls);
      if (referee.finished()) break;
      runner.Advance(step_s, &pending);
      CountStep(step_s);
    }
    if (options.cameras) options.cameras->Publish(world, eyes);
    const double t = world.State().time_s;
    DeliverRefbox(t);
    if (!referee.finished()) {
      if (team_thread) {
        // Team 1's strategy reads only its own input and state: it ticks beside team 0's.
        TheirInput(t);
        const Decision* theirs = nullptr;
        team_thread->Start([this, &theirs] { theirs = &TimedTick(1, theirs_in); });
        try {
          TickOurs(t);
        } catch (...) {
          team_thread->Wait();
          throw;
        }
        team_thread->Wait();
        ApplyTheirs(*theirs);
      } else {
        TickOurs(t);
        TickTheirs(t);
      }
      ApplyManualTheirs();
    }
    stats.sim_s = t;
    stats.wall_s += Seconds(wall0, std::chrono::steady_clock::now());
    stats.ticks = tick_us[0].size() + tick_us[1].size();
    cpu_s += ThreadCpuSeconds() - cpu0;
    stats.cpu_s = cpu_s + (team_thread ? team_thread->cpu_s() : 0);
    if (referee.finished()) Finish();
    return !referee.finished();
  }

  void Finish() {
    for (int t = 0; t < kTeams; ++t)
      stats.teams[static_cast<std::size_t>(t)].goals = referee.score()[static_cast<std::size_t>(t)];
    stats.throw_ins = referee.throw_ins();
    stats.corners = referee.corners();
    stats.goal_kicks = referee.goal_kicks();
    stats.drop_balls = referee.drop_balls();
    std::uint64_t drops = 0;
    for (const auto& s : link.AllStats()) drops += s.drops_total();
    for (const auto& side : sides)
      for (std::uint64_t n : side->drops()) drops += n;
    stats.link_drops = drops;
    std::vector<float> all = tick_us[0];
    all.insert(all.end(), tick_us[1].begin(), tick_us[1].end());
    if (!all.empty()) {
      double sum = 0;
      for (float v : all) sum += v;
      stats.tick_mean_us = sum / static_cast<double>(all.size());
      stats.tick_max_us = *std::max_element(all.begin(), all.end());
      stats.tick_p99_us = Percentile(all, 0.99);
    }
    stats.tick_max_cpu_us = std::max(tick_max_cpu_us[0], tick_max_cpu_us[1]);
  }

  MatchOptions options;
  std::array<std::unique_ptr<Strategy>, kTeams> strategies;
  SimWorld world;
  Perception eyes;
  SimRobotRunner runner;
  Referee referee;
  link::NetworkConfig net_config;
  link::MemoryNetwork network;
  link::ManualClock clock;
  link::RobotLink link;
  std::vector<std::unique_ptr<link::RobotSide>> sides;
  std::array<refbox::Framer, kTeams> framers;
  std::array<refbox::Parser, kTeams> parsers;
  std::array<std::vector<RefboxInput>, kTeams> refbox_in;
  std::array<std::array<int, kRobotsPerTeam>, kTeams> receivers{};
  std::vector<RefereeCall> calls;
  std::vector<RefereeCall> manual_calls;  // from SendRefbox, taken at the next tick
  std::array<std::array<std::optional<sdk::SkillCommand>, kRobotsPerTeam>, kTeams> manual{};
  std::vector<RobotReport> last_reports;
  std::vector<std::string> messages;
  std::vector<SimReport> pending;
  std::vector<RobotCommand> commands;
  std::array<std::vector<float>, kTeams> tick_us;
  std::array<double, kTeams> tick_max_cpu_us{};
  TickInput theirs_in;
  std::unique_ptr<TeamThread> team_thread;  // with options.team_threads in self-play
  double cpu_s = 0;                         // the caller's thread, over the ticks so far
  PendingPass pass;
  PendingPass kick;  // any kick in flight, for interceptions (receiver unused)
  int goals_seen = 0;
  int last_played = -1;  // the team that last held or kicked the ball in this stretch of play
  std::unique_ptr<OpponentTeam> yardstick;  // team 1 when it is not a PBS
  MatchStats stats;
  int steps_per_tick = 8;
};

Match::Match(const MatchOptions& options, PluginHost& ours, PluginHost& theirs)
    : impl_(std::make_unique<Impl>(options, ours, theirs)) {}
Match::~Match() = default;
bool Match::Tick() {
  return impl_->Tick();
}
void Match::Run() {
  while (impl_->Tick()) {
  }
}
bool Match::finished() const {
  return impl_->referee.finished();
}
const SimState& Match::state() const {
  return impl_->world.State();
}
const MatchStats& Match::stats() const {
  return impl_->stats;
}
const Referee& Match::referee() const {
  return impl_->referee;
}
const Decision* Match::decision(int team) const {
  const auto& s = impl_->strategies[static_cast<std::size_t>(team)];
  return s && impl_->stats.ticks > 0 ? &s->last() : nullptr;
}
const MatchOptions& Match::options() const {
  return impl_->options;
}

Strategy* Match::strategy(int team) {
  if (team < 0 || team >= kTeams) return nullptr;
  return impl_->strategies[static_cast<std::size_t>(team)].get();
}
link::RobotLink& Match::link() {
  return impl_->link;
}
const std::vector<RobotReport>& Match::reports() const {
  return impl_->last_reports;
}
void Match::SendRefbox(sdk::RefboxCommand command, int team) {
  impl_->manual_calls.push_back({impl_->world.State().time_s, command, team < 0 ? -1 : team});
}
void Match::SetManualCommand(int team, int id, std::optional<sdk::SkillCommand> command) {
  if (team < 0 || team >= kTeams || id < 1 || id > kRobotsPerTeam)
    throw Error("match: no robot " + std::to_string(id) + " in team " + std::to_string(team));
  impl_->manual[static_cast<std::size_t>(team)][static_cast<std::size_t>(id - 1)] = command;
}
const sdk::SkillCommand& Match::command(int team, int id) const {
  return impl_->runner.command(team, id);
}

std::string TeamName(const MatchOptions& o, int team) {
  const std::string& name = o.names[static_cast<std::size_t>(team)];
  if (!name.empty()) return name;
  return team == 0 ? "pbs" : ToString(o.opponent);
}

Json MatchStatsToJson(const MatchStats& s, const MatchOptions& o) {
  Json teams = Json::array();
  for (int t = 0; t < kTeams; ++t) {
    const TeamStats& ts = s.teams[static_cast<std::size_t>(t)];
    teams.push_back({{"team", t},
                     {"player", t == 0 ? "pbs" : ToString(o.opponent)},
                     {"name", TeamName(o, t)},
                     {"goals", ts.goals},
                     {"possession_pct", s.possession_pct(t)},
                     {"possession_s", ts.possession_s},
                     {"kicks", ts.kicks},
                     {"shots", ts.shots},
                     {"passes_tried", ts.passes_tried},
                     {"passes_completed", ts.passes_completed},
                     {"interceptions", ts.interceptions},
                     {"own_goals", ts.own_goals}});
  }
  Json phases = Json::object(), leaves = Json::object();
  for (const auto& [k, v] : s.phase_s) phases[k] = v;
  for (const auto& [k, v] : s.leaf_s) leaves[k] = v;
  return {{"seed", o.seed},
          {"codec", o.codec},
          {"opponent", ToString(o.opponent)},
          {"duration_s", o.duration_s},
          {"score", {s.teams[0].goals, s.teams[1].goals}},
          {"teams", teams},
          {"sim_s", s.sim_s},
          {"in_play_s", s.in_play_s},
          {"wall_s", s.wall_s},
          {"real_time_factor", s.real_time_factor()},
          {"cpu_s", s.cpu_s},
          {"cpu_real_time_factor", s.cpu_real_time_factor()},
          {"team_threads", TeamsOnTwoThreads(o)},
          {"ticks", s.ticks},
          {"tick_mean_us", s.tick_mean_us},
          {"tick_p99_us", s.tick_p99_us},
          {"tick_max_us", s.tick_max_us},
          {"tick_max_cpu_us", s.tick_max_cpu_us},
          {"phase_s", phases},
          {"game_leaf_s", leaves},
          {"restarts",
           {{"throw_ins", s.throw_ins},
            {"corners", s.corners},
            {"goal_kicks", s.goal_kicks},
            {"drop_balls", s.drop_balls}}},
          {"refbox_messages", s.refbox_messages},
          {"refbox_rejected", s.refbox_rejected},
          {"reports_delivered", s.reports_delivered},
          {"commands_delivered", s.commands_delivered},
          {"link_drops", s.link_drops}};
}

std::string FormatMatchStats(const MatchStats& s, const MatchOptions& o) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1);
  const std::string ours = TeamName(o, 0), theirs = TeamName(o, 1);
  out << ours << " " << s.teams[0].goals << " : " << s.teams[1].goals << " " << theirs
      << "   (seed " << o.seed << ", " << s.sim_s << " s simulated, codec " << o.codec << ")\n";
  // The columns are as wide as the names (at least the figures' 6 and 8).
  const int w0 = std::max<int>(6, static_cast<int>(ours.size()));
  const int w1 = std::max<int>(8, static_cast<int>(theirs.size()) + 2);
  out << "  " << std::setw(18) << "" << std::right << std::setw(w0) << ours << std::setw(w1)
      << theirs << "\n";
  auto row = [&](const char* name, auto f) {
    out << "  " << std::left << std::setw(18) << name << std::right << std::setw(w0) << f(0)
        << std::setw(w1) << f(1) << "\n";
  };
  row("possession %", [&](int t) { return s.possession_pct(t); });
  row("shots", [&](int t) { return s.teams[static_cast<std::size_t>(t)].shots; });
  row("passes tried", [&](int t) { return s.teams[static_cast<std::size_t>(t)].passes_tried; });
  row("passes completed",
      [&](int t) { return s.teams[static_cast<std::size_t>(t)].passes_completed; });
  row("kicks", [&](int t) { return s.teams[static_cast<std::size_t>(t)].kicks; });
  row("interceptions", [&](int t) { return s.teams[static_cast<std::size_t>(t)].interceptions; });
  row("own goals", [&](int t) { return s.teams[static_cast<std::size_t>(t)].own_goals; });
  out << "  restarts: " << s.throw_ins << " throw-ins, " << s.corners << " corners, "
      << s.goal_kicks << " goal kicks, " << s.drop_balls << " dropped balls; in play "
      << s.in_play_s << " s\n";
  out << "  " << ours << " time per game phase:";
  for (const auto& [k, v] : s.phase_s) out << " " << k << " " << v << " s;";
  out << "\n  " << ours << " time per game-tree leaf:";
  for (const auto& [k, v] : s.leaf_s) out << " " << k << " " << v << " s;";
  out << "\n  strategy tick: mean " << s.tick_mean_us << " us, p99 " << s.tick_p99_us << " us ("
      << s.ticks << " ticks)\n";
  out << "  real-time factor " << s.real_time_factor() << "x (" << s.wall_s << " s wall, "
      << s.cpu_s << " s CPU" << (TeamsOnTwoThreads(o) ? ", the teams on two threads" : "") << ")\n";
  return out.str();
}

}  // namespace pbs::sim
