// The play generator (seed 7.5-7.7): edge weights (eq 7.4), the A* search and its tie-break, the
// best play and the alternative against an exhaustive search over every simple path.
#include <cmath>
#include <limits>
#include <random>

#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/play.h"
#include "pbs/core/play_json.h"
#include "pbs/core/plugin_host.h"
#include "test_util.h"

namespace pbs {
namespace {

using sdk::kGoalNode;

// The exhaustive reference: every simple path from `start` to `goal`, ordered by (total weight
// summed in path order, number of actions, lexicographic node sequence). `skip_first` >= 0
// only admits paths whose first action goes elsewhere.
struct Best {
  std::vector<int> path;
  double cost = std::numeric_limits<double>::infinity();
};

void Enumerate(const std::vector<double>& w, int n, int goal, std::vector<int>& path,
               std::vector<char>& used, double cost, int skip_first, Best& best) {
  const int u = path.back();
  for (int v = 0; v < n; ++v) {
    if (v == u || used[static_cast<std::size_t>(v)]) continue;
    if (path.size() == 1 && v == skip_first) continue;
    const double c = cost + w[static_cast<std::size_t>(u * n + v)];
    path.push_back(v);
    if (v == goal) {
      const bool better =
          c < best.cost ||
          (c == best.cost && (path.size() < best.path.size() ||
                              (path.size() == best.path.size() && path < best.path)));
      if (better) {
        best.cost = c;
        best.path = path;
      }
    } else {
      used[static_cast<std::size_t>(v)] = 1;
      Enumerate(w, n, goal, path, used, c, skip_first, best);
      used[static_cast<std::size_t>(v)] = 0;
    }
    path.pop_back();
  }
}

Best Exhaustive(const std::vector<double>& w, int n, int start, int goal, int skip_first = -1) {
  Best best;
  std::vector<int> path{start};
  std::vector<char> used(static_cast<std::size_t>(n), 0);
  used[static_cast<std::size_t>(start)] = 1;
  Enumerate(w, n, goal, path, used, 0, skip_first, best);
  return best;
}

std::vector<int> ToNodes(const std::vector<int>& summary_path, int team_size) {
  std::vector<int> out;
  for (int v : summary_path) out.push_back(v == kGoalNode ? team_size : v);
  return out;
}

PlayFormulas DefaultFormulas() {
  static PluginHost* host = [] {
    auto* h = new PluginHost;
    h->AddStaticPlugins();
    return h;
  }();
  return CreatePlayFormulas(*host, StrategyConfig{});
}

sdk::World RandomWorld(std::mt19937& rng, int team, int opponents, bool holder = true) {
  const sdk::Field field;
  std::uniform_real_distribution<double> x(-field.half_length(), field.half_length());
  std::uniform_real_distribution<double> y(-field.half_width(), field.half_width());
  sdk::World w;
  for (int i = 0; i < team; ++i) {
    sdk::TeamRobot r;
    r.id = i + 1;
    r.goalkeeper = i == 0;
    r.pose = {x(rng), y(rng), 0};
    w.team.push_back(r);
  }
  for (int i = 0; i < opponents; ++i) {
    sdk::Opponent o;
    o.position = {x(rng), y(rng)};
    w.opponents.push_back(o);
  }
  if (holder) {
    w.ball.owner = sdk::BallOwner::kOurs;
    w.ball.owner_id = std::uniform_int_distribution<int>(1, team)(rng);
  }
  return w;
}

TEST(EdgeWeight, IsMinusLog10ClampedToZeroAndOneHundred) {
  EXPECT_EQ(EdgeWeight(1.0), 0.0);
  EXPECT_FALSE(std::signbit(EdgeWeight(1.0)));  // no "-0" in the JSON
  EXPECT_DOUBLE_EQ(EdgeWeight(0.1), 1.0);
  EXPECT_DOUBLE_EQ(EdgeWeight(0.5), -std::log10(0.5));
  EXPECT_DOUBLE_EQ(EdgeWeight(1e-100), 100.0);
  EXPECT_EQ(EdgeWeight(1e-120), kMaxEdgeWeight);
  EXPECT_EQ(EdgeWeight(0.0), kMaxEdgeWeight);
  EXPECT_EQ(EdgeWeight(std::nan("")), kMaxEdgeWeight);
  EXPECT_EQ(EdgeWeight(1.5), 0.0);
}

TEST(PlaySearch, EqualWeightsPreferFewerActionsThenLowerIndices) {
  // Nodes 0, 1, 2 are robots, 3 the goal; start at 2. Exact binary fractions so sums tie exactly.
  constexpr double X = kMaxEdgeWeight;
  PlaySearch search;
  std::vector<int> path;
  // 2->0->goal and 2->1->goal both weigh 2 and the shot is blocked: the lower index wins.
  std::vector<double> w = {0, X, X, 1,  //
                           X, 0, X, 1,  //
                           1, 1, 0, X,  //
                           X, X, X, 0};
  EXPECT_EQ(search.Run(w, 4, 2, 3, path), 2.0);
  EXPECT_EQ(path, (std::vector<int>{2, 0, 3}));
  // 2->0->1->goal weighs 0.5 + 0.5 + 0.5 like 2->1->goal (1 + 0.5): fewer actions win.
  w = {0,   0.5, X, X,    //
       X,   0,   X, 0.5,  //
       0.5, 1,   0, X,    //
       X,   X,   X, 0};
  EXPECT_EQ(search.Run(w, 4, 2, 3, path), 1.5);
  EXPECT_EQ(path, (std::vector<int>{2, 1, 3}));
  // All edges free (probability 1 everywhere): the direct shot.
  w.assign(16, 0.0);
  EXPECT_EQ(search.Run(w, 4, 2, 3, path), 0.0);
  EXPECT_EQ(path, (std::vector<int>{2, 3}));
  // Everything blocked: the shot at 100 beats every longer path.
  w.assign(16, X);
  EXPECT_EQ(search.Run(w, 4, 0, 3, path), X);
  EXPECT_EQ(path, (std::vector<int>{0, 3}));
}

TEST(PlaySearch, MatchesExhaustiveSearchOnRandomMatricesWithTies) {
  // Weights drawn from a few exact values make ties common, so the tie-break is exercised.
  std::mt19937 rng(7);
  const double values[] = {0, 0.25, 0.5, 1, 2, kMaxEdgeWeight};
  std::uniform_int_distribution<int> pick(0, 5);
  PlaySearch search;
  std::vector<int> path;
  for (int round = 0; round < 2000; ++round) {
    const int n = 2 + round % 7;  // 1..7 robots plus the goal
    std::vector<double> w(static_cast<std::size_t>(n * n));
    for (auto& x : w) x = values[pick(rng)];
    // The goal anywhere in the matrix, not only last, so no rule depends on the index order.
    const int goal = (round / 7) % n;
    const int start = (goal + 1 + round % (n - 1)) % n;
    const double cost = search.Run(w, n, start, goal, path);
    const Best ref = Exhaustive(w, n, start, goal);
    ASSERT_EQ(path, ref.path) << "round " << round;
    ASSERT_EQ(cost, ref.cost) << "round " << round;
  }
}

class PlayRandom : public ::testing::TestWithParam<int> {};

TEST_P(PlayRandom, BestAndAlternativeEqualExhaustiveSearch) {
  const int team = GetParam();
  // Exhaustive search grows like (team - 1)!: fewer situations for the big teams.
  const int situations = team <= 8 ? 60 : (team == 9 ? 12 : (team == 10 ? 4 : 2));
  std::mt19937 rng(static_cast<unsigned>(1000 + team));
  PlayGenerator generator(DefaultFormulas());
  generator.set_goalkeeper_receives(true);  // every pair both ways (the search, not the rule)
  int alternatives_checked = 0;
  for (int s = 0; s < situations; ++s) {
    const int opponents = std::uniform_int_distribution<int>(0, 12)(rng);
    const sdk::World world = RandomWorld(rng, team, opponents);
    const sdk::PlaySummary& play = generator.Generate(world, sdk::Field{});
    const int n1 = team + 1;
    ASSERT_TRUE(play.has_play());
    ASSERT_EQ(play.holder, world.IndexOf(world.ball.owner_id));
    std::vector<double> w = play.edge_weight;
    // The default pass formula is symmetric: each pair scored once and mirrored.
    for (int i = 0; i < team; ++i)
      for (int j = 0; j < team; ++j) ASSERT_EQ(play.Edge(i, j), play.Edge(j, i));
    auto probability = [&](const std::vector<int>& nodes) {
      double p = 1;
      for (std::size_t i = 0; i + 1 < nodes.size(); ++i)
        p *= play.edge_probability[static_cast<std::size_t>(nodes[i] * n1 + nodes[i + 1])];
      return p;
    };

    const Best best = Exhaustive(w, n1, play.holder, team);
    ASSERT_EQ(ToNodes(play.path, team), best.path) << "team " << team << " situation " << s;
    EXPECT_DOUBLE_EQ(play.weight, best.cost);
    EXPECT_DOUBLE_EQ(play.probability, probability(best.path));
    if (best.cost < kMaxEdgeWeight) {
      EXPECT_NEAR(play.probability, std::pow(10.0, -best.cost), 1e-12);
    }

    // The alternative, by its definition: the best path with the best play's first action at 100.
    std::vector<double> w_alt = w;
    w_alt[static_cast<std::size_t>(best.path[0] * n1 + best.path[1])] = kMaxEdgeWeight;
    const Best alt = Exhaustive(w_alt, n1, play.holder, team);
    ASSERT_EQ(ToNodes(play.alternative, team), alt.path) << "team " << team << " situation " << s;
    EXPECT_DOUBLE_EQ(play.alternative_weight, alt.cost);
    EXPECT_DOUBLE_EQ(play.alternative_probability, probability(alt.path));

    // Whenever some play that starts differently is worth more than a blocked first action,
    // the alternative starts differently.
    const Best other = Exhaustive(w, n1, play.holder, team, best.path[1]);
    if (other.cost < kMaxEdgeWeight) {
      ++alternatives_checked;
      EXPECT_NE(play.alternative[1], play.path[1]) << "team " << team << " situation " << s;
      EXPECT_EQ(ToNodes(play.alternative, team), other.path);
    }
  }
  EXPECT_GT(alternatives_checked, 0);
}

INSTANTIATE_TEST_SUITE_P(TeamSizes, PlayRandom, ::testing::Range(2, 12));

sdk::World Situation(std::vector<sdk::Vec2> team, std::vector<sdk::Vec2> opponents, int holder_id);

// A formula that is not symmetric: passes forward (+x) are easy, backward ones hard. The graph
// must be directed and searched from the holder outwards.
class ForwardPass : public sdk::Formula {
 public:
  double Probability(const sdk::ActionQuery& q, const sdk::Params&,
                     std::vector<sdk::Influence>*) const override {
    return q.to.x > q.from.x ? 0.9 : 0.01;
  }
};

TEST(PlayGenerator, AsymmetricPassFormulaIsScoredInBothDirections) {
  PlayFormulas f = DefaultFormulas();
  f.pass.name = "forward_pass";
  f.pass.formula = std::make_shared<ForwardPass>();
  f.pass.params = sdk::Params();
  PlayGenerator generator(std::move(f));
  EXPECT_FALSE(generator.pass_symmetric());
  std::mt19937 rng(99);
  for (int s = 0; s < 50; ++s) {
    const sdk::World world = RandomWorld(rng, 6, 5);
    const sdk::PlaySummary& play = generator.Generate(world, sdk::Field{});
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        if (i == j) continue;
        if (world.team[static_cast<std::size_t>(j)].goalkeeper) {
          EXPECT_EQ(play.Edge(i, j), 0) << "nobody passes to a goalkeeper";
          continue;
        }
        const bool forward = world.team[static_cast<std::size_t>(j)].pose.x >
                             world.team[static_cast<std::size_t>(i)].pose.x;
        EXPECT_EQ(play.Edge(i, j), forward ? 0.9 : 0.01);
      }
    }
    const Best best = Exhaustive(play.edge_weight, 7, play.holder, 6);
    EXPECT_EQ(ToNodes(play.path, 6), best.path);
  }
  // The decision lists each pair once, with the reverse direction alongside (robot 1 keeps goal:
  // here it receives too).
  generator.set_goalkeeper_receives(true);
  const sdk::World world = Situation({{0, 0}, {5, 0}}, {}, 1);
  generator.Generate(world, sdk::Field{});
  const Json edges = EdgesToJson(generator, world, false);
  ASSERT_EQ(edges.size(), 3u);
  EXPECT_EQ(edges[0]["from"], 1);
  EXPECT_EQ(edges[0]["probability"], 0.9);
  EXPECT_EQ(edges[0]["reverse_probability"], 0.01);
  EXPECT_EQ(edges[0]["reverse_weight"], 2.0);
  EXPECT_FALSE(edges[2].contains("reverse_probability"));  // shots have one direction
}

sdk::World Situation(std::vector<sdk::Vec2> team, std::vector<sdk::Vec2> opponents, int holder_id) {
  sdk::World w;
  for (std::size_t i = 0; i < team.size(); ++i) {
    sdk::TeamRobot r;
    r.id = static_cast<int>(i) + 1;
    r.goalkeeper = i == 0;
    r.pose = {team[i].x, team[i].y, 0};
    w.team.push_back(r);
  }
  for (auto p : opponents) w.opponents.push_back({p, {}, 1});
  if (holder_id > 0) {
    w.ball.owner = sdk::BallOwner::kOurs;
    w.ball.owner_id = holder_id;
  }
  return w;
}

TEST(PlayGenerator, RefusesMissingFormulae) {
  PlayFormulas f = DefaultFormulas();
  f.goal.formula.reset();
  EXPECT_THROW_MSG(PlayGenerator{f}, Error, "play generator: no goal formula was given");
  f = DefaultFormulas();
  f.pass.formula.reset();
  EXPECT_THROW_MSG(PlayGenerator{f}, Error, "play generator: no pass formula was given");
}

TEST(PlayGenerator, NoHolderGivesNoPlayButStillTheEdges) {
  PlayGenerator generator(DefaultFormulas());
  sdk::World w = Situation({{-10, 0}, {0, 0}, {5, 1}}, {{2, -3}}, 0);
  const sdk::PlaySummary& none = generator.Generate(w, sdk::Field{});
  EXPECT_FALSE(none.has_play());
  EXPECT_EQ(none.holder, -1);
  EXPECT_TRUE(none.alternative.empty());
  EXPECT_EQ(none.edge_probability.size(), 16u);
  EXPECT_DOUBLE_EQ(none.Edge(1, 2),
                   std::exp(-(std::hypot(5, 1) - 5) * (std::hypot(5, 1) - 5) / 128));
  w.ball.owner = sdk::BallOwner::kOpponent;
  EXPECT_FALSE(generator.Generate(w, sdk::Field{}).has_play());
  // An empty team is a valid world too.
  EXPECT_FALSE(generator.Generate(sdk::World{}, sdk::Field{}).has_play());
}

TEST(PlayGenerator, LoneRobotShootsAndItsAlternativeIsTheSameShot) {
  PlayGenerator generator(DefaultFormulas());
  const sdk::PlaySummary& play = generator.Generate(Situation({{6, 0}}, {}, 1), sdk::Field{});
  EXPECT_EQ(play.path, (std::vector<int>{0, kGoalNode}));
  EXPECT_DOUBLE_EQ(play.probability, 1.0);
  EXPECT_EQ(play.alternative, (std::vector<int>{0, kGoalNode}));
  EXPECT_DOUBLE_EQ(play.alternative_probability, 1.0);  // the real probability of the path
  EXPECT_DOUBLE_EQ(play.alternative_weight, kMaxEdgeWeight);
}

TEST(PlayGenerator, NoPassToTheGoalkeeperUnlessItReceives) {
  PlayGenerator generator(DefaultFormulas());
  // Robot 2 deep in our half, its direct passes forward blocked, the keeper free 5 m away.
  const sdk::World w = Situation({{-8, 4}, {-8, -1}, {-3, -1}, {1, -1}, {6, 0}},
                                 {{-5.5, -1}, {-2, -1.2}, {-6, 1.5}, {-2, 3}, {2, 2}, {8, 1}}, 2);
  const sdk::PlaySummary& play = generator.Generate(w, sdk::Field{});
  ASSERT_TRUE(play.has_play());
  EXPECT_EQ(play.path.front(), 1);
  EXPECT_NE(play.path[1], 0) << "the goalkeeper only Defends: nobody passes to it";
  for (int i = 1; i < 5; ++i) EXPECT_EQ(play.Edge(i, 0), 0) << i;
  EXPECT_GT(play.Edge(0, 1), 0) << "the goalkeeper still passes";
  EXPECT_EQ(ToNodes(play.path, 5), Exhaustive(play.edge_weight, 6, 1, 5).path);
  // A keeper that receives is a pass target like any robot: here the best play goes through it.
  generator.set_goalkeeper_receives(true);
  const sdk::PlaySummary& through = generator.Generate(w, sdk::Field{});
  EXPECT_EQ(ToNodes(through.path, 5), Exhaustive(through.edge_weight, 6, 1, 5).path);
  EXPECT_EQ(through.path[1], 0);
}

// The opponents' play is our play seen from their side: the same search on the world turned by
// half a turn (their robots as our team, ours as the obstacles) gives the same edges and path.
TEST(PlayGenerator, OpponentsPlayIsOurPlayFromTheirSide) {
  PlayGenerator theirs(DefaultFormulas()), mirror(DefaultFormulas());
  mirror.set_goalkeeper_receives(true);  // which opponent keeps goal is not known
  std::mt19937 rng(7);
  for (int s = 0; s < 40; ++s) {
    sdk::World w = RandomWorld(rng, 5, 5, /*holder=*/false);
    for (sdk::TeamRobot& r : w.team) r.goalkeeper = false;  // ours keeps out of their shots only
    w.ball.known = true;
    w.ball.owner = s % 2 ? sdk::BallOwner::kOpponent : sdk::BallOwner::kNone;
    w.ball.position = w.opponents[static_cast<std::size_t>(s % 5)].position + sdk::Vec2{0.1, 0};
    const sdk::PlaySummary& play = theirs.GenerateOpponents(w, sdk::Field{});
    ASSERT_TRUE(play.has_play()) << s;
    EXPECT_EQ(play.holder, s % 5) << "the opponent nearest the ball";
    sdk::World turned;
    for (std::size_t i = 0; i < w.opponents.size(); ++i) {
      sdk::TeamRobot r;
      r.id = static_cast<int>(i) + 1;
      r.pose = {-w.opponents[i].position.x, -w.opponents[i].position.y, 0};
      turned.team.push_back(r);
    }
    for (const sdk::TeamRobot& r : w.team) {
      sdk::Opponent o;
      o.position = {-r.pose.x, -r.pose.y};
      turned.opponents.push_back(o);
    }
    turned.ball.owner = sdk::BallOwner::kOurs;
    turned.ball.owner_id = play.holder + 1;
    const sdk::PlaySummary& ours = mirror.Generate(turned, sdk::Field{});
    ASSERT_EQ(play.edge_probability.size(), ours.edge_probability.size());
    for (std::size_t e = 0; e < ours.edge_probability.size(); ++e)
      EXPECT_NEAR(play.edge_probability[e], ours.edge_probability[e], 1e-12) << s << " " << e;
    EXPECT_EQ(ToNodes(play.path, 5), Exhaustive(play.edge_weight, 6, play.holder, 5).path);
  }
}

// The shipped shot formula scores nothing behind the shooter (goal_open_angle looks at the +x
// goal): their shots at our goal are scored from their side, so they are not all impossible.
TEST(PlayGenerator, OpponentsShotsAtOurGoalAreScoredFromTheirSide) {
  static PluginHost* host = [] {
    auto* h = new PluginHost;
    h->AddStaticPlugins();
    return h;
  }();
  StrategyConfig c;
  c.goal_formula = "goal_open_angle";
  PlayGenerator generator(CreatePlayFormulas(*host, c));
  sdk::World w = Situation({{-10.5, 0}, {2, 3}}, {{-5, 1}, {3, -2}}, 0);
  w.ball.known = true;
  w.ball.owner = sdk::BallOwner::kOpponent;
  w.ball.position = {-4.8, 1};
  const sdk::PlaySummary& play = generator.GenerateOpponents(w, sdk::Field{});
  ASSERT_TRUE(play.has_play());
  EXPECT_EQ(play.path, (std::vector<int>{0, kGoalNode}));
  EXPECT_GT(play.Edge(0, kGoalNode), 0.5) << "6 m out, nobody of ours but the keeper between";
  EXPECT_GT(play.Edge(1, kGoalNode), 0) << "14 m out, still a chance";
}

TEST(PlayGenerator, OpponentsHaveNoPlayWhileTheBallIsOursOrUnknown) {
  PlayGenerator generator(DefaultFormulas());
  sdk::World w = Situation({{-10, 0}, {0, 0}}, {{2, -3}, {-4, 1}}, 2);
  w.ball.known = true;
  EXPECT_FALSE(generator.GenerateOpponents(w, sdk::Field{}).has_play());
  w.ball.owner = sdk::BallOwner::kNone;
  w.ball.known = false;
  EXPECT_FALSE(generator.GenerateOpponents(w, sdk::Field{}).has_play());
  w.ball.known = true;
  w.ball.position = {-3.5, 1};
  const sdk::PlaySummary& loose = generator.GenerateOpponents(w, sdk::Field{});
  ASSERT_TRUE(loose.has_play());
  EXPECT_EQ(loose.holder, 1);
  EXPECT_EQ(loose.path.back(), kGoalNode);
  // No opponents, no play.
  w.opponents.clear();
  EXPECT_FALSE(generator.GenerateOpponents(w, sdk::Field{}).has_play());
}

// Their holder's shot at our goal blocked by our robots, an unmarked opponent beside our goal:
// their most probable play passes to it. Our goalkeeper, on the line of that opponent's shot,
// does not count against it: it stands against the ball, not against a shooter still to come.
TEST(PlayGenerator, OpponentsPassAroundAShotWeBlock) {
  PlayGenerator generator(DefaultFormulas());
  sdk::World w =
      Situation({{-10.5, 0}, {-7.5, 0}, {-7.5, 0.4}, {-7.5, -0.4}}, {{-4, 0}, {-8.5, 4}}, 0);
  w.ball.known = true;
  w.ball.owner = sdk::BallOwner::kOpponent;
  w.ball.position = {-3.8, 0};
  const sdk::PlaySummary& play = generator.GenerateOpponents(w, sdk::Field{});
  ASSERT_TRUE(play.has_play());
  EXPECT_EQ(play.path, (std::vector<int>{0, 1, kGoalNode}));
  EXPECT_EQ(play.Edge(0, kGoalNode), 0) << "the holder's shot is blocked by our field robots";
  EXPECT_GT(play.Edge(1, kGoalNode), 0) << "our goalkeeper does not block their shots";
  EXPECT_GT(play.Edge(0, 1), 0.5);
}

TEST(PlayGenerator, BigTeamsAndCrowdsWork) {
  PlayGenerator generator(DefaultFormulas());
  std::mt19937 rng(5);
  for (int team : {1, 11, 16}) {
    const sdk::World w = RandomWorld(rng, team, 30);
    const sdk::PlaySummary& play = generator.Generate(w, sdk::Field{});
    ASSERT_TRUE(play.has_play());
    EXPECT_EQ(play.path.back(), kGoalNode);
    EXPECT_EQ(play.team_size, team);
    EXPECT_EQ(play.edge_weight.size(), static_cast<std::size_t>((team + 1) * (team + 1)));
  }
}

TEST(PlayGenerator, ExplainReportsTheOpponentsOfOneEdge) {
  PlayGenerator generator(DefaultFormulas());
  generator.Generate(Situation({{0, 0}, {5, 0}}, {{2, 0.7}, {-3, 0}, {9, 0.2}}, 1), sdk::Field{});
  std::vector<sdk::Influence> why;
  EXPECT_DOUBLE_EQ(generator.Explain(0, 1, &why), 0.7);
  ASSERT_EQ(why.size(), 1u);
  EXPECT_EQ(why[0].opponent, 0);
  why.clear();
  // Robot 2 at (5, 0) shoots at (11, 0): the opponent at (9, 0.2) blocks.
  EXPECT_EQ(generator.Explain(1, kGoalNode, &why), 0.0);
  ASSERT_EQ(why.size(), 1u);
  EXPECT_EQ(why[0].opponent, 2);
  EXPECT_EQ(why[0].factor, 0.0);
}

}  // namespace
}  // namespace pbs
