#include "pbs/sim/referee.h"

#include <algorithm>
#include <cmath>

#include "pbs/core/error.h"
#include "pbs/core/game_state.h"

namespace pbs::sim {

using sdk::RefboxCommand;

Referee::Referee(const RefereeConfig& config, const SimConfig& world)
    : cfg_(config), world_(world) {
  if (!(cfg_.duration_s > 0)) throw Error("referee: the match duration must be positive");
  if (cfg_.half_s <= 0) cfg_.half_s = cfg_.duration_s / 2;
  if (cfg_.half_s > cfg_.duration_s) cfg_.half_s = cfg_.duration_s;
  if (cfg_.restart_delay_s < 0 || cfg_.goal_pause_s < 0 || cfg_.set_piece_radius_m < 0 ||
      cfg_.idle_drop_s < 0 || cfg_.drop_inset_m < 0)
    throw Error("referee: delays and the set-piece radius must not be negative");
  if (cfg_.first_kickoff_team != 0 && cfg_.first_kickoff_team != 1)
    throw Error("referee: the first kickoff team must be 0 or 1");
  kickoff_team_ = cfg_.first_kickoff_team;
}

void Referee::Call(double t, RefboxCommand c, int team, std::vector<RefereeCall>& out) {
  out.push_back({t, c, team});
}

void Referee::Kickoff(SimWorld& world, int team, std::vector<RefereeCall>& out) {
  const double t = world.State().time_s;
  world.Reset(KickoffPositions(world.config(), team));
  SetPiece(world, RefboxCommand::kKickoff, team, {0, 0}, out);
  (void)t;
}

void Referee::SetPiece(SimWorld& world, RefboxCommand c, int team, sdk::Vec2 ball,
                       std::vector<RefereeCall>& out) {
  const double t = world.State().time_s;
  world.PlaceBall({ball.x, ball.y, 0});
  Call(t, c, team, out);
  set_piece_team_ = team;
  set_piece_ball_ = ball;
  phase_ = Phase::kWaitStart;
  phase_until_s_ = t + cfg_.restart_delay_s;
}

Referee::Restart Referee::RestartFor(const OutEvent& out) const {
  const double hl = world_.field.half_length(), hw = world_.field.half_width();
  const double r = world_.ball_radius_m;
  Restart restart;
  if (out.line == OutLine::kSideLine) {
    // The team that did not touch it last throws in, on the line where it left.
    restart.command = RefboxCommand::kThrowin;
    restart.team = out.last_touch_team < 0 ? (out.where.x > 0 ? 1 : 0) : 1 - out.last_touch_team;
    restart.ball = {std::clamp(out.where.x, -hl + 0.5, hl - 0.5),
                    out.where.y > 0 ? hw - r : -hw + r};
    return restart;
  }
  // Over a goal line: the goal at positive x is team 1's. Its defender touched it last: corner
  // for the attacker, on that side; else a goal kick for the defender.
  const int defender = out.where.x > 0 ? 1 : 0;
  const double sx = out.where.x > 0 ? 1.0 : -1.0;
  if (out.last_touch_team == defender) {
    restart.command = RefboxCommand::kCorner;
    restart.team = 1 - defender;
    restart.ball = {sx * (hl - cfg_.corner_inset_m),
                    (out.where.y >= 0 ? 1.0 : -1.0) * (hw - cfg_.corner_inset_m)};
  } else {
    restart.command = RefboxCommand::kGoalkick;
    restart.team = defender;
    restart.ball = {sx * (hl - cfg_.goal_kick_distance_m), 0};
  }
  return restart;
}

sdk::Vec2 Referee::DropSpot(sdk::Vec2 ball) const {
  const double x = world_.field.half_length() - cfg_.drop_inset_m;
  const double y = world_.field.half_width() - cfg_.drop_inset_m;
  return {std::clamp(ball.x, -x, x), std::clamp(ball.y, -y, y)};
}

void Referee::ClearRadius(SimWorld& world) {
  if (cfg_.set_piece_radius_m <= 0 || set_piece_team_ < 0) return;
  const int other = 1 - set_piece_team_;
  const SimState& s = world.State();
  const double hl = world_.field.half_length() + world_.field.border_m - world_.robot_radius_m;
  const double hw = world_.field.half_width() + world_.field.border_m - world_.robot_radius_m;
  for (int id = 1; id <= kRobotsPerTeam; ++id) {
    const SimRobotState& r = s.robot(other, id);
    sdk::Vec2 d = r.pose.position() - set_piece_ball_;
    const double dist = d.Norm();
    if (dist >= cfg_.set_piece_radius_m) continue;
    // Out along the line from the ball; towards its own goal when it stands on the ball.
    if (dist < 1e-6) d = {other == 0 ? -1.0 : 1.0, 0};
    sdk::Vec2 p = set_piece_ball_ + d * (cfg_.set_piece_radius_m / d.Norm());
    if (std::abs(p.x) > hl || std::abs(p.y) > hw) {
      // Pushed into a wall: go the other way round, towards its own goal.
      p = set_piece_ball_ +
          sdk::Vec2{other == 0 ? -cfg_.set_piece_radius_m : cfg_.set_piece_radius_m, 0};
      p.x = std::clamp(p.x, -hl, hl);
    }
    world.PlaceRobot(other, id, {p.x, p.y, r.pose.theta});
  }
}

void Referee::Manual(SimWorld& world, const RefereeCall& call, std::vector<RefereeCall>& out) {
  if (phase_ == Phase::kOver) return;
  const SimState& s = world.State();
  const double t = s.time_s;
  const RefboxCommand c = call.command;
  Call(t, c, call.team, out);
  switch (c) {
    case RefboxCommand::kStart:
      if (phase_ == Phase::kBefore) return;  // the first Update starts the match as usual
      ClearRadius(world);
      set_piece_team_ = -1;
      phase_ = Phase::kPlaying;
      goals_seen_ = s.last_goal.count;
      outs_seen_ = s.last_out.count;
      last_touch_change_s_ = t;
      last_touch_team_ = s.ball.last_touch_team;
      last_touch_id_ = s.ball.last_touch_id;
      return;
    case RefboxCommand::kGoal:
      if (call.team == 0 || call.team == 1) ++score_[static_cast<std::size_t>(call.team)];
      break;
    case RefboxCommand::kEndGame:
    case RefboxCommand::kGameOver:
      phase_ = Phase::kOver;
      return;
    case RefboxCommand::kStop:
    case RefboxCommand::kPark:
      break;
    default:
      if (!IsSetPiece(c)) return;  // informational (halves, welcome, ...): the game goes on
      // A set piece where the ball lies; a kickoff on the centre spot. Nobody takes a dropped ball.
      set_piece_ball_ = c == RefboxCommand::kKickoff ? sdk::Vec2{0, 0} : s.ball.position.xy();
      if (c == RefboxCommand::kKickoff) world.PlaceBall({0, 0, 0});
      set_piece_team_ = c == RefboxCommand::kDropBall ? -1 : call.team;
      break;
  }
  if (phase_ != Phase::kBefore) phase_ = Phase::kManual;
}

void Referee::Update(SimWorld& world, std::vector<RefereeCall>& out) {
  const SimState& s = world.State();
  const double t = s.time_s;
  const double end_of_half = half_ == 1 ? cfg_.half_s : cfg_.duration_s;
  switch (phase_) {
    case Phase::kOver:
      return;
    case Phase::kBefore:
      half_ = 1;
      Call(t, RefboxCommand::kFirstHalf, -1, out);
      goals_seen_ = s.last_goal.count;
      outs_seen_ = s.last_out.count;
      Kickoff(world, kickoff_team_, out);
      return;
    default:
      break;
  }
  if (t >= end_of_half - 1e-9) {
    Call(t, RefboxCommand::kStop, -1, out);
    if (half_ == 1 && cfg_.half_s < cfg_.duration_s) {
      Call(t, RefboxCommand::kHalfTime, -1, out);
      half_ = 2;
      Call(t, RefboxCommand::kSecondHalf, -1, out);
      kickoff_team_ = 1 - cfg_.first_kickoff_team;
      goals_seen_ = world.State().last_goal.count;
      outs_seen_ = world.State().last_out.count;
      Kickoff(world, kickoff_team_, out);
    } else {
      Call(t, RefboxCommand::kEndGame, -1, out);
      phase_ = Phase::kOver;
    }
    return;
  }
  if (phase_ == Phase::kManual) {
    goals_seen_ = s.last_goal.count;  // a person referees: nothing is called until START
    outs_seen_ = s.last_out.count;
    return;
  }
  if (s.last_goal.count != goals_seen_) {
    goals_seen_ = s.last_goal.count;
    outs_seen_ = s.last_out.count;  // a goal may also count as out of play: one call
    if (phase_ == Phase::kPlaying) {
      const int scorer = s.last_goal.scoring_team;
      ++score_[static_cast<std::size_t>(scorer)];
      Call(t, RefboxCommand::kStop, -1, out);
      Call(t, RefboxCommand::kGoal, scorer, out);
      kickoff_team_ = 1 - scorer;
      phase_ = Phase::kGoalPause;
      phase_until_s_ = t + cfg_.goal_pause_s;
      return;
    }
    // Pushed into a goal while the robots position themselves: no goal (play has not
    // restarted); the ball goes back on its spot, like a ball pushed out during the wait.
    if (phase_ == Phase::kWaitStart) {
      world.PlaceBall({set_piece_ball_.x, set_piece_ball_.y, 0});
      return;
    }
  }
  if (s.last_out.count != outs_seen_) {
    outs_seen_ = s.last_out.count;
    if (phase_ == Phase::kPlaying) {
      const Restart r = RestartFor(s.last_out);
      Call(t, RefboxCommand::kStop, -1, out);
      counts_[r.command == RefboxCommand::kThrowin  ? 0
              : r.command == RefboxCommand::kCorner ? 1
                                                    : 2]++;
      SetPiece(world, r.command, r.team, r.ball, out);
      return;
    }
    // Out while waiting (a robot pushed the placed ball away): put it back.
    if (phase_ == Phase::kWaitStart) world.PlaceBall({set_piece_ball_.x, set_piece_ball_.y, 0});
  }
  switch (phase_) {
    case Phase::kGoalPause:
      if (t >= phase_until_s_) Kickoff(world, kickoff_team_, out);
      break;
    case Phase::kWaitStart:
      if (t >= phase_until_s_) {
        ClearRadius(world);
        Call(t, RefboxCommand::kStart, -1, out);
        phase_ = Phase::kPlaying;
        last_touch_change_s_ = t;
        last_touch_team_ = s.ball.last_touch_team;
        last_touch_id_ = s.ball.last_touch_id;
      }
      break;
    case Phase::kPlaying:
      if (s.ball.last_touch_team != last_touch_team_ || s.ball.last_touch_id != last_touch_id_ ||
          s.ball.holder_team >= 0) {
        last_touch_team_ = s.ball.last_touch_team;
        last_touch_id_ = s.ball.last_touch_id;
        last_touch_change_s_ = t;
      } else if (cfg_.idle_drop_s > 0 && t - last_touch_change_s_ >= cfg_.idle_drop_s) {
        // Nobody plays the ball (stuck in a corner, say): a dropped ball where it lies, but
        // inside the field lines (never in a goal or against a wall).
        Call(t, RefboxCommand::kStop, -1, out);
        ++counts_[3];
        SetPiece(world, RefboxCommand::kDropBall, -1, DropSpot(s.ball.position.xy()), out);
        set_piece_team_ = -1;
      }
      break;
    default:
      break;
  }
}

}  // namespace pbs::sim
