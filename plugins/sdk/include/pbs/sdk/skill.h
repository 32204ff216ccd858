// `skill` plugins: one of the robots' skills (seed 7.3, Table 4). A skill has two halves:
// Arguments() runs in the base station and fills the up to seven arguments of the command
// (seed 7.10.3); Step() runs on the robot (in PBS: in the simulator) and turns the command into a
// motion. Not for choosing which robot gets which skill: the tick's skill assignment does that.
//
// @code
//   class Wave : public pbs::sdk::Skill {
//    public:
//     int Id() const override { return 8; }
//     void Arguments(const pbs::sdk::SkillContext&, const pbs::sdk::Params&,
//                    pbs::sdk::SkillCommand& cmd) const override { cmd.args = {}; }
//     void Step(const pbs::sdk::RobotView&, const pbs::sdk::SkillCommand&, const pbs::sdk::Params&,
//               pbs::sdk::SkillMemory&, pbs::sdk::Actuation& out) const override {
//       out.angular_velocity_rad_s = 1.0;
//     }
//   };
//   PBS_REGISTER_PLUGIN(Wave, "wave")
// @endcode
#pragma once

#include <array>
#include <span>

#include "pbs/sdk/geometry.h"
#include "pbs/sdk/play.h"
#include "pbs/sdk/plugin.h"
#include "pbs/sdk/world.h"

namespace pbs::sdk {

/// Skill ids of seed Table 4.
enum SkillId : int {
  kSkillStop = 0,
  kSkillMove = 1,
  kSkillAttack = 2,
  kSkillKick = 3,
  kSkillReceive = 4,
  kSkillCover = 5,
  kSkillDefend = 6,
  kSkillControl = 7,
};

/// What the base station sends one robot: a skill id and seven arguments (metres, radians and
/// flags; the codec converts units for the wire).
struct SkillCommand {
  int skill_id = kSkillStop;
  std::array<double, 7> args{};
  friend bool operator==(const SkillCommand&, const SkillCommand&) = default;
};

/// What the base station knows when it computes one robot's arguments.
struct SkillContext {
  const World* world = nullptr;
  const Field* field = nullptr;
  const PlaySummary* play = nullptr;
  int robot_index = -1;  ///< into world->team
  Vec2 target;           ///< the heat map's target for this robot
  bool has_target = false;
  bool slow_approach = false;  ///< first Attack of our set piece (seed 7.11)
  bool has_cover = false;      ///< Cover: the opponent this robot covers and the point behind it
  Vec2 cover_a;
  Vec2 cover_b;
  double aggressiveness = 0.5;

  const TeamRobot& self() const { return world->team[static_cast<std::size_t>(robot_index)]; }
};

/// What one robot sees of itself and the world when it runs a skill (robot side, absolute).
struct RobotView {
  Pose pose;
  Vec2 velocity;
  double time_s = 0;
  bool sees_ball = false;
  Vec2 ball;  ///< own detection when sees_ball
  Vec2 ball_velocity;
  bool holds_ball = false;
  std::span<const Vec2> obstacles;  ///< teammates and opponents it sees
  const Field* field = nullptr;
};

/// The robot side's command to its motion: a velocity in the field frame, a turn rate, a kick.
struct Actuation {
  Vec2 velocity_m_s;
  double angular_velocity_rad_s = 0;
  bool dribble = false;
  double kick_strength = 0;  ///< 0 no kick, 0..1 of the maximum
  bool lob = false;
};

/// Robot-side memory of one skill run (a phase, a timer), owned by the robot, not the plugin.
struct SkillMemory {
  int phase = 0;
  double started_s = 0;
  Vec2 point;
};

class PBS_SDK_API Skill : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::kSkill;
  /// The id on the wire (Table 4).
  virtual int Id() const = 0;
  /// Base-station half: fills `cmd.args` (cmd.skill_id is already Id()).
  virtual void Arguments(const SkillContext& ctx, const Params& params,
                         SkillCommand& cmd) const = 0;
  /// Robot half: one control step of the skill.
  virtual void Step(const RobotView& me, const SkillCommand& cmd, const Params& params,
                    SkillMemory& memory, Actuation& out) const = 0;
};

}  // namespace pbs::sdk
