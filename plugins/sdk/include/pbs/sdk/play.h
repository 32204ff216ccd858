// What the play generator found this tick, as conditions, skills and base maps may read it.
// Not the generator itself (core/play): only its plain result.
#pragma once

#include <vector>

namespace pbs::sdk {

/// The goal node in a play path.
inline constexpr int kGoalNode = -1;

/// The most probable play to goal and its alternative, as indices into World::team
/// (kGoalNode for the goal). Empty paths when nobody of ours holds the ball.
struct PlaySummary {
  int holder = -1;  ///< index of our robot with the ball (of world.opponents for theirs), or -1
  std::vector<int> path;  ///< holder first, kGoalNode last
  double probability = 0;
  std::vector<int> alternative;
  double alternative_probability = 0;
  /// Edge probabilities, (n + 1) x (n + 1) row-major for n team robots; index n is the goal.
  std::vector<double> edge_probability;
  int team_size = 0;

  double Edge(int from, int to) const {
    const int n1 = team_size + 1;
    const int f = from == kGoalNode ? team_size : from, t = to == kGoalNode ? team_size : to;
    return edge_probability[static_cast<std::size_t>(f * n1 + t)];
  }
  /// Edge weights -log10(probability) clamped to [0, 100] (eq 7.4), laid out as edge_probability.
  std::vector<double> edge_weight;
  /// Sum of the edge weights along `path` (what the search minimised).
  double weight = 0;
  /// Sum of the weights along `alternative` with the best play's first action at 100, the
  /// cost the alternative search minimised (its probability above uses the real first action).
  double alternative_weight = 0;

  double Weight(int from, int to) const {
    const int n1 = team_size + 1;
    const int f = from == kGoalNode ? team_size : from, t = to == kGoalNode ? team_size : to;
    return edge_weight[static_cast<std::size_t>(f * n1 + t)];
  }
  bool has_play() const { return !path.empty(); }
  /// Position of team index `robot` in the path, or -1.
  int PathPosition(int robot) const {
    for (std::size_t i = 0; i < path.size(); ++i)
      if (path[i] == robot) return static_cast<int>(i);
    return -1;
  }
};

}  // namespace pbs::sdk
