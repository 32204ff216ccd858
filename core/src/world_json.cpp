#include "pbs/core/world_json.h"

#include <array>
#include <cmath>

#include "pbs/core/error.h"

namespace pbs {
namespace {

using sdk::RefboxCommand;

struct CommandName {
  RefboxCommand command;
  const char* name;
  bool team;
};

constexpr std::array<CommandName, 31> kCommands = {{
    {RefboxCommand::kStart, "START", false},
    {RefboxCommand::kStop, "STOP", false},
    {RefboxCommand::kDropBall, "DROP_BALL", false},
    {RefboxCommand::kPark, "PARK", false},
    {RefboxCommand::kFirstHalf, "FIRST_HALF", false},
    {RefboxCommand::kSecondHalf, "SECOND_HALF", false},
    {RefboxCommand::kFirstHalfOvertime, "FIRST_HALF_OVERTIME", false},
    {RefboxCommand::kSecondHalfOvertime, "SECOND_HALF_OVERTIME", false},
    {RefboxCommand::kHalfTime, "HALF_TIME", false},
    {RefboxCommand::kEndGame, "END_GAME", false},
    {RefboxCommand::kGameOver, "GAMEOVER", false},
    {RefboxCommand::kReset, "RESET", false},
    {RefboxCommand::kWelcome, "WELCOME", true},
    {RefboxCommand::kKickoff, "KICKOFF", true},
    {RefboxCommand::kFreekick, "FREEKICK", true},
    {RefboxCommand::kGoalkick, "GOALKICK", true},
    {RefboxCommand::kThrowin, "THROWIN", true},
    {RefboxCommand::kCorner, "CORNER", true},
    {RefboxCommand::kPenalty, "PENALTY", true},
    {RefboxCommand::kGoal, "GOAL", true},
    {RefboxCommand::kSubgoal, "SUBGOAL", true},
    {RefboxCommand::kRepair, "REPAIR", true},
    {RefboxCommand::kRepairEnd, "REPAIR_END", true},
    {RefboxCommand::kYellowCard, "YELLOW_CARD", true},
    {RefboxCommand::kDoubleYellow, "DOUBLE_YELLOW", true},
    {RefboxCommand::kRedCard, "RED_CARD", true},
    {RefboxCommand::kSubstitution, "SUBSTITUTION", true},
    {RefboxCommand::kIsAlive, "IS_ALIVE", true},
    {RefboxCommand::kEndPart, "END_PART", false},
    {RefboxCommand::kTestmodeOn, "TESTMODE_ON", false},
    {RefboxCommand::kTestmodeOff, "TESTMODE_OFF", false},
}};

std::vector<std::string> CommandNames() {
  std::vector<std::string> names;
  for (const auto& c : kCommands) names.push_back(c.name);
  return names;
}

// What a situation may hold: a team fields at most 11 robots in the largest league we model, and
// a camera's detections are bounded like the robot link's lists (kMaxSeenRobots).
constexpr std::size_t kMaxTeam = 16;
constexpr std::size_t kMaxOpponents = 32;
constexpr double kMaxAbsTheta = 4 * 3.14159265358979323846;  // two turns either way
constexpr double kMaxRobotSpeed = 10;                        // m/s per axis; MSL robots do 4-5
constexpr double kMaxBallSpeed = 50;                         // m/s per axis; a hard kick is 12
constexpr double kMaxTimeS = 1e7;                            // about 116 days

const Json* ArrayAt(const JsonObject& o, const std::string& key, std::size_t max,
                    const std::string& what) {
  const Json* v = o.Find(key);
  if (!v) return nullptr;
  if (!v->is_array()) o.Fail(key, "expected an array, got " + JsonTypeName(*v));
  if (v->size() > max)
    o.Fail(key, std::to_string(v->size()) + " " + what + " are more than the " +
                    std::to_string(max) + " a situation may hold");
  return v;
}

void CheckOnArena(const JsonObject& o, const sdk::Field& field, sdk::Vec2 p) {
  // A position well outside the walls is a unit mistake (cm for m) or garbage.
  const double slack = 2.0;
  if (std::abs(p.x) > field.half_length() + field.border_m + slack ||
      std::abs(p.y) > field.half_width() + field.border_m + slack) {
    o.Fail("x", "position (" + FormatNumber(p.x) + ", " + FormatNumber(p.y) +
                    ") m is outside the field and its border (metres expected)");
  }
}

}  // namespace

const char* ToString(sdk::RefboxCommand command) {
  for (const auto& c : kCommands)
    if (c.command == command) return c.name;
  return "UNKNOWN";
}

std::optional<sdk::RefboxCommand> RefboxCommandFromString(const std::string& name) {
  if (name == "GAME_OVER") return RefboxCommand::kGameOver;
  for (const auto& c : kCommands)
    if (name == c.name) return c.command;
  return std::nullopt;
}

bool IsTeamCommand(sdk::RefboxCommand command) {
  for (const auto& c : kCommands)
    if (c.command == command) return c.team;
  return false;
}

const char* ToString(sdk::TeamSide side) {
  switch (side) {
    case sdk::TeamSide::kOurs:
      return "ours";
    case sdk::TeamSide::kTheirs:
      return "theirs";
    case sdk::TeamSide::kBoth:
      return "both";
  }
  return "both";
}

sdk::Field FieldFromJson(const JsonObject& o) {
  sdk::Field f;
  f.length_m = o.Number("length_m", f.length_m, 4, 60);
  f.width_m = o.Number("width_m", f.width_m, 3, 40);
  f.border_m = o.Number("border_m", f.border_m, 0, 5);
  f.goal_width_m = o.Number("goal_width_m", f.goal_width_m, 0.2, f.width_m);
  f.goal_depth_m = o.Number("goal_depth_m", f.goal_depth_m, 0, 3);
  f.penalty_area_length_m =
      o.Number("penalty_area_length_m", f.penalty_area_length_m, 0, f.length_m / 2);
  f.penalty_area_width_m = o.Number("penalty_area_width_m", f.penalty_area_width_m, 0, f.width_m);
  f.goal_area_length_m = o.Number("goal_area_length_m", f.goal_area_length_m, 0, f.length_m / 2);
  f.goal_area_width_m = o.Number("goal_area_width_m", f.goal_area_width_m, 0, f.width_m);
  f.centre_circle_radius_m =
      o.Number("centre_circle_radius_m", f.centre_circle_radius_m, 0, f.width_m / 2);
  f.penalty_mark_distance_m =
      o.Number("penalty_mark_distance_m", f.penalty_mark_distance_m, 0, f.length_m / 2);
  f.line_width_m = o.Number("line_width_m", f.line_width_m, 0, 0.5);
  o.Finish();
  return f;
}

Json FieldToJson(const sdk::Field& f) {
  return Json{{"length_m", f.length_m},
              {"width_m", f.width_m},
              {"border_m", f.border_m},
              {"goal_width_m", f.goal_width_m},
              {"goal_depth_m", f.goal_depth_m},
              {"penalty_area_length_m", f.penalty_area_length_m},
              {"penalty_area_width_m", f.penalty_area_width_m},
              {"goal_area_length_m", f.goal_area_length_m},
              {"goal_area_width_m", f.goal_area_width_m},
              {"centre_circle_radius_m", f.centre_circle_radius_m},
              {"penalty_mark_distance_m", f.penalty_mark_distance_m},
              {"line_width_m", f.line_width_m}};
}

sdk::World WorldFromSituation(const Json& json, const std::string& file, const sdk::Field& field) {
  JsonObject o(json, file, "");
  sdk::World w;
  w.time_s = o.Number("time", 0.0, 0.0, kMaxTimeS);
  static const Json kNone = Json::array();
  const Json* team_json = ArrayAt(o, "team", kMaxTeam, "robots");
  const Json& team = team_json ? *team_json : kNone;
  bool any_keeper_flag = false;
  for (std::size_t i = 0; i < team.size(); ++i) {
    JsonObject r(team[i], file, JoinPointer("/team", i));
    sdk::TeamRobot robot;
    robot.id = r.Integer("id", 0, 1, 99);
    if (!r.Has("id")) r.Fail("id", "missing required key 'id'");
    robot.pose = {r.Number("x"), r.Number("y"),
                  r.Number("theta", 0.0, -kMaxAbsTheta, kMaxAbsTheta)};
    robot.velocity = {r.Number("vx", 0.0, -kMaxRobotSpeed, kMaxRobotSpeed),
                      r.Number("vy", 0.0, -kMaxRobotSpeed, kMaxRobotSpeed)};
    if (const Json* gk = r.Find("goalkeeper")) {
      if (!gk->is_boolean())
        r.Fail("goalkeeper", "expected true or false, got " + JsonTypeName(*gk));
      robot.goalkeeper = gk->get<bool>();
      any_keeper_flag = true;
    }
    CheckOnArena(r, field, robot.pose.position());
    r.Finish();
    if (w.IndexOf(robot.id) >= 0)
      JsonFail(file, JoinPointer(JoinPointer("/team", i), "id"),
               "robot id " + std::to_string(robot.id) + " appears twice");
    w.team.push_back(robot);
  }
  if (!any_keeper_flag)
    for (auto& r : w.team) r.goalkeeper = (r.id == 1);

  const Json* opps_json = ArrayAt(o, "opponents", kMaxOpponents, "opponents");
  const Json& opps = opps_json ? *opps_json : kNone;
  for (std::size_t i = 0; i < opps.size(); ++i) {
    JsonObject r(opps[i], file, JoinPointer("/opponents", i));
    sdk::Opponent opp;
    opp.position = {r.Number("x"), r.Number("y")};
    opp.velocity = {r.Number("vx", 0.0, -kMaxRobotSpeed, kMaxRobotSpeed),
                    r.Number("vy", 0.0, -kMaxRobotSpeed, kMaxRobotSpeed)};
    opp.confidence = r.Number("confidence", 1.0, 0.0, 1.0);
    CheckOnArena(r, field, opp.position);
    r.Finish();
    w.opponents.push_back(opp);
  }

  if (const Json* b = o.Find("ball"); b && !b->is_null()) {
    JsonObject bo(*b, file, "/ball");
    w.ball.position = {bo.Number("x"), bo.Number("y")};
    w.ball.velocity = {bo.Number("vx", 0.0, -kMaxBallSpeed, kMaxBallSpeed),
                       bo.Number("vy", 0.0, -kMaxBallSpeed, kMaxBallSpeed)};
    w.ball.z_m = bo.Number("z", 0.0, 0.0, 20.0);
    w.ball.confidence = bo.Number("confidence", 1.0, 0.0, 1.0);
    w.ball.known = bo.Bool("known", true);
    CheckOnArena(bo, field, w.ball.position);
    if (const Json* owner = bo.Find("owner"); owner && !owner->is_null()) {
      if (owner->is_string()) {
        if (owner->get<std::string>() != "opponent")
          bo.Fail("owner", "expected one of our robot ids, \"opponent\" or null, got \"" +
                               owner->get<std::string>() + "\"");
        w.ball.owner = sdk::BallOwner::kOpponent;
      } else if (owner->is_number_integer()) {
        // Compared as the 64-bit value it is: 4294967298 must not read as robot 2.
        const auto id64 = owner->get<std::int64_t>();
        const int id = id64 >= 1 && id64 <= 99 ? static_cast<int>(id64) : -1;
        const int index = id < 0 ? -1 : w.IndexOf(id);
        if (index < 0) bo.Fail("owner", "robot " + owner->dump() + " is not in /team");
        w.ball.owner = sdk::BallOwner::kOurs;
        w.ball.owner_id = id;
        w.team[static_cast<std::size_t>(index)].holds_ball = true;
      } else {
        bo.Fail("owner",
                "expected one of our robot ids, \"opponent\" or null, got " + JsonTypeName(*owner));
      }
    }
    bo.Finish();
  } else {
    w.ball.known = false;
    w.ball.confidence = 0;
  }

  if (const Json* rb = o.Find("refbox"); rb && !rb->is_null()) {
    JsonObject ro(*rb, file, "/refbox");
    const std::string name = ro.String("command");
    auto cmd = RefboxCommandFromString(name);
    if (!cmd)
      ro.Fail("command",
              "unknown RefBox command '" + name + "'" + DidYouMean(name, CommandNames()));
    w.game.command = *cmd;
    const std::string team = ro.String("team", IsTeamCommand(*cmd) ? "" : "both");
    if (team == "ours")
      w.game.team = sdk::TeamSide::kOurs;
    else if (team == "theirs")
      w.game.team = sdk::TeamSide::kTheirs;
    else if (team == "both" && !IsTeamCommand(*cmd))
      w.game.team = sdk::TeamSide::kBoth;
    else if (team.empty())
      ro.Fail("team",
              std::string("the command ") + name + " needs \"team\": \"ours\" or \"theirs\"");
    else
      ro.Fail("team", "expected \"ours\" or \"theirs\", got \"" + team + "\"");
    w.game.score_ours = ro.Integer("score_ours", 0, 0, 999);
    w.game.score_theirs = ro.Integer("score_theirs", 0, 0, 999);
    ro.Finish();
  }
  o.Finish();
  return w;
}

Json SituationToJson(const sdk::World& w) {
  Json j;
  j["time"] = w.time_s;
  j["team"] = Json::array();
  for (const auto& r : w.team) {
    Json rj{{"id", r.id}, {"x", r.pose.x}, {"y", r.pose.y}, {"theta", r.pose.theta}};
    if (r.velocity.x != 0 || r.velocity.y != 0) {
      rj["vx"] = r.velocity.x;
      rj["vy"] = r.velocity.y;
    }
    rj["goalkeeper"] = r.goalkeeper;
    j["team"].push_back(rj);
  }
  j["opponents"] = Json::array();
  for (const auto& o : w.opponents) {
    Json oj{{"x", o.position.x}, {"y", o.position.y}};
    if (o.velocity.x != 0 || o.velocity.y != 0) {
      oj["vx"] = o.velocity.x;
      oj["vy"] = o.velocity.y;
    }
    if (o.confidence != 1) oj["confidence"] = o.confidence;
    j["opponents"].push_back(oj);
  }
  Json b{{"x", w.ball.position.x}, {"y", w.ball.position.y}};
  if (w.ball.velocity.x != 0 || w.ball.velocity.y != 0) {
    b["vx"] = w.ball.velocity.x;
    b["vy"] = w.ball.velocity.y;
  }
  if (w.ball.z_m != 0) b["z"] = w.ball.z_m;
  b["confidence"] = w.ball.confidence;
  b["known"] = w.ball.known;
  switch (w.ball.owner) {
    case sdk::BallOwner::kNone:
      b["owner"] = nullptr;
      break;
    case sdk::BallOwner::kOurs:
      b["owner"] = w.ball.owner_id;
      break;
    case sdk::BallOwner::kOpponent:
      b["owner"] = "opponent";
      break;
  }
  j["ball"] = b;
  Json rb{{"command", ToString(w.game.command)}};
  if (w.game.team != sdk::TeamSide::kBoth) rb["team"] = ToString(w.game.team);
  rb["score_ours"] = w.game.score_ours;
  rb["score_theirs"] = w.game.score_theirs;
  j["refbox"] = rb;
  return j;
}

}  // namespace pbs
