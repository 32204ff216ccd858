// The play generator (seed 7.5-7.7): a complete graph over our robots plus the goal node, edge
// weights from the pass and goal formula plugins, and an A* search for the most probable play
// from the ball holder to the goal, plus the alternative the ball holder keeps in reserve.
// Not for deciding what the robots do with the play (decision trees, skills), nor for turning it
// into JSON (play_json.h).
//
// The generator object owns every buffer of the tick, so after the first call with a given team
// size Generate() does not allocate; the formulas are called through pointers held once.
//
// @code
//   pbs::PluginHost host;
//   pbs::PreparePluginHost(host, config);
//   pbs::PlayGenerator generator(pbs::CreatePlayFormulas(host, config));
//   const pbs::sdk::PlaySummary& play = generator.Generate(world, config.field);
//   if (play.has_play()) Kick(play.path[1]);
// @endcode
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "pbs/sdk/formula.h"
#include "pbs/sdk/play.h"
#include "pbs/sdk/world.h"

namespace pbs {

class PluginHost;
class PluginFaults;
struct StrategyConfig;

/// One formula plugin in use: the name it was configured by, the object and its parameters.
struct FormulaInUse {
  std::string name;  ///< the manifest's name (what the config says), not the implementation's
  std::shared_ptr<const sdk::Formula> formula;
  sdk::Params params;
};

/// The two formulae of the play generator.
struct PlayFormulas {
  FormulaInUse pass;
  FormulaInUse goal;
};

/// The config's formulae ("formulas": {"pass": NAME, "goal": NAME}) created from `host`, with
/// the config's parameter overrides applied. An unknown name is "FILE: /formulas/goal: no
/// formula plugin 'x' (did you mean 'y'?)".
PlayFormulas CreatePlayFormulas(PluginHost& host, const StrategyConfig& config);

/// The largest edge weight (eq 7.4): the weight of a probability of 1e-100 or less.
inline constexpr double kMaxEdgeWeight = 100;

/// Eq 7.4: -log10(probability) clamped to [0, kMaxEdgeWeight]; 0 and NaN weigh kMaxEdgeWeight.
double EdgeWeight(double probability);

/// A* over a complete directed graph given as a dense weight matrix (weights >= 0), with the
/// tie-break of the play generator: lower total weight, then fewer actions, then the
/// lexicographically smaller sequence of node indices. Keeps its buffers between runs.
class PlaySearch {
 public:
  /// The least path from `start` to `goal` over `nodes` nodes (`weights` row-major nodes x
  /// nodes). Writes it (start first, goal last) to `path` and returns its total weight, summed
  /// in path order. The path is simple; in a complete graph the goal is always reached.
  double Run(std::span<const double> weights, int nodes, int start, int goal,
             std::vector<int>& path);

 private:
  bool Better(int node, double g, int hops, int parent) const;
  int ComparePaths(int parent_a, int parent_b) const;

  std::vector<double> g_;
  std::vector<int> hops_, parent_;
  std::vector<char> closed_;
  mutable std::vector<int> scratch_a_, scratch_b_;
};

/// Builds the graph and finds the play every tick. Holds the formulae and all scratch buffers.
///
/// Every formula call is contained (plugin_faults.h): one that throws, or returns a
/// probability outside [0, 1] (NaN and infinities included), is a fault of that formula and its
/// edge scores 0 (weight kMaxEdgeWeight), so the search goes around it.
class PlayGenerator {
 public:
  explicit PlayGenerator(PlayFormulas formulas);

  /// Where formula faults go (the strategy's). Without one a fault throws PluginError.
  void SetFaults(PluginFaults* faults) { faults_ = faults; }

  /// The play for `world`: the holder is our robot named by world.ball (owner kOurs); without
  /// one the summary has no path (has_play() is false) but the edges are still filled. Every
  /// robot of world.team is a node, the goalkeeper included; but unless
  /// set_goalkeeper_receives(true) no pass goes to a goalkeeper (its incoming edges have
  /// probability 0: the tick gives it Defend, so it never receives). The result lives until the
  /// next call.
  const sdk::PlaySummary& Generate(const sdk::World& world, const sdk::Field& field);
  /// The opponents' most probable play to our goal (the seed's future work, 10.1): the same
  /// graph with the teams swapped, scored in the world turned by half a turn (so their goal, ours,
  /// is the +x goal every formula is written for). Nodes are world.opponents (the path's indices
  /// are into it),
  /// our robots are the obstacles, the goal node is our goal. The holder is the opponent nearest
  /// the ball when the ball is theirs or loose (known), else there is no play. Every opponent is
  /// a pass target (which of them keeps goal is not known). Our goalkeeper is an obstacle to
  /// their passes, not to their shots (it stands against the ball, not a shooter to come).
  const sdk::PlaySummary& GenerateOpponents(const sdk::World& world, const sdk::Field& field);
  /// Whether a goalkeeper is a pass target (default false).
  void set_goalkeeper_receives(bool receives) { goalkeeper_receives_ = receives; }

  const sdk::PlaySummary& summary() const { return summary_; }
  const PlayFormulas& formulas() const { return formulas_; }
  /// True when the pass formula is symmetric, so each pair of robots was scored once.
  bool pass_symmetric() const { return pass_symmetric_; }
  /// Scores one edge of the last Generate() again (team indices, sdk::kGoalNode as `to`) and
  /// appends the opponents that influenced it to `explain` (the --explain output).
  double Explain(int from, int to, std::vector<sdk::Influence>* explain) const;

 private:
  sdk::ActionQuery Query(int from, int to) const;
  /// Scores the graph over team_ (receivers_ says who may receive) and searches from `holder`.
  const sdk::PlaySummary& Search(int holder);
  /// The formula's probability of the action, or 0 for a fault (reported).
  double Score(const FormulaInUse& use, const sdk::ActionQuery& query,
               std::vector<sdk::Influence>* explain) const;
  void SetEdge(int from, int to, double probability);
  double PathProbability(const std::vector<int>& nodes) const;
  void ToSummaryPath(const std::vector<int>& nodes, std::vector<int>& out) const;

  PlayFormulas formulas_;
  PluginFaults* faults_ = nullptr;
  const sdk::Formula* pass_ = nullptr;
  const sdk::Formula* goal_ = nullptr;
  bool pass_symmetric_ = false;
  bool goalkeeper_receives_ = false;
  sdk::Field field_;
  std::vector<sdk::Vec2> team_;
  std::vector<sdk::Vec2> opponents_;
  std::vector<char> receivers_;     ///< per node, whether a pass may go to it
  std::size_t shot_obstacles_ = 0;  ///< the first this many of opponents_ stand in a shot's way
  sdk::Vec2 goal_point_;            ///< the goal node's point (their goal, or ours for theirs)
  std::vector<int> best_nodes_, alternative_nodes_;
  PlaySearch search_;
  sdk::PlaySummary summary_;
};

}  // namespace pbs
