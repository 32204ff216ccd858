#include "pbs/core/play.h"

#include <cmath>
#include <limits>

#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/plugin_faults.h"
#include "pbs/core/plugin_host.h"

namespace pbs {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

FormulaInUse CreateFormula(PluginHost& host, const StrategyConfig& config, const std::string& name,
                           const char* pointer) {
  const std::string file = config.file.empty() ? "(built-in strategy config)" : config.file;
  host.Require(name, sdk::PluginKind::kFormula, file, pointer);
  FormulaInUse f;
  f.name = name;
  f.formula = host.Create<sdk::Formula>(name);
  f.params = host.ResolveParams(name, config.OverridesFor(name));
  return f;
}

}  // namespace

PlayFormulas CreatePlayFormulas(PluginHost& host, const StrategyConfig& config) {
  PlayFormulas f;
  f.pass = CreateFormula(host, config, config.pass_formula, "/formulas/pass");
  f.goal = CreateFormula(host, config, config.goal_formula, "/formulas/goal");
  return f;
}

double EdgeWeight(double probability) {
  if (!(probability > 1e-100)) return kMaxEdgeWeight;  // also 0 and NaN
  const double w = -std::log10(probability);
  if (w <= 0) return 0;  // probability 1 (or a formula overshooting it)
  return w < kMaxEdgeWeight ? w : kMaxEdgeWeight;
}

// The heuristic. For a robot node n, h(n) = the least weight of any edge into the goal; h(goal)
// = 0. Admissible: every path from a robot to the goal ends with one edge into the goal, which
// weighs at least that minimum, and every other edge weighs >= 0. Consistent too: for an edge
// u -> v between robots h(u) = h(v) <= w(u, v) + h(v) since w >= 0, and for u -> goal h(u) =
// min <= w(u, goal) + 0. (h(n) = w(n, goal) alone would not be admissible: a pass first can be
// cheaper than n's own shot.) With a consistent h a node's label is final once it is expanded,
// so each node is expanded at most once and every path found is simple. What h buys over
// Dijkstra: the goal is taken as soon as no open robot could still reach it for less (its g plus
// the cheapest shot), instead of after every cheaper robot was expanded. The graph is complete
// and tiny (n_r + 1 nodes), so the open set is a scan over a dense array, not a heap: O(V^2)
// with no allocation.
double PlaySearch::Run(std::span<const double> w, int n, int start, int goal,
                       std::vector<int>& path) {
  const std::size_t un = static_cast<std::size_t>(n);
  g_.assign(un, kInf);
  hops_.assign(un, 0);
  parent_.assign(un, -1);
  closed_.assign(un, 0);
  scratch_a_.resize(un);
  scratch_b_.resize(un);
  auto weight = [&](int from, int to) { return w[static_cast<std::size_t>(from * n + to)]; };
  double h_robot = kInf;
  for (int u = 0; u < n; ++u)
    if (u != goal && weight(u, goal) < h_robot) h_robot = weight(u, goal);
  auto f = [&](int v) {
    return v == goal ? g_[static_cast<std::size_t>(v)] : g_[static_cast<std::size_t>(v)] + h_robot;
  };

  g_[static_cast<std::size_t>(start)] = 0;
  for (;;) {
    // Select the open node with the least f. Ties: robots before the goal (so every path that
    // ties with the goal's label has been relaxed into it), then fewer hops, then the
    // lexicographically smaller path; with this order an expanded label cannot be beaten later.
    int sel = -1;
    for (int v = 0; v < n; ++v) {
      const std::size_t uv = static_cast<std::size_t>(v);
      if (closed_[uv] || g_[uv] == kInf) continue;
      if (sel < 0) {
        sel = v;
        continue;
      }
      const double fv = f(v), fs = f(sel);
      if (fv != fs) {
        if (fv < fs) sel = v;
        continue;
      }
      if (sel == goal) {
        sel = v;
        continue;
      }
      if (v == goal) continue;
      const std::size_t us = static_cast<std::size_t>(sel);
      if (hops_[uv] != hops_[us]) {
        if (hops_[uv] < hops_[us]) sel = v;
        continue;
      }
      const int c = ComparePaths(parent_[uv], parent_[us]);
      if (c < 0 || (c == 0 && v < sel)) sel = v;
    }
    if (sel < 0 || sel == goal) break;
    const std::size_t us = static_cast<std::size_t>(sel);
    closed_[us] = 1;
    for (int v = 0; v < n; ++v) {
      const std::size_t uv = static_cast<std::size_t>(v);
      if (v == sel || closed_[uv]) continue;
      const double ng = g_[us] + weight(sel, v);
      if (Better(v, ng, hops_[us] + 1, sel)) {
        g_[uv] = ng;
        hops_[uv] = hops_[us] + 1;
        parent_[uv] = sel;
      }
    }
  }
  path.clear();
  if (g_[static_cast<std::size_t>(goal)] == kInf) return kInf;
  for (int v = goal; v >= 0; v = parent_[static_cast<std::size_t>(v)]) path.push_back(v);
  for (std::size_t i = 0, j = path.size() - 1; i < j; ++i, --j) std::swap(path[i], path[j]);
  return g_[static_cast<std::size_t>(goal)];
}

bool PlaySearch::Better(int node, double g, int hops, int parent) const {
  const std::size_t u = static_cast<std::size_t>(node);
  if (g_[u] == kInf) return true;
  if (g != g_[u]) return g < g_[u];
  if (hops != hops_[u]) return hops < hops_[u];
  return ComparePaths(parent, parent_[u]) < 0;
}

// Compares the paths from the start to `a` and to `b` (same number of hops, the only case the
// search asks about) element by element from the start.
int PlaySearch::ComparePaths(int a, int b) const {
  if (a == b) return 0;
  std::size_t na = 0, nb = 0;
  for (int v = a; v >= 0; v = parent_[static_cast<std::size_t>(v)]) scratch_a_[na++] = v;
  for (int v = b; v >= 0; v = parent_[static_cast<std::size_t>(v)]) scratch_b_[nb++] = v;
  while (na > 0 && nb > 0) {
    const int x = scratch_a_[--na], y = scratch_b_[--nb];
    if (x != y) return x < y ? -1 : 1;
  }
  return na == nb ? 0 : (na < nb ? -1 : 1);
}

PlayGenerator::PlayGenerator(PlayFormulas formulas) : formulas_(std::move(formulas)) {
  pass_ = formulas_.pass.formula.get();
  goal_ = formulas_.goal.formula.get();
  if (!pass_ || !goal_)
    throw Error(std::string("play generator: no ") + (pass_ ? "goal" : "pass") +
                " formula was given");
  // Asked once, here: a throw is the formula's refusal to be used, named like a load error.
  try {
    pass_symmetric_ = pass_->IsSymmetric();
  } catch (...) {
    throw Error("formula '" + formulas_.pass.name + "': IsSymmetric() " +
                DescribeCurrentException());
  }
}

sdk::ActionQuery PlayGenerator::Query(int from, int to) const {
  sdk::ActionQuery q;
  q.from = team_[static_cast<std::size_t>(from)];
  q.shot = to == sdk::kGoalNode || to == static_cast<int>(team_.size());
  q.to = q.shot ? goal_point_ : team_[static_cast<std::size_t>(to)];
  q.opponents = q.shot ? std::span<const sdk::Vec2>(opponents_).first(shot_obstacles_)
                       : std::span<const sdk::Vec2>(opponents_);
  q.field = &field_;
  return q;
}

double PlayGenerator::Score(const FormulaInUse& use, const sdk::ActionQuery& query,
                            std::vector<sdk::Influence>* explain) const {
  double p = 0;
  if (!Contain(faults_, use.name, "Probability",
               [&] { p = use.formula->Probability(query, use.params, explain); }))
    return 0;
  if (p >= 0 && p <= 1) return p;
  ReportFault(faults_, use.name, "Probability", OutOfRange(p, 0, 1));
  return 0;
}

void PlayGenerator::SetEdge(int from, int to, double p) {
  const std::size_t i = static_cast<std::size_t>(from * (summary_.team_size + 1) + to);
  summary_.edge_probability[i] = p;
  summary_.edge_weight[i] = EdgeWeight(p);
}

const sdk::PlaySummary& PlayGenerator::Generate(const sdk::World& world, const sdk::Field& field) {
  field_ = field;
  goal_point_ = field.their_goal();
  team_.resize(world.team.size());
  receivers_.resize(world.team.size());
  for (std::size_t i = 0; i < world.team.size(); ++i) {
    team_[i] = world.team[i].pose.position();
    receivers_[i] = goalkeeper_receives_ || !world.team[i].goalkeeper;
  }
  opponents_.resize(world.opponents.size());
  for (std::size_t i = 0; i < world.opponents.size(); ++i)
    opponents_[i] = world.opponents[i].position;
  shot_obstacles_ = opponents_.size();
  return Search(world.ball.owner == sdk::BallOwner::kOurs ? world.IndexOf(world.ball.owner_id)
                                                          : -1);
}

const sdk::PlaySummary& PlayGenerator::GenerateOpponents(const sdk::World& world,
                                                         const sdk::Field& field) {
  // Scored from their side: the world turned by half a turn, so that their goal (ours) is the
  // +x goal every formula is written for (goal_open_angle scores nothing behind the shooter).
  field_ = field;
  goal_point_ = field.their_goal();
  const auto turned = [](sdk::Vec2 p) { return sdk::Vec2{-p.x, -p.y}; };
  team_.resize(world.opponents.size());
  receivers_.assign(world.opponents.size(), 1);
  int holder = -1;
  double nearest = kInf;
  const bool theirs_or_loose = world.ball.known && world.ball.owner != sdk::BallOwner::kOurs;
  for (std::size_t i = 0; i < world.opponents.size(); ++i) {
    team_[i] = turned(world.opponents[i].position);
    const double d = sdk::Distance(world.opponents[i].position, world.ball.position);
    if (theirs_or_loose && d < nearest) {
      nearest = d;
      holder = static_cast<int>(i);
    }
  }
  // Our robots are the obstacles; our goalkeeper last, and out of the shots' obstacles: it stands
  // against the ball, not against a shooter still to receive it (else it blocks every shot of
  // theirs and the search can only return the one-action play).
  opponents_.clear();
  for (const sdk::TeamRobot& r : world.team)
    if (!r.goalkeeper) opponents_.push_back(turned(r.pose.position()));
  shot_obstacles_ = opponents_.size();
  for (const sdk::TeamRobot& r : world.team)
    if (r.goalkeeper) opponents_.push_back(turned(r.pose.position()));
  return Search(holder);
}

const sdk::PlaySummary& PlayGenerator::Search(int holder) {
  const int n = static_cast<int>(team_.size());
  const std::size_t n1 = static_cast<std::size_t>(n) + 1;
  summary_.team_size = n;
  summary_.edge_probability.assign(n1 * n1, 0.0);
  summary_.edge_weight.assign(n1 * n1, kMaxEdgeWeight);
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const double p = Score(formulas_.pass, Query(i, j), nullptr);
      SetEdge(i, j, p);
      SetEdge(j, i, pass_symmetric_ ? p : Score(formulas_.pass, Query(j, i), nullptr));
    }
    SetEdge(i, n, Score(formulas_.goal, Query(i, n), nullptr));
  }
  for (int j = 0; j < n; ++j)
    if (!receivers_[static_cast<std::size_t>(j)])
      for (int i = 0; i < n; ++i)
        if (i != j) SetEdge(i, j, 0);

  summary_.holder = holder;
  summary_.path.clear();
  summary_.alternative.clear();
  summary_.probability = summary_.alternative_probability = 0;
  summary_.weight = summary_.alternative_weight = 0;
  if (summary_.holder < 0) return summary_;

  summary_.weight = search_.Run(summary_.edge_weight, n + 1, summary_.holder, n, best_nodes_);
  summary_.probability = PathProbability(best_nodes_);
  // The alternative (seed 7.7): the same search with the best play's first action at the
  // largest weight, then the weight restored.
  const std::size_t first =
      static_cast<std::size_t>(best_nodes_[0]) * n1 + static_cast<std::size_t>(best_nodes_[1]);
  const double saved = summary_.edge_weight[first];
  summary_.edge_weight[first] = kMaxEdgeWeight;
  summary_.alternative_weight =
      search_.Run(summary_.edge_weight, n + 1, summary_.holder, n, alternative_nodes_);
  summary_.edge_weight[first] = saved;
  summary_.alternative_probability = PathProbability(alternative_nodes_);
  ToSummaryPath(best_nodes_, summary_.path);
  ToSummaryPath(alternative_nodes_, summary_.alternative);
  return summary_;
}

double PlayGenerator::PathProbability(const std::vector<int>& nodes) const {
  const std::size_t n1 = static_cast<std::size_t>(summary_.team_size) + 1;
  double p = 1;
  for (std::size_t i = 0; i + 1 < nodes.size(); ++i)
    p *= summary_.edge_probability[static_cast<std::size_t>(nodes[i]) * n1 +
                                   static_cast<std::size_t>(nodes[i + 1])];
  return p;
}

void PlayGenerator::ToSummaryPath(const std::vector<int>& nodes, std::vector<int>& out) const {
  out.clear();
  for (int v : nodes) out.push_back(v == summary_.team_size ? sdk::kGoalNode : v);
}

double PlayGenerator::Explain(int from, int to, std::vector<sdk::Influence>* explain) const {
  const bool shot = to == sdk::kGoalNode;
  return Score(shot ? formulas_.goal : formulas_.pass, Query(from, to), explain);
}

}  // namespace pbs
