// Data fusion (seed 7.4): turns what each robot reports into one world model per tick.
//
// - Ball: a weighted average of every robot's detection, made absolute. A detection's weight is
//   the seed team's clip(confidence / max(distance_m, 1), 0, 1), so a close, confident robot
//   counts most. Detections farther than `outlier_m` from the first average are dropped and the
//   average is taken again without them; their robots are flagged (their skill arguments carry
//   the fused ball). A robot whose dribbler holds the ball decides the position (the point in
//   front of it) and the owner. Velocity: finite differences smoothed exponentially; with no
//   detection the ball is predicted forward for `ball_memory_s`, then unknown.
// - Opponents: every robot's detections made absolute; those within `own_robot_radius_m` of one
//   of our robots are our robots seen by a teammate and are removed; the rest are clustered
//   (within `merge_radius_m`, confidence-weighted), matched to tracks (nearest within
//   `track_gate_m`) and tracks that nobody saw for `track_timeout_s` age out.
// - Team: robots that stopped reporting for `robot_timeout_s` drop out; the tick works with
//   whatever remains, down to one robot.
// - Ball history for the trees: when a holder lets the ball go at speed, that is a kick.
// Not for decoding packets (the robot link) nor for deciding anything (the tick).
#pragma once

#include <map>
#include <vector>

#include "pbs/core/messages.h"
#include "pbs/sdk/condition.h"
#include "pbs/sdk/world.h"

namespace pbs {

struct FusionParams {
  double robot_timeout_s = 1.0;          ///< a robot silent this long leaves the team
  double outlier_m = 1.0;                ///< detection this far from the average is an outlier
  double ball_memory_s = 2.0;            ///< keep predicting an unseen ball this long
  double velocity_smoothing = 0.5;       ///< weight of the newest velocity sample (0..1]
  double prediction_s = 0.5;             ///< horizon of the short-term ball prediction
  double holder_offset_m = 0.35;         ///< held ball: this far ahead of the robot's centre
  double opponent_owner_radius_m = 0.5;  ///< an opponent this close to a slow ball holds it
  double own_robot_radius_m = 0.45;      ///< opponent detection this close to ours is ours
  double merge_radius_m = 0.6;           ///< detections of one opponent by several robots
  double track_gate_m = 1.0;             ///< how far a track may jump between ticks
  double track_timeout_s = 1.0;          ///< an opponent nobody saw this long is forgotten
  double kick_speed_m_s = 1.0;           ///< a released ball faster than this was kicked
  int goalkeeper_id = 1;
};

/// What the fusion stage hands the rest of the tick.
struct FusedWorld {
  sdk::World world;
  sdk::BallHistory history;
  sdk::Vec2 ball_prediction;        ///< ball position `prediction_s` ahead
  std::vector<int> ball_outliers;   ///< ids of robots whose detection disagreed
  std::vector<int> ball_reporters;  ///< ids of robots whose detection was used
  std::vector<int> dropped_robots;  ///< ids that timed out this tick
};

class Fusion {
 public:
  explicit Fusion(FusionParams params = {}) : params_(params) {}

  /// Adds reports (several per robot are fine: the newest sequence wins) and fuses the world at
  /// `time_s`. Deterministic for the same inputs.
  const FusedWorld& Update(const std::vector<RobotReport>& reports, double time_s);

  /// The tick tells fusion where a robot was told to kick, so a kick seen later has a target.
  void NoteKickCommand(int robot_id, sdk::Vec2 target, bool shot, int receiver_id);

  const FusedWorld& last() const { return fused_; }
  const FusionParams& params() const { return params_; }
  void Reset();

 private:
  struct Track {
    int id;
    sdk::Vec2 position;
    sdk::Vec2 velocity;
    double last_seen_s;
    double confidence;
  };
  struct KickIntent {
    sdk::Vec2 target;
    bool shot = false;
    int receiver_id = -1;
  };

  void FuseBall(double time_s);
  void FuseOpponents(double time_s);

  FusionParams params_;
  std::map<int, RobotReport> latest_;  // by robot id, ordered: deterministic iteration
  std::map<int, KickIntent> kick_intents_;
  std::vector<Track> tracks_;
  int next_track_id_ = 0;
  bool have_ball_ = false;
  sdk::Vec2 last_ball_position_;
  sdk::Vec2 last_ball_velocity_;
  double ball_seen_s_ = -1e9;
  double last_update_s_ = -1e9;
  int last_holder_id_ = -1;
  FusedWorld fused_;
};

}  // namespace pbs
