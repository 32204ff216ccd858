// A hand-built situation for tree and condition tests: world, play summary, ball history, and
// the plugin host with the built-ins linked statically.
#pragma once

#include <string>
#include <vector>

#include "pbs/core/plugin_host.h"
#include "pbs/core/trees.h"
#include "pbs/sdk/condition.h"

namespace pbs::test {

/// The built-in base maps' names (the maps themselves are not needed to load a tree).
inline std::vector<std::string> BuiltinMapNames() {
  return {"centre_field",
          "circle_field",
          "distance",
          "dribble_radius",
          "forward_field",
          "ideal_goal",
          "ideal_pass",
          "opponents_circle",
          "opponents_cone",
          "outside_field",
          "radius_with_ball",
          "teammates",
          "zone"};
}

inline std::string SourceTree(const std::string& name) {
  return std::string(PBS_SOURCE_DIR) + "/trees/" + name;
}

/// Team index 0 is the goalkeeper (id 1); field robots are ids 2.. at the given positions.
struct Scene {
  sdk::World world;
  sdk::Field field;
  sdk::PlaySummary play;
  sdk::BallHistory history;
  std::vector<int> covering;
  double time_s = 100;

  explicit Scene(std::vector<sdk::Vec2> field_robots = {{-3, 1}, {0, 2}, {2, -2}, {4, 3}}) {
    sdk::TeamRobot keeper;
    keeper.id = 1;
    keeper.goalkeeper = true;
    keeper.pose = {-10.5, 0, 0};
    world.team.push_back(keeper);
    for (std::size_t i = 0; i < field_robots.size(); ++i) {
      sdk::TeamRobot r;
      r.id = static_cast<int>(i) + 2;
      r.pose = {field_robots[i].x, field_robots[i].y, 0};
      world.team.push_back(r);
    }
    world.time_s = time_s;
    world.ball.position = {8, -5};
    world.ball.known = true;
    world.ball.confidence = 1;
    play.team_size = static_cast<int>(world.team.size());
    play.edge_probability.assign(
        static_cast<std::size_t>((play.team_size + 1) * (play.team_size + 1)), 0.0);
    covering.assign(world.team.size(), -1);
  }

  void SetEdge(int from, int to, double p) {
    const int n1 = play.team_size + 1;
    const int f = from == sdk::kGoalNode ? play.team_size : from;
    const int t = to == sdk::kGoalNode ? play.team_size : to;
    play.edge_probability[static_cast<std::size_t>(f * n1 + t)] = p;
  }
  /// Team index `i` holds the ball, with the given best play (team indices, kGoalNode last).
  void GiveBall(int i, std::vector<int> path = {}, std::vector<int> alternative = {}) {
    world.ball.owner = sdk::BallOwner::kOurs;
    world.ball.owner_id = world.team[static_cast<std::size_t>(i)].id;
    world.team[static_cast<std::size_t>(i)].holds_ball = true;
    world.ball.position =
        world.team[static_cast<std::size_t>(i)].pose.position() + sdk::Vec2{0.35, 0};
    history.last_owned_s = time_s;
    history.last_owner = sdk::BallOwner::kOurs;
    play.holder = i;
    play.path = path.empty() ? std::vector<int>{i, sdk::kGoalNode} : std::move(path);
    play.alternative = std::move(alternative);
  }
  void OpponentBall(sdk::Vec2 at) {
    world.opponents.push_back({at, {}, 1});
    world.ball.position = at + sdk::Vec2{-0.3, 0};
    world.ball.owner = sdk::BallOwner::kOpponent;
    history.last_owned_s = time_s;
    history.last_owner = sdk::BallOwner::kOpponent;
  }
  /// Our robot `kicker` kicked `dt_s` ago towards `target`; the ball is now at `at`, moving.
  void Kicked(int kicker, sdk::Vec2 target, double dt_s, sdk::Vec2 at, sdk::Vec2 velocity,
              bool shot = false) {
    world.ball.owner = sdk::BallOwner::kNone;
    world.ball.owner_id = -1;
    world.ball.position = at;
    world.ball.velocity = velocity;
    history.last_owned_s = time_s - dt_s;
    history.last_owner = sdk::BallOwner::kOurs;
    history.last_kick_s = time_s - dt_s;
    history.kick_target = target;
    history.kick_was_shot = shot;
    history.kicker = kicker;
  }
  sdk::ConditionContext Ctx(int robot = -1) const {
    sdk::ConditionContext c;
    c.world = &world;
    c.field = &field;
    c.play = &play;
    c.history = &history;
    c.robot_index = robot;
    c.time_s = time_s;
    c.covering = &covering;
    return c;
  }
  void Advance(double dt_s) {
    time_s += dt_s;
    world.time_s = time_s;
  }
};

/// A host with every built-in plugin linked into the test executable.
inline PluginHost& StaticHost() {
  static PluginHost* host = [] {
    auto* h = new PluginHost();
    h->AddStaticPlugins();
    return h;
  }();
  return *host;
}

inline TreeOptions Options() {
  return TreeOptions{&StaticHost(), BuiltinMapNames(), nullptr, nullptr};
}

}  // namespace pbs::test
