// A typed, read-only view of one decision record (the JSON of DecisionToJson, as live ticks,
// logs and re-runs give it), for drawing. Tolerant: a key that is missing or of the wrong type
// reads as empty, so a log from another version draws what it has and never crashes the window.
// No Qt.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "pbs/core/json.h"
#include "pbs/sdk/geometry.h"

namespace pbs::gui {

struct RobotView {
  int id = 0;
  sdk::Vec2 position;
  double theta = 0;
  bool goalkeeper = false;
  std::string skill;
  int skill_id = -1;
  std::array<double, 7> args{};
  std::string player_state;  ///< "" for the goalkeeper
  std::vector<std::string> player_path;
  std::optional<sdk::Vec2> target;  ///< the heat map's target
  std::string zone;
};

struct InfluenceView {
  int opponent = -1;  ///< index into opponents()
  double distance_m = 0;
  double factor = 1;
};

struct EdgeView {
  int from = 0, to = 0;  ///< robot ids; `to` unused when to_goal
  bool to_goal = false;
  double probability = 0;
  std::vector<InfluenceView> influences;
};

class DecisionView {
 public:
  explicit DecisionView(const Json& decision);

  const std::vector<RobotView>& team() const { return team_; }
  const RobotView* robot(int id) const;
  const std::vector<sdk::Vec2>& opponents() const { return opponents_; }
  /// The fused ball, when known.
  const std::optional<sdk::Vec2>& ball() const { return ball_; }
  const std::vector<EdgeView>& edges() const { return edges_; }
  /// The best play's robot ids in order (the goal not included); empty without a play.
  const std::vector<int>& play_path() const { return play_path_; }
  bool play_ends_in_goal() const { return play_goal_; }
  double play_probability() const { return play_probability_; }
  /// Points of the best play: each robot's position, then the centre of their goal.
  std::vector<sdk::Vec2> PlayPoints(const sdk::Field& field) const;
  /// The opponents' influence on segment `i` of the best play (PlayPoints i -> i + 1).
  std::vector<InfluenceView> InfluencesOn(std::size_t segment) const;
  std::optional<sdk::Vec2> RobotPosition(int id) const;

  const std::string& game_leaf() const { return game_leaf_; }
  const std::vector<std::string>& game_path() const { return game_path_; }
  const std::vector<std::string>& game_skills() const { return game_skills_; }
  const std::string& phase() const { return phase_; }
  const std::string& refbox_command() const { return refbox_command_; }
  const std::string& refbox_team() const { return refbox_team_; }
  double time_s() const { return time_s_; }

 private:
  std::vector<RobotView> team_;
  std::vector<sdk::Vec2> opponents_;
  std::optional<sdk::Vec2> ball_;
  std::vector<EdgeView> edges_;
  std::vector<int> play_path_;
  bool play_goal_ = false;
  double play_probability_ = 0;
  std::string game_leaf_, phase_, refbox_command_, refbox_team_;
  std::vector<std::string> game_path_, game_skills_;
  double time_s_ = 0;
};

}  // namespace pbs::gui
