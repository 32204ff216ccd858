// `pbs log analyse`: reads each decision record of a log into a compact tick, then finds the
// holds (runs of ticks with one owner), how each of ours ended, the possessions they make up,
// passes, clearances, goals, loose balls and flickering decisions.
#include "pbs/core/log_analysis.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "pbs/core/error.h"
#include "pbs/core/png.h"
#include "pbs/core/world_json.h"
#include "pbs/sdk/skill.h"

namespace pbs {
namespace {

constexpr int kNobody = 0;
constexpr int kOpponent = -1;

struct TickRobot {
  int id = 0;
  bool keeper = false;
  int skill = -1;
  std::string skill_name;  ///< as the decision record names it ("" when it does not)
  std::array<double, 7> args{};
  sdk::Vec2 position;
};

struct Tick {
  double t = 0;
  bool playing = false;
  int score_ours = 0, score_theirs = 0;
  bool ball_known = false;
  sdk::Vec2 ball, ball_velocity;
  int owner = kNobody;  ///< our robot's id, kOpponent or kNobody
  std::string leaf;
  std::vector<TickRobot> robots;

  const TickRobot* Robot(int id) const {
    for (const auto& r : robots)
      if (r.id == id) return &r;
    return nullptr;
  }
};

double Num(const Json& j, const char* key, double fallback = 0) {
  auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : fallback;
}

bool ParseTick(const std::string& text, Tick& tick) {
  const Json d = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (!d.is_object() || !d.contains("world") || !d["world"].is_object()) return false;
  const Json& w = d["world"];
  tick.t = Num(d, "time", Num(w, "time"));
  tick.playing = d.value("phase", std::string()) == "playing";
  if (const auto rb = w.find("refbox"); rb != w.end() && rb->is_object()) {
    tick.score_ours = static_cast<int>(Num(*rb, "score_ours"));
    tick.score_theirs = static_cast<int>(Num(*rb, "score_theirs"));
  }
  if (const auto b = w.find("ball"); b != w.end() && b->is_object()) {
    tick.ball = {Num(*b, "x"), Num(*b, "y")};
    tick.ball_velocity = {Num(*b, "vx"), Num(*b, "vy")};
    tick.ball_known = b->value("known", true);
    const auto o = b->find("owner");
    if (o != b->end() && o->is_number_integer())
      tick.owner = o->get<int>();
    else if (o != b->end() && o->is_string())
      tick.owner = kOpponent;
  }
  if (const auto g = d.find("game_tree"); g != d.end() && g->is_object())
    tick.leaf = g->value("leaf", std::string());
  if (const auto team = w.find("team"); team != w.end() && team->is_array())
    for (const Json& r : *team) {
      if (!r.is_object()) continue;
      TickRobot tr;
      tr.id = static_cast<int>(Num(r, "id"));
      tr.keeper = r.value("goalkeeper", false);
      tr.position = {Num(r, "x"), Num(r, "y")};
      tick.robots.push_back(tr);
    }
  if (const auto rs = d.find("robots"); rs != d.end() && rs->is_array())
    for (const Json& r : *rs) {
      if (!r.is_object()) continue;
      const int id = static_cast<int>(Num(r, "id"));
      for (auto& tr : tick.robots) {
        if (tr.id != id) continue;
        tr.skill = static_cast<int>(Num(r, "skill_id", -1));
        if (const auto n = r.find("skill"); n != r.end() && n->is_string())
          tr.skill_name = n->get<std::string>();
        if (const auto a = r.find("args"); a != r.end() && a->is_array())
          for (std::size_t i = 0; i < a->size() && i < tr.args.size(); ++i)
            if ((*a)[i].is_number()) tr.args[i] = (*a)[i].get<double>();
      }
    }
  return true;
}

/// A run of playing ticks with one owner.
struct Hold {
  int owner = kNobody;  ///< our id or kOpponent
  std::size_t first = 0, last = 0;
};

/// How a hold of ours ended.
enum class EndKind { kStoppage, kPass, kShot, kClearance, kTackled, kLetGo };

struct HoldEnd {
  EndKind kind = EndKind::kStoppage;
  int receiver = 0;  ///< kPass
  bool keeper = false;
  int next = kNobody;         ///< the next hold's owner before a stoppage (kNobody: none)
  std::size_t next_hold = 0;  ///< its index when next != kNobody
};

std::string Third(double x, const sdk::Field& f) {
  const double third = f.length_m / 6;
  return x < -third ? "our third" : x > third ? "their third" : "midfield";
}

sdk::Field FieldOf(const LogHeader& header) {
  sdk::Field f;
  if (header.strategy_config_text.empty()) return f;
  const Json c = Json::parse(header.strategy_config_text, nullptr, false);
  if (!c.is_object() || !c.contains("field")) return f;
  try {
    return FieldFromJson(JsonObject(c["field"], header.strategy_config_path, "/field"));
  } catch (const Error&) {
    return f;
  }
}

class Analyser {
 public:
  Analyser(const std::vector<Tick>& ticks, const sdk::Field& field, const LogAnalysisOptions& o,
           const std::string& log, LogAnalysis& out)
      : ticks_(ticks), field_(field), options_(o), log_(log), out_(out) {}

  void Run() {
    if (ticks_.empty()) return;
    out_.ticks += ticks_.size();
    out_.duration_s += ticks_.back().t - ticks_.front().t;
    TimeAndFlicker();
    FindHolds();
    for (std::size_t h = 0; h < holds_.size(); ++h) ends_.push_back(EndOf(h));
    PassesShotsClearances();
    Possessions();
    Goals();
  }

 private:
  double Dt(std::size_t k) const {
    return k + 1 < ticks_.size() ? std::clamp(ticks_[k + 1].t - ticks_[k].t, 0.0, 1.0) : 0.0;
  }
  bool ScoreChanged(std::size_t k) const {
    return k > 0 && (ticks_[k].score_ours != ticks_[k - 1].score_ours ||
                     ticks_[k].score_theirs != ticks_[k - 1].score_theirs);
  }

  void TimeAndFlicker() {
    std::map<int, std::vector<std::pair<double, int>>> skills;  // field robot -> (t, skill)
    for (std::size_t k = 0; k < ticks_.size(); ++k) {
      const Tick& tk = ticks_[k];
      if (!tk.playing) continue;
      const double dt = Dt(k);
      out_.in_play_s += dt;
      if (tk.ball_known && tk.owner == kNobody) {
        out_.loose_s += dt;
        bool contested = false;
        for (const auto& r : tk.robots)
          contested |= r.skill == sdk::kSkillAttack || r.skill == sdk::kSkillReceive;
        if (!contested) out_.loose_uncontested_s += dt;
      }
      if (k > 0 && ticks_[k - 1].playing && tk.leaf != ticks_[k - 1].leaf) {
        ++out_.leaf_changes;
        if (k + 1 < ticks_.size() && ticks_[k + 1].playing &&
            ticks_[k + 1].leaf == ticks_[k - 1].leaf) {
          ++out_.leaf_flips;
          const std::string& a = std::min(tk.leaf, ticks_[k - 1].leaf);
          const std::string& b = std::max(tk.leaf, ticks_[k - 1].leaf);
          ++out_.leaf_flip_pairs[a + " <-> " + b];
        }
      }
      for (const auto& r : tk.robots)
        if (!r.keeper) skills[r.id].push_back({tk.t, r.skill});
    }
    for (const auto& [id, seq] : skills) {
      (void)id;
      for (std::size_t k = 1; k < seq.size(); ++k) {
        if (seq[k].second == seq[k - 1].second) continue;
        for (std::size_t j = k + 1; j < seq.size(); ++j) {
          if (seq[j].first - seq[k].first > options_.flip_window_s + 1e-6) break;
          if (seq[j].second == seq[k - 1].second) {
            ++out_.skill_flips;
            break;
          }
        }
      }
    }
  }

  void FindHolds() {
    for (std::size_t k = 0; k < ticks_.size(); ++k) {
      const Tick& tk = ticks_[k];
      const bool holding = tk.playing && tk.owner != kNobody;
      if (holding && !holds_.empty() && holds_.back().owner == tk.owner &&
          holds_.back().last + 1 == k && !ScoreChanged(k)) {
        holds_.back().last = k;
        continue;
      }
      if (holding) holds_.push_back({tk.owner, k, k});
    }
  }

  /// True when play stopped (or the score changed) in (from, to].
  bool StoppedBetween(std::size_t from, std::size_t to) const {
    for (std::size_t k = from + 1; k <= to && k < ticks_.size(); ++k)
      if (!ticks_[k].playing || ScoreChanged(k)) return true;
    return false;
  }
  std::size_t StopAfter(std::size_t from) const {
    std::size_t k = from + 1;
    while (k < ticks_.size() && ticks_[k].playing && !ScoreChanged(k)) ++k;
    return k;
  }

  HoldEnd EndOf(std::size_t h) const {
    const Hold& hold = holds_[h];
    HoldEnd e;
    const std::size_t stop = StopAfter(hold.last);
    if (h + 1 < holds_.size() && holds_[h + 1].first < stop) {
      e.next = holds_[h + 1].owner;
      e.next_hold = h + 1;
    }
    if (hold.owner == kOpponent) {
      e.kind = BallLeftFast(hold.last, stop) ? EndKind::kShot : EndKind::kLetGo;
      if (e.next == kNobody && stop == hold.last + 1) e.kind = EndKind::kStoppage;
      return e;
    }
    const Tick& last = ticks_[hold.last];
    const TickRobot* r = last.Robot(hold.owner);
    e.keeper = r && r->keeper;
    if (!BallLeftFast(hold.last, stop)) {
      if (stop == hold.last + 1 && e.next == kNobody)
        e.kind = EndKind::kStoppage;
      else
        e.kind = e.next == kOpponent ? EndKind::kTackled : EndKind::kLetGo;
      return e;
    }
    if (r && r->skill == sdk::kSkillKick && r->args[2] == 0) {
      e.kind = EndKind::kPass;
      const sdk::Vec2 target{r->args[0], r->args[1]};
      double best = 1e9;
      for (const auto& o : last.robots)
        if (o.id != r->id && sdk::Distance(o.position, target) < best) {
          best = sdk::Distance(o.position, target);
          e.receiver = o.id;
        }
    } else if (e.keeper) {
      e.kind = EndKind::kClearance;
    } else {
      e.kind = EndKind::kShot;
    }
    return e;
  }

  bool BallLeftFast(std::size_t last, std::size_t stop) const {
    const double t0 = ticks_[last].t;
    for (std::size_t k = last + 1; k < ticks_.size() && k <= stop; ++k) {
      if (ticks_[k].t - t0 > options_.kick_window_s + 1e-6) break;
      if (ticks_[k].ball_velocity.Norm() >= options_.kick_speed_m_s) return true;
    }
    return false;
  }

  bool IsKeeper(int id, std::size_t k) const {
    const TickRobot* r = ticks_[k].Robot(id);
    return r && r->keeper;
  }

  void PassesShotsClearances() {
    for (std::size_t h = 0; h < holds_.size(); ++h) {
      const Hold& hold = holds_[h];
      if (hold.owner == kOpponent) continue;
      const HoldEnd& e = ends_[h];
      if (!e.keeper) {
        ++out_.holds;
        int kick_starts = 0;
        for (std::size_t k = hold.first; k <= hold.last; ++k) {
          const TickRobot* r = ticks_[k].Robot(hold.owner);
          const TickRobot* before = k > hold.first ? ticks_[k - 1].Robot(hold.owner) : nullptr;
          if (r && r->skill == sdk::kSkillKick && (!before || before->skill != sdk::kSkillKick))
            ++kick_starts;
        }
        if (kick_starts >= 2) ++out_.holds_kick_restarted;
      }
      if (e.kind == EndKind::kPass) {
        PassOutcomes& p = out_.passes_by_receiver[e.receiver];
        ++p.tried;
        if (IsKeeper(e.receiver, hold.last)) ++out_.passes_to_keeper;
        if (e.next == e.receiver)
          ++p.completed;
        else if (e.next == kOpponent)
          ++p.intercepted;
        else if (e.next == kNobody)
          ++p.no_holder;
        else
          ++p.other_teammate;
      } else if (e.kind == EndKind::kShot) {
        ++out_.shots;
      } else if (e.kind == EndKind::kClearance) {
        ++out_.clearances;
        ++out_.clearance_next[e.next == kNobody     ? "nobody"
                              : e.next == kOpponent ? "opponent"
                                                    : "ours"];
      }
    }
  }

  /// Why our hold `h` lost the ball to the opponent.
  std::string LossCause(std::size_t h) const {
    const HoldEnd& e = ends_[h];
    const Hold& hold = holds_[h];
    const Tick& last = ticks_[hold.last];
    switch (e.kind) {
      case EndKind::kClearance:
        return "keeper clearance";
      case EndKind::kPass:
        return IsKeeper(e.receiver, hold.last) ? "back pass to keeper" : "pass intercepted";
      case EndKind::kShot:
        return "shot";
      case EndKind::kTackled: {
        const TickRobot* r = last.Robot(hold.owner);
        return std::string(e.keeper ? "keeper tackled" : "tackled") + " in " +
               Third(last.ball.x, field_) + " (" +
               (r && !r->skill_name.empty() ? r->skill_name : "?") + ")";
      }
      case EndKind::kLetGo:
        return "loose ball";
      case EndKind::kStoppage:
        break;
    }
    return "stoppage";
  }

  /// How the possession that begins with hold `h` (of either team) was won.
  std::string WonHow(std::size_t h) const {
    if (h == 0 || StoppedBetween(holds_[h - 1].last, holds_[h].first)) return "restart";
    const HoldEnd& prev = ends_[h - 1];
    const int prev_owner = holds_[h - 1].owner;
    const bool other_team = (prev_owner == kOpponent) != (holds_[h].owner == kOpponent);
    if (!other_team) return "own";
    switch (prev.kind) {
      case EndKind::kTackled:
        return "tackle";
      case EndKind::kShot:
      case EndKind::kPass:
      case EndKind::kClearance:
        return prev_owner == kOpponent && prev.kind == EndKind::kShot ? "interception or save"
                                                                      : "interception";
      default:
        return "loose ball";
    }
  }

  void Possessions() {
    std::size_t h = 0;
    while (h < holds_.size()) {
      const bool ours = holds_[h].owner != kOpponent;
      PossessionFigures& p = ours ? out_.ours : out_.theirs;
      ++p.count;
      std::size_t j = h;
      for (;;) {
        p.held_s += ticks_[holds_[j].last].t - ticks_[holds_[j].first].t + Dt(holds_[j].last);
        const HoldEnd& e = ends_[j];
        const bool continues =
            e.next != kNobody && ((e.next != kOpponent) == ours) && e.next_hold == j + 1;
        if (!continues) break;
        ++j;
      }
      const HoldEnd& e = ends_[j];
      std::string cause;
      if (e.next == kNobody) {
        const std::size_t stop = StopAfter(holds_[j].last);
        cause = stop < ticks_.size() && ScoreChanged(stop) ? "goal" : "stoppage";
      } else {
        cause = ours ? LossCause(j) : "won by us: " + WonHow(j + 1);
      }
      ++p.ended[cause];
      h = j + 1;
    }
  }

  void Goals() {
    for (std::size_t k = 1; k < ticks_.size(); ++k) {
      const int dof = ticks_[k].score_ours - ticks_[k - 1].score_ours;
      const int dag = ticks_[k].score_theirs - ticks_[k - 1].score_theirs;
      for (int i = 0; i < dof; ++i) Goal(k, true);
      for (int i = 0; i < dag; ++i) Goal(k, false);
    }
  }

  void Goal(std::size_t k, bool scored) {
    (scored ? out_.goals_for : out_.goals_against)++;
    GoalRecord g;
    g.log = log_;
    g.time_s = ticks_[k].t;
    g.scored = scored;
    const sdk::Vec2 goal = scored ? field_.their_goal() : field_.our_goal();
    // The last hold before the goal, with no stoppage between it and the goal.
    std::size_t h = holds_.size();
    while (h > 0 && holds_[h - 1].last >= k) --h;
    const bool live = h > 0 && !StoppedBetween(holds_[h - 1].last, k - 1);
    if (!live) {
      g.how = "no hold since the restart";
      g.origin = ticks_[k - 1].ball;
      g.distance_m = sdk::Distance(g.origin, goal);
      g.since_s = -1;
      out_.goals.push_back(g);
      return;
    }
    const std::size_t last = h - 1;
    g.origin = ticks_[holds_[last].last].ball;
    g.distance_m = sdk::Distance(g.origin, goal);
    const bool last_ours = holds_[last].owner != kOpponent;
    if (scored) {
      // The scoring possession: our holds back to the last opponent hold or stoppage.
      std::size_t first = last;
      while (first > 0 && holds_[first - 1].owner != kOpponent &&
             !StoppedBetween(holds_[first - 1].last, holds_[first].first))
        --first;
      g.since_s = ticks_[k].t - ticks_[holds_[first].first].t;
      g.how = last_ours ? WonHow(first) : "their touch last";
    } else {
      std::size_t ours = last + 1;  // our last hold before the goal, in the same live play
      for (std::size_t j = last + 1; j-- > 0;) {
        if (holds_[j].owner != kOpponent) {
          ours = j;
          break;
        }
        if (j > 0 && StoppedBetween(holds_[j - 1].last, holds_[j].first)) break;
      }
      if (ours > last) {
        g.how = "their restart";
        g.since_s = -1;
      } else {
        g.since_s = ticks_[k].t - ticks_[holds_[ours].last].t;
        g.last_touch_ours = ours == last;
        g.how = (g.last_touch_ours ? "own goal? " : "") + LossCause(ours);
      }
    }
    out_.goals.push_back(g);
  }

  const std::vector<Tick>& ticks_;
  const sdk::Field& field_;
  const LogAnalysisOptions& options_;
  std::string log_;
  LogAnalysis& out_;
  std::vector<Hold> holds_;
  std::vector<HoldEnd> ends_;
};

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

std::map<std::string, int> HowCounts(const LogAnalysis& a, bool scored) {
  std::map<std::string, int> m;
  for (const auto& g : a.goals)
    if (g.scored == scored) ++m[g.how];
  return m;
}

Json CountsJson(const std::map<std::string, int>& m) {
  Json j = Json::object();
  for (const auto& [k, v] : m) j[k] = v;
  return j;
}

}  // namespace

void AnalyseLog(LogReader& reader, const LogAnalysisOptions& options, LogAnalysis& out) {
  std::vector<Tick> ticks;
  int bad = 0;
  for (LogRecord r; reader.Next(&r);) {
    if (r.type != LogRecordType::kDecision) continue;
    Tick t;
    if (ParseTick(r.payload, t))
      ticks.push_back(std::move(t));
    else
      ++bad;
  }
  ++out.logs;
  if (bad > 0)
    out.problems.push_back(reader.path() + ": " + std::to_string(bad) +
                           " decision records are not decision JSON (skipped)");
  if (!reader.tail_problem().empty())
    out.problems.push_back(reader.path() + ": " + reader.tail_problem());
  const sdk::Field field = FieldOf(reader.header());
  Analyser(ticks, field, options, reader.path(), out).Run();
}

Json LogAnalysisToJson(const LogAnalysis& a) {
  Json goals = Json::array();
  std::vector<double> conceded_d, conceded_since;
  for (const auto& g : a.goals) {
    goals.push_back({{"log", g.log},
                     {"time_s", g.time_s},
                     {"scored", g.scored},
                     {"origin", {g.origin.x, g.origin.y}},
                     {"distance_m", g.distance_m},
                     {"since_s", g.since_s},
                     {"how", g.how},
                     {"last_touch_ours", g.last_touch_ours}});
    if (!g.scored) {
      conceded_d.push_back(g.distance_m);
      if (g.since_s >= 0) conceded_since.push_back(g.since_s);
    }
  }
  auto possession = [](const PossessionFigures& p) {
    return Json{{"count", p.count}, {"held_s", p.held_s}, {"ended", CountsJson(p.ended)}};
  };
  Json passes = Json::object();
  for (const auto& [id, p] : a.passes_by_receiver)
    passes[std::to_string(id)] = {{"tried", p.tried},
                                  {"completed", p.completed},
                                  {"other_teammate", p.other_teammate},
                                  {"intercepted", p.intercepted},
                                  {"no_holder", p.no_holder}};
  return {{"logs", a.logs},
          {"problems", a.problems},
          {"ticks", a.ticks},
          {"duration_s", a.duration_s},
          {"in_play_s", a.in_play_s},
          {"goals_for", a.goals_for},
          {"goals_against", a.goals_against},
          {"conceded",
           {{"how", CountsJson(HowCounts(a, false))},
            {"median_distance_m", Median(conceded_d)},
            {"median_since_our_ball_s", Median(conceded_since)}}},
          {"scored", {{"how", CountsJson(HowCounts(a, true))}}},
          {"goals", goals},
          {"possessions", {{"ours", possession(a.ours)}, {"theirs", possession(a.theirs)}}},
          {"passes_by_receiver", passes},
          {"passes_to_keeper", a.passes_to_keeper},
          {"shots", a.shots},
          {"clearances", {{"count", a.clearances}, {"next", CountsJson(a.clearance_next)}}},
          {"loose_s", a.loose_s},
          {"loose_uncontested_s", a.loose_uncontested_s},
          {"oscillation",
           {{"leaf_changes", a.leaf_changes},
            {"leaf_one_tick_flips", a.leaf_flips},
            {"leaf_flip_pairs", CountsJson(a.leaf_flip_pairs)},
            {"skill_flips", a.skill_flips},
            {"holds", a.holds},
            {"holds_kick_restarted", a.holds_kick_restarted}}}};
}

std::string FormatLogAnalysis(const LogAnalysis& a) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1);
  auto pct = [](double part, double whole) { return whole > 0 ? 100 * part / whole : 0.0; };
  auto counts = [&](const char* title, const std::map<std::string, int>& m, int total) {
    out << title << "\n";
    std::vector<std::pair<std::string, int>> v(m.begin(), m.end());
    std::stable_sort(v.begin(), v.end(),
                     [](const auto& x, const auto& y) { return x.second > y.second; });
    for (const auto& [k, n] : v)
      out << "  " << std::left << std::setw(40) << k << std::right << std::setw(6) << n
          << std::setw(7) << pct(n, total) << " %\n";
  };
  out << a.logs << " log(s), " << a.ticks << " ticks, " << a.duration_s << " s, in play "
      << a.in_play_s << " s\n";
  for (const auto& p : a.problems) out << "  note: " << p << "\n";
  out << "goals: " << a.goals_for << " scored, " << a.goals_against << " conceded\n";
  std::vector<double> d, since;
  for (const auto& g : a.goals)
    if (!g.scored) {
      d.push_back(g.distance_m);
      if (g.since_s >= 0) since.push_back(g.since_s);
    }
  out << std::setprecision(2) << "conceded: last kick a median " << Median(d)
      << " m from our goal, a median " << Median(since) << " s after our last hold\n"
      << std::setprecision(1);
  counts("conceded, how the ball was lost:", HowCounts(a, false), a.goals_against);
  counts("scored, how the ball was won:", HowCounts(a, true), a.goals_for);
  out << "possessions: ours " << a.ours.count << " (held " << a.ours.held_s << " s), theirs "
      << a.theirs.count << " (held " << a.theirs.held_s << " s)\n";
  counts("our possessions ended by:", a.ours.ended, a.ours.count);
  counts("their possessions ended by:", a.theirs.ended, a.theirs.count);
  PassOutcomes all;
  out << "passes by receiver:      tried completed  other  intercepted  no holder\n";
  for (const auto& [id, p] : a.passes_by_receiver) {
    out << "  robot " << std::left << std::setw(16) << id << std::right << std::setw(6) << p.tried
        << std::setw(10) << p.completed << std::setw(7) << p.other_teammate << std::setw(13)
        << p.intercepted << std::setw(11) << p.no_holder << "\n";
    all.tried += p.tried;
    all.completed += p.completed;
    all.other_teammate += p.other_teammate;
    all.intercepted += p.intercepted;
    all.no_holder += p.no_holder;
  }
  out << "  all" << std::string(19, ' ') << std::setw(6) << all.tried << std::setw(10)
      << all.completed << std::setw(7) << all.other_teammate << std::setw(13) << all.intercepted
      << std::setw(11) << all.no_holder << "\n";
  out << "  to our goalkeeper: " << a.passes_to_keeper << " (" << pct(a.passes_to_keeper, all.tried)
      << " %)\n";
  out << "shots: " << a.shots << "\n";
  counts("goalkeeper clearances, next holder:", a.clearance_next, a.clearances);
  out << "loose ball in play: " << a.loose_s << " s, of which nobody of ours on Attack or "
      << "Receive " << a.loose_uncontested_s << " s\n";
  out << "oscillation: " << a.leaf_changes << " game-tree leaf changes (" << std::setprecision(2)
      << (a.leaf_changes > 0 ? a.in_play_s / a.leaf_changes : 0.0) << " s apart), " << a.leaf_flips
      << " one-tick flips; " << a.skill_flips << " skill flips; Kick restarted in "
      << a.holds_kick_restarted << " of " << a.holds << " holds\n"
      << std::setprecision(1);
  counts("one-tick leaf flips:", a.leaf_flip_pairs, a.leaf_flips);
  return out.str();
}

void WriteGoalMapPng(const LogAnalysis& a, const std::string& path, const sdk::Field& f) {
  constexpr double kPx = 30;  // pixels per metre
  const double ox = f.half_length() + f.border_m, oy = f.half_width() + f.border_m;
  const int w = static_cast<int>(std::lround(2 * ox * kPx));
  const int h = static_cast<int>(std::lround(2 * oy * kPx));
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(w * h * 3));
  for (std::size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = 30;
    rgb[i + 1] = 110;
    rgb[i + 2] = 50;
  }
  auto put = [&](int x, int y, std::array<std::uint8_t, 3> c) {
    if (x < 0 || y < 0 || x >= w || y >= h) return;
    const std::size_t i = static_cast<std::size_t>((y * w + x) * 3);
    rgb[i] = c[0];
    rgb[i + 1] = c[1];
    rgb[i + 2] = c[2];
  };
  auto px = [&](sdk::Vec2 p) {
    return std::pair<double, double>{(p.x + ox) * kPx, (oy - p.y) * kPx};
  };
  auto line = [&](sdk::Vec2 a0, sdk::Vec2 b0, std::array<std::uint8_t, 3> c) {
    const auto [x0, y0] = px(a0);
    const auto [x1, y1] = px(b0);
    const int n = static_cast<int>(std::max(std::abs(x1 - x0), std::abs(y1 - y0))) + 1;
    for (int i = 0; i <= n; ++i) {
      const double s = static_cast<double>(i) / n;
      put(static_cast<int>(std::lround(x0 + (x1 - x0) * s)),
          static_cast<int>(std::lround(y0 + (y1 - y0) * s)), c);
    }
  };
  auto rect = [&](double x0, double y0, double x1, double y1, std::array<std::uint8_t, 3> c) {
    line({x0, y0}, {x1, y0}, c);
    line({x1, y0}, {x1, y1}, c);
    line({x1, y1}, {x0, y1}, c);
    line({x0, y1}, {x0, y0}, c);
  };
  const std::array<std::uint8_t, 3> white{235, 235, 235};
  const double hl = f.half_length(), hw = f.half_width();
  rect(-hl, -hw, hl, hw, white);
  line({0, -hw}, {0, hw}, white);
  for (int i = 0; i < 360; ++i) {
    const double t0 = i * std::numbers::pi / 180, t1 = (i + 1) * std::numbers::pi / 180;
    line({f.centre_circle_radius_m * std::cos(t0), f.centre_circle_radius_m * std::sin(t0)},
         {f.centre_circle_radius_m * std::cos(t1), f.centre_circle_radius_m * std::sin(t1)}, white);
  }
  for (const double s : {-1.0, 1.0}) {
    rect(s * hl, -f.penalty_area_width_m / 2, s * (hl - f.penalty_area_length_m),
         f.penalty_area_width_m / 2, white);
    rect(s * hl, -f.goal_area_width_m / 2, s * (hl - f.goal_area_length_m), f.goal_area_width_m / 2,
         white);
    rect(s * hl, -f.goal_width_m / 2, s * (hl + f.goal_depth_m), f.goal_width_m / 2,
         {200, 200, 200});
  }
  const std::array<std::uint8_t, 3> red{225, 45, 45}, blue{60, 110, 240};
  const std::array<std::uint8_t, 3> red_line{240, 150, 150}, blue_line{150, 180, 250};
  for (const auto& g : a.goals)
    line(g.origin, g.scored ? f.their_goal() : f.our_goal(), g.scored ? blue_line : red_line);
  for (const auto& g : a.goals) {
    const auto [cx, cy] = px(g.origin);
    for (int dy = -4; dy <= 4; ++dy)
      for (int dx = -4; dx <= 4; ++dx)
        if (dx * dx + dy * dy <= 16)
          put(static_cast<int>(std::lround(cx)) + dx, static_cast<int>(std::lround(cy)) + dy,
              g.scored ? blue : red);
  }
  std::ofstream file(path, std::ios::binary);
  const std::string png = EncodePngRgb(w, h, rgb);
  file.write(png.data(), static_cast<std::streamsize>(png.size()));
  if (!file) throw Error(path + ": cannot write the goal map");
}

}  // namespace pbs
