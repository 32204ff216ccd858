// `skill` plugins: one of the robots' skills (seed 7.3, Table 4, and any a team adds). A skill
// has two halves and a declaration:
//  - Declare() says what the skill is: its id on the wire, the name the trees use ("Kick"), how
//    the strategy tick hands it out (its role), what each of its seven arguments means (name,
//    unit, range) and how the GUI draws a robot running it;
//  - Arguments() runs in the base station and fills the arguments of the command (seed 7.10.3),
//    saying where it means the ball to go when it kicks (its intent);
//  - Step() runs on the robot (in PBS: in the simulator) and turns the command into a motion.
// Not for choosing which robot gets which skill: the tick does that, by role (docs/plugins.md).
//
// @code
//   // Wave (id 8): go to (X, Y) turning at R rad/s. Listed in a game-tree leaf as "Wave", the
//   // tick hands it to a free field robot (examples/skill_tutorial/ is this skill in full).
//   class Wave : public pbs::sdk::Skill {
//    public:
//     pbs::sdk::SkillDecl Declare() const override {
//       return {8, "Wave", pbs::sdk::SkillRole::kAnyRobot,
//               {pbs::sdk::ArgX("X", "where to wave"), pbs::sdk::ArgY("Y", "where to wave"),
//                pbs::sdk::ArgNumber("R", -4, 4, "rad/s", "turn rate")},
//               {pbs::sdk::Arrow(pbs::sdk::kMarkAtRobot, 0, 0xf0d21e)}};
//     }
//     void Arguments(const pbs::sdk::SkillContext& ctx, const pbs::sdk::Params&,
//                    pbs::sdk::SkillCommand& cmd, pbs::sdk::BallIntent&) const override {
//       const pbs::sdk::Vec2 p = ctx.has_target ? ctx.target : ctx.self().pose.position();
//       cmd.args = {p.x, p.y, 1.0, 0, 0, 0, 0};
//     }
//     void Step(const pbs::sdk::RobotView& me, const pbs::sdk::SkillCommand& cmd,
//               const pbs::sdk::Params&, pbs::sdk::SkillMemory&,
//               pbs::sdk::Actuation& out) const override {
//       out = {};
//       out.velocity_m_s = (pbs::sdk::Vec2{cmd.args[0], cmd.args[1]} - me.pose.position()) * 1.5;
//       out.angular_velocity_rad_s = cmd.args[2];
//     }
//   };
//   PBS_REGISTER_PLUGIN(Wave, "wave")
// @endcode
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "pbs/sdk/geometry.h"
#include "pbs/sdk/play.h"
#include "pbs/sdk/plugin.h"
#include "pbs/sdk/world.h"

namespace pbs::sdk {

/// The wire ids of the built-in skills (seed Table 4). A skill plugin of a team's own takes any
/// other id in 0..kMaxSkillId; the host refuses two skills with one id.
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
/// The highest wire id (the native codec carries it in one byte).
inline constexpr int kMaxSkillId = 255;
/// The number of arguments of every command (seed Table 4).
inline constexpr int kSkillArgs = 7;

/// What the base station sends one robot: a skill id and seven arguments (metres, radians and
/// flags; the codec converts units for the wire).
struct SkillCommand {
  int skill_id = kSkillStop;
  std::array<double, kSkillArgs> args{};
  friend bool operator==(const SkillCommand&, const SkillCommand&) = default;
};

/// How the strategy tick hands a skill out (seed 7.10). The tick goes through the roles in this
/// order, each robot getting at most one skill; a game-tree leaf lists the skills, and the tick
/// finds the robots. Where the tick itself changes a listed skill (an opponent holds the ball,
/// a pass needs a receiver, a set piece, a stoppage) it takes the role's first skill, the one
/// with the lowest id (Attack, Receive, Move, Stop for the built-ins).
enum class SkillRole : std::uint8_t {
  kManual,       ///< never handed out by the tick; a person sends it (Control)
  kHalt,         ///< every robot while the game is stopped (Stop); a leaf's listing is ignored
  kGoalkeeper,   ///< the goalkeeper, whether listed or not; nobody else (Defend)
  kBallHolder,   ///< the play's ball holder, when it is a field robot (Kick)
  kReceiver,     ///< the play's next robot, else the receiver of the pass in flight (Receive)
  kNearestBall,  ///< per listing, the free field robot nearest the ball (Attack)
  kMarker,       ///< per listing, a free field robot marking an opponent (Hungarian) (Cover)
  kAnyRobot,     ///< per listing, a free field robot in team order; the first such skill also
                 ///< goes to every robot nothing else took (Move)
};

/// The number of roles.
inline constexpr int kSkillRoleCount = 8;

/// The manifest and JSON spelling: "manual", "halt", "goalkeeper", "ball_holder", "receiver",
/// "nearest_ball", "marker", "any_robot".
inline const char* ToString(SkillRole role) {
  switch (role) {
    case SkillRole::kManual:
      return "manual";
    case SkillRole::kHalt:
      return "halt";
    case SkillRole::kGoalkeeper:
      return "goalkeeper";
    case SkillRole::kBallHolder:
      return "ball_holder";
    case SkillRole::kReceiver:
      return "receiver";
    case SkillRole::kNearestBall:
      return "nearest_ball";
    case SkillRole::kMarker:
      return "marker";
    case SkillRole::kAnyRobot:
      return "any_robot";
  }
  return "unknown";
}

/// What kind of value one argument carries.
enum class SkillArgKind : std::uint8_t {
  kNumber,   ///< a quantity in `unit`
  kInteger,  ///< a small integer code (a mode)
  kFlag,     ///< 0 or 1
  kPointX,   ///< the x of a point on the field (m, our team's frame); the next argument is its y
  kPointY,   ///< the y of the point whose x is the argument before
};

inline const char* ToString(SkillArgKind kind) {
  switch (kind) {
    case SkillArgKind::kNumber:
      return "number";
    case SkillArgKind::kInteger:
      return "integer";
    case SkillArgKind::kFlag:
      return "flag";
    case SkillArgKind::kPointX:
      return "point_x";
    case SkillArgKind::kPointY:
      return "point_y";
  }
  return "unknown";
}

/// One argument of the command, in wire order (like ParamDecl: the code says what it means).
struct SkillArg {
  std::string name;  ///< as Table 4 writes it: "T_x", "P/K"
  SkillArgKind kind = SkillArgKind::kNumber;
  double min = 0;
  double max = 0;
  std::string unit;         ///< "m", "rad", "m/s", "1" for dimensionless
  std::string description;  ///< one line
};

/// Points are bounded by a generous field (MSL is 22 m x 14 m, plus its border).
inline constexpr double kArgPointLimit_m = 20;

inline SkillArg ArgX(std::string name, std::string description) {
  return {std::move(name),       SkillArgKind::kPointX, -kArgPointLimit_m, kArgPointLimit_m, "m",
          std::move(description)};
}
inline SkillArg ArgY(std::string name, std::string description) {
  return {std::move(name),       SkillArgKind::kPointY, -kArgPointLimit_m, kArgPointLimit_m, "m",
          std::move(description)};
}
inline SkillArg ArgNumber(std::string name, double min, double max, std::string unit,
                          std::string description) {
  return {std::move(name), SkillArgKind::kNumber, min, max,
          std::move(unit), std::move(description)};
}
inline SkillArg ArgInteger(std::string name, double min, double max, std::string description) {
  return {std::move(name), SkillArgKind::kInteger, min, max, "1", std::move(description)};
}
inline SkillArg ArgFlag(std::string name, std::string description) {
  return {std::move(name), SkillArgKind::kFlag, 0, 1, "1", std::move(description)};
}

/// Where a mark starts or ends: the robot, the fused ball, or (0..5) the point whose x is that
/// argument.
inline constexpr int kMarkAtRobot = -1;
inline constexpr int kMarkAtBall = -2;

/// One mark the GUI draws for a robot running the skill (seed 8.2.4), from its arguments.
struct SkillMark {
  enum class Shape : std::uint8_t {
    kArrow,       ///< from `from` to `to`
    kDottedLine,  ///< from `from` to `to`
    kCross,       ///< on `from`, 18 px wide
    kRing,        ///< around `from`, `radius_m`
  };
  Shape shape = Shape::kArrow;
  int from = kMarkAtRobot;
  int to = kMarkAtRobot;
  /// Drawn only when argument `when_arg` is non-zero (`when_set`) or zero (!`when_set`); -1:
  /// always.
  int when_arg = -1;
  bool when_set = true;
  std::uint32_t rgb = 0xffffff;  ///< 0xRRGGBB
  double width_px = 2;
  double radius_m = 0;
};

inline SkillMark Arrow(int from, int to, std::uint32_t rgb, double width_px = 2) {
  SkillMark m;
  m.shape = SkillMark::Shape::kArrow;
  m.from = from;
  m.to = to;
  m.rgb = rgb;
  m.width_px = width_px;
  return m;
}
/// The same mark, drawn only when argument `arg` is set (or, with `set` false, is zero).
inline SkillMark When(SkillMark mark, int arg, bool set = true) {
  mark.when_arg = arg;
  mark.when_set = set;
  return mark;
}

/// Everything the host, the trees, the tick, the codecs and the GUI need to know of a skill.
struct SkillDecl {
  int id = -1;       ///< on the wire, 0..kMaxSkillId, unique among the loaded skills
  std::string name;  ///< as the trees write it, CamelCase: "Kick"; unique
  SkillRole role = SkillRole::kManual;
  std::vector<SkillArg> args;    ///< at most kSkillArgs, in wire order; the rest are unused (0)
  std::vector<SkillMark> marks;  ///< how the GUI draws it (none: not drawn)
};

/// Where a skill means the ball to go, reported by Arguments() (a kick's target; kNone for
/// skills that do not kick). The fusion uses it to name a kick's target and receiver when it
/// sees the ball leave, and the decision record carries it.
struct BallIntent {
  enum class Kind : std::uint8_t {
    kNone,   ///< no kick meant
    kPass,   ///< to teammate `receiver`, at `point`
    kShot,   ///< at the opponent goal, at `point`
    kPoint,  ///< to `point`, for nobody in particular (a clearance)
  };
  Kind kind = Kind::kNone;
  int receiver = -1;  ///< kPass: index into World::team
  Vec2 point;         ///< field frame, m
};

inline const char* ToString(BallIntent::Kind kind) {
  switch (kind) {
    case BallIntent::Kind::kNone:
      return "none";
    case BallIntent::Kind::kPass:
      return "pass";
    case BallIntent::Kind::kShot:
      return "shot";
    case BallIntent::Kind::kPoint:
      return "point";
  }
  return "unknown";
}

/// What the base station knows when it computes one robot's arguments. Generic facts only: what
/// a role found for this robot, never a field for one skill.
struct SkillContext {
  const World* world = nullptr;
  const Field* field = nullptr;
  const PlaySummary* play = nullptr;
  int robot_index = -1;  ///< into world->team
  Vec2 target;           ///< the heat map's target for this robot
  bool has_target = false;
  /// The opponent a marking role assigned to this robot (index into world->opponents), or -1.
  int opponent = -1;
  /// This robot makes the first touch of our restart (seed 7.11): approach the ball gently.
  bool restart_first_touch = false;
  /// The opponents' most probable play to our goal while the ball is not ours (path indices
  /// into world->opponents, kGoalNode = our goal), or null: a marker may cover its passes.
  const PlaySummary* opponent_play = nullptr;

  const TeamRobot& self() const { return world->team[static_cast<std::size_t>(robot_index)]; }
  /// The teammate at team index `index`.
  const TeamRobot& teammate(int index) const {
    return world->team[static_cast<std::size_t>(index)];
  }
  bool has_opponent() const {
    return opponent >= 0 && static_cast<std::size_t>(opponent) < world->opponents.size();
  }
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
  /// What the skill is (read once, at load; the host checks it and refuses a bad one).
  virtual SkillDecl Declare() const = 0;
  /// Base-station half: fills `cmd.args` (cmd.skill_id is already the declared id, the
  /// arguments are 0) and, when it kicks, where the ball is meant to go (`intent` is kNone).
  /// A throw, an argument that is not finite or outside its declared range, or an intent that
  /// is not a finite point (a pass to no teammate) is a fault of this plugin that the host
  /// contains: the robot keeps its last good command for a moment, then halts (docs/plugins.md).
  virtual void Arguments(const SkillContext& ctx, const Params& params, SkillCommand& cmd,
                         BallIntent& intent) const = 0;
  /// Robot half: one control step of the skill.
  virtual void Step(const RobotView& me, const SkillCommand& cmd, const Params& params,
                    SkillMemory& memory, Actuation& out) const = 0;
};

}  // namespace pbs::sdk
