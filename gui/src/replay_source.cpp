// The replay source: the log's ticks in memory (ForEachTickInput), the strategy re-run on them
// through StationRerun, the recorded decision records shown as they were.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pbs/core/error.h"
#include "pbs/core/link/network_config.h"
#include "pbs/core/refbox/protocol.h"
#include "pbs/core/station.h"
#include "pbs/core/station_rerun.h"
#include "pbs/core/strategy.h"
#include "pbs/core/tree_edit.h"
#include "pbs/core/trees.h"
#include "pbs/core/world_json.h"
#include "pbs/gui/replay.h"
#include "pbs/sim/match.h"
#include "source_util.h"

namespace pbs::gui {
namespace {

using SteadyClock = std::chrono::steady_clock;

double MsSince(SteadyClock::time_point a) {
  return std::chrono::duration<double, std::milli>(SteadyClock::now() - a).count();
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void AddNote(std::string& notes, const std::string& note) {
  notes += (notes.empty() ? "" : "; ") + note;
}

/// The log's score at a decision record (world.refbox), or {-1, -1} when it has none.
std::array<int, 2> ScoreOf(const Json& d) {
  if (!d.is_object()) return {-1, -1};
  const auto w = d.find("world");
  if (w == d.end() || !w->is_object()) return {-1, -1};
  const auto r = w->find("refbox");
  if (r == w->end() || !r->is_object()) return {-1, -1};
  const auto ours = r->find("score_ours"), theirs = r->find("score_theirs");
  if (ours == r->end() || theirs == r->end() || !ours->is_number_integer() ||
      !theirs->is_number_integer())
    return {-1, -1};
  return {ours->get<int>(), theirs->get<int>()};
}

/// The strategy config of the re-run: the option's, else the one the header names (with a note
/// when it changed or is gone since), else the default one.
StrategyConfig ConfigFor(const ReplaySourceOptions& o, const LogHeader& h, std::string& note) {
  if (!o.config_path.empty()) return LoadStrategyConfigOrDefault(o.config_path);
  const std::string& recorded = h.strategy_config_path;
  if (recorded.empty()) return LoadStrategyConfigOrDefault("");
  if (!std::filesystem::exists(recorded)) {
    AddNote(note, "the log's strategy config " + recorded +
                      " is gone: the strategy re-runs with the default config");
    return LoadStrategyConfigOrDefault("");
  }
  if (ReadText(recorded) != h.strategy_config_text)
    AddNote(note,
            recorded + " changed since the log was recorded: the re-run uses it as it is now");
  return LoadStrategyConfigOrDefault(recorded);  // layered, as it was when recorded
}

}  // namespace

const char* ToString(ReplayEvent::Kind kind) {
  switch (kind) {
    case ReplayEvent::Kind::kGoal:
      return "goal";
    case ReplayEvent::Kind::kRefbox:
      return "refbox";
    case ReplayEvent::Kind::kRobotLost:
      return "robot-lost";
  }
  return "?";
}

ReplaySource::ReplaySource(const ReplaySourceOptions& o) : path_(o.log_path) {
  LogReader reader(path_);  // "FILE: not a PBS log ..." for anything else
  header_ = reader.header();
  if (header_.network_config_text.empty()) {
    // A match log from before match logs named their network config: the embedded match's link
    // is the only one such a log can come from (a station always wrote its config). Its codec is
    // not recorded; the default one is the likely one.
    header_.network_config_text = link::MatchNetworkJson("native").dump(2);
    AddNote(note_,
            "the log names no network config: its packets are decoded as the embedded match's "
            "(native codec)");
  }
  Index(reader);
  config_ = ConfigFor(o, header_, note_);
  PreparePluginHost(host_, config_);
  strategy_ = std::make_unique<Strategy>(config_, host_);
  Restart();
}

ReplaySource::~ReplaySource() = default;

void ReplaySource::Index(LogReader& reader) {
  const std::string name =
      header_.network_config_path.empty() ? path_ + " (header)" : header_.network_config_path;
  const link::NetworkConfig net =
      link::ParseNetworkConfig(ParseJson(header_.network_config_text, name), name);
  refbox::Parser parser(net.TeamAddresses());
  std::map<int, double> heard;     // robot id -> log time of its last report packet
  std::map<int, bool> lost;        // robot id -> said lost (until it is heard again)
  std::array<int, 2> score{0, 0};  // the last score the records said
  int half = 0;
  std::uint64_t bad = 0;
  const ReplaySummary s = ForEachTickInput(reader, {}, [&](const RecordedTick& t) {
    const auto at = static_cast<std::int64_t>(ticks_.size());
    auto event = [&](ReplayEvent::Kind kind, std::string text) {
      events_.push_back({at, t.time_s, kind, std::move(text)});
    };
    for (const LogRecord& r : t.refbox) {
      if (r.direction != LogDirection::kIn) continue;
      const auto e = parser.Parse(r.payload);
      if (!e || e->command == sdk::RefboxCommand::kIsAlive) continue;
      if (e->command == sdk::RefboxCommand::kFirstHalf) half = 1;
      if (e->command == sdk::RefboxCommand::kSecondHalf) half = 2;
      std::string text = std::string("RefBox ") + pbs::ToString(e->command);
      if (e->team != sdk::TeamSide::kBoth) text += std::string(" ") + pbs::ToString(e->team);
      event(ReplayEvent::Kind::kRefbox, std::move(text));
    }
    for (const LogRecord& r : t.packets)
      if (r.direction == LogDirection::kIn && r.channel == LogChannel::kGame) {
        heard[r.robot_id] = r.time_s;
        lost[r.robot_id] = false;
      }
    for (auto& [id, last_s] : heard)
      if (!lost[id] && t.time_s - last_s > net.timing.timeout_s) {
        lost[id] = true;
        event(ReplayEvent::Kind::kRobotLost, "robot " + std::to_string(id) + " lost");
      }
    Json d;
    if (!TryParseJson(t.recorded_decision, d) || !d.is_object()) ++bad;
    const std::array<int, 2> now = ScoreOf(d);
    if (now[0] >= 0 && now != score) {
      event(ReplayEvent::Kind::kGoal,
            "goal: " + std::to_string(now[0]) + " : " + std::to_string(now[1]));
      score = now;
    }
    half_.push_back(half);
    ticks_.push_back(t);
  });
  if (ticks_.empty())
    throw Error(path_ + ": the log holds no decision records, so there is nothing to replay" +
                (s.tail_problem.empty() ? std::string(" (no strategy tick was recorded)")
                                        : " (it ends early: " + s.tail_problem + ")"));
  if (!s.tail_problem.empty())
    AddNote(note_, "the log ends early (" + s.tail_problem +
                       "): " + std::to_string(s.ignored_bytes) + " bytes ignored");
  if (!s.skipped_summary.empty()) AddNote(note_, "the log is damaged: " + s.skipped_summary);
  if (bad > 0) AddNote(note_, std::to_string(bad) + " decision records are not JSON (shown empty)");
  if (ticks_.size() >= 2) {
    std::vector<double> dt;
    for (std::size_t i = 1; i < ticks_.size(); ++i)
      dt.push_back(ticks_[i].time_s - ticks_[i - 1].time_s);
    std::nth_element(dt.begin(), dt.begin() + static_cast<std::ptrdiff_t>(dt.size() / 2), dt.end());
    const double median = dt[dt.size() / 2];
    if (median > 1e-4 && median < 1) period_s_ = median;
  }
}

double ReplaySource::TimeOf(std::int64_t i) const {
  i = std::clamp<std::int64_t>(i, 0, tick_count() - 1);
  return ticks_[static_cast<std::size_t>(i)].time_s;
}

std::int64_t ReplaySource::TickAt(double time_s) const {
  const auto it = std::upper_bound(ticks_.begin(), ticks_.end(), time_s,
                                   [](double t, const RecordedTick& k) { return t < k.time_s; });
  return std::max<std::int64_t>(0, static_cast<std::int64_t>(it - ticks_.begin()) - 1);
}

std::int64_t ReplaySource::NextEvent(std::int64_t from) const {
  for (const ReplayEvent& e : events_)
    if (e.tick > from) return e.tick;
  return -1;
}

std::int64_t ReplaySource::PreviousEvent(std::int64_t from) const {
  for (auto it = events_.rbegin(); it != events_.rend(); ++it)
    if (it->tick < from) return it->tick;
  return -1;
}

const std::string& ReplaySource::recorded_decision() const {
  static const std::string kNone;
  return position_ < 0 ? kNone : ticks_[static_cast<std::size_t>(position_)].recorded_decision;
}

void ReplaySource::Restart() {
  rerun_.reset();
  reports_.clear();
  fresh_.clear();
  position_ = -1;
  rerun_ = std::make_unique<StationRerun>(header_, *strategy_);  // resets the strategy
}

void ReplaySource::RunTo(std::int64_t tick) {
  while (position_ < tick) {
    const RecordedTick& t = ticks_[static_cast<std::size_t>(position_ + 1)];
    fresh_ = rerun_->Tick(t);
    for (const RobotReport& r : rerun_->reports()) reports_[r.robot_id] = r;
    ++position_;
  }
}

void ReplaySource::Seek(std::int64_t tick) {
  const auto a = SteadyClock::now();
  tick = std::clamp<std::int64_t>(tick, 0, tick_count() - 1);
  const std::int64_t from = tick < position_ ? -1 : position_;
  if (tick < position_) Restart();
  RunTo(tick);
  last_seek_ticks_ = tick - from;
  last_seek_ms_ = MsSince(a);
}

void ReplaySource::SetRerun(bool on) {
  rerun_on_ = on;
  if (!on) return;
  const auto a = SteadyClock::now();
  const std::string reload = CheckTreeFiles(*strategy_, editor_.get());
  if (!reload.empty()) AddNote(note_, reload);
  rerun_weights_ = editor_ ? editor_->Text() : "";
  const std::int64_t to = position_;
  Restart();
  RunTo(to);
  last_seek_ticks_ = to + 1;
  last_seek_ms_ = MsSince(a);
}

bool ReplaySource::Step() {
  if (position_ + 1 >= tick_count()) return false;
  const auto a = SteadyClock::now();
  RunTo(position_ + 1);
  step_us_ = MsSince(a) * 1000;
  return true;
}

void ReplaySource::Fill(Frame& f, const ViewRequest& view) {
  f.source = "replay";
  f.vision_note = "a replay has no cameras (a log records no pictures)";
  f.field = config_.field;
  f.refbox_state = "replay";
  ReplayPosition& p = f.replay.emplace();
  p.tick = position_;
  p.tick_count = tick_count();
  p.start_s = ticks_.front().time_s;
  p.end_s = ticks_.back().time_s;
  p.note = note_;
  p.log_path = path_;
  p.rerun = rerun_on_;
  p.rerun_stale = rerun_on_ && editor_ && editor_->Text() != rerun_weights_;
  f.loop_us = step_us_;
  if (position_ < 0) return;
  const RecordedTick& t = ticks_[static_cast<std::size_t>(position_)];
  f.time_s = t.time_s;
  f.game_time_s = t.time_s - ticks_.front().time_s;
  if (!TryParseJson(t.recorded_decision, f.decision)) f.decision = nullptr;
  if (f.decision.is_object()) {
    const Json* total = nullptr;
    if (auto tm = f.decision.find("timing_us"); tm != f.decision.end() && tm->is_object())
      if (auto tt = tm->find("total"); tt != tm->end() && tt->is_number()) total = &*tt;
    if (total) f.tick_us = total->get<double>();
  }
  if (rerun_on_) {
    if (!TryParseJson(fresh_, f.rerun_decision)) f.rerun_decision = nullptr;
  }
  for (const auto& [id, r] : reports_) f.reports.push_back(r);
  f.link = rerun_->link().AllStats();
  f.refbox_last_command = LastRefboxCommand(f.decision);
  const std::array<int, 2> score = ScoreOf(f.decision);
  if (score[0] >= 0) f.score = score;
  f.half = half_[static_cast<std::size_t>(position_)];
  f.real_time_factor = 0;
  f.tree_reload_error = "";
  f.finished = position_ + 1 >= tick_count();
  // The map of the moment from the re-run, and the weights to tune for the next re-run.
  if (view.want_map) FillHeatMap(f, view, f.decision.is_object(), *strategy_, *this);
}

TreeWeightEditor* ReplaySource::weights() {
  if (!editor_) editor_ = std::make_unique<TreeWeightEditor>(strategy_->player_tree());
  return editor_.get();
}

std::string ReplaySource::SendRefbox(sdk::RefboxCommand, int) {
  return "a replay plays the recorded RefBox commands: it cannot send any";
}

std::string ReplaySource::SetManualCommand(int, int, std::optional<sdk::SkillCommand>) {
  return "a replay cannot drive robots: it shows what they did";
}

}  // namespace pbs::gui
