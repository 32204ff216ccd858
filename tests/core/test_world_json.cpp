#include "pbs/core/error.h"
#include "pbs/core/world_json.h"
#include "test_util.h"

namespace pbs {
namespace {

const char* kSituation = R"({
  "team":      [{"id": 1, "x": -10.5, "y": 0.0, "theta": 0.0}, {"id": 2, "x": -3.0, "y": 1.0, "theta": 0.5}],
  "opponents": [{"x": 2.0, "y": -1.0}],
  "ball":      {"x": -2.8, "y": 1.0, "owner": 2},
  "refbox":    {"command": "KICKOFF", "team": "ours"}
})";

TEST(Situation, ReadsTheSpecExample) {
  const sdk::World w = WorldFromSituation(Json::parse(kSituation), "s.json");
  ASSERT_EQ(w.team.size(), 2u);
  EXPECT_TRUE(w.team[0].goalkeeper);
  EXPECT_FALSE(w.team[1].goalkeeper);
  EXPECT_TRUE(w.team[1].holds_ball);
  EXPECT_DOUBLE_EQ(w.team[1].pose.theta, 0.5);
  EXPECT_EQ(w.ball.owner, sdk::BallOwner::kOurs);
  EXPECT_EQ(w.ball.owner_id, 2);
  ASSERT_EQ(w.opponents.size(), 1u);
  EXPECT_EQ(w.game.command, sdk::RefboxCommand::kKickoff);
  EXPECT_EQ(w.game.team, sdk::TeamSide::kOurs);
}

TEST(Situation, RoundTrips) {
  const sdk::World w = WorldFromSituation(Json::parse(kSituation), "s.json");
  const sdk::World back = WorldFromSituation(SituationToJson(w), "back.json");
  EXPECT_EQ(SituationToJson(back), SituationToJson(w));
  EXPECT_EQ(back.team[1].pose, w.team[1].pose);
  EXPECT_EQ(back.game.team, sdk::TeamSide::kOurs);
}

TEST(Situation, OpponentOwnerAndFreeBall) {
  auto w = WorldFromSituation(
      Json::parse(
          R"({"team": [{"id": 3, "x": 0, "y": 0}], "ball": {"x": 1, "y": 1, "owner": "opponent"}})"),
      "s");
  EXPECT_EQ(w.ball.owner, sdk::BallOwner::kOpponent);
  w = WorldFromSituation(
      Json::parse(
          R"({"team": [{"id": 3, "x": 0, "y": 0}], "ball": {"x": 1, "y": 1, "owner": null}})"),
      "s");
  EXPECT_EQ(w.ball.owner, sdk::BallOwner::kNone);
  w = WorldFromSituation(Json::parse(R"({"team": [{"id": 3, "x": 0, "y": 0}]})"), "s");
  EXPECT_FALSE(w.ball.known);
}

TEST(Situation, BadInputIsNamed) {
  auto bad = [](const char* text) { return WorldFromSituation(Json::parse(text), "s.json"); };
  EXPECT_THROW_MSG(
      bad(R"({"team": [{"id": 2, "x": 0, "y": 0}], "ball": {"x": 0, "y": 0, "owner": 7}})"), Error,
      "^s\\.json: /ball/owner: robot 7 is not in /team$");
  EXPECT_THROW_MSG(
      bad(R"({"team": [{"id": 2, "x": 350, "y": 0}]})"), Error,
      "^s\\.json: /team/0/x: position \\(350, 0\\) m is outside the field and its border");
  EXPECT_THROW_MSG(bad(R"({"team": [{"id": 2, "x": 0, "y": 0}, {"id": 2, "x": 1, "y": 0}]})"),
                   Error, "/team/1/id: robot id 2 appears twice");
  EXPECT_THROW_MSG(
      bad(R"({"team": [], "refbox": {"command": "KIKOFF"}})"), Error,
      "/refbox/command: unknown RefBox command 'KIKOFF' \\(did you mean 'KICKOFF'\\?\\)");
  EXPECT_THROW_MSG(bad(R"({"team": [], "refbox": {"command": "CORNER"}})"), Error,
                   "/refbox/team: the command CORNER needs \"team\": \"ours\" or \"theirs\"");
  EXPECT_THROW_MSG(bad(R"({"team": [{"id": 2, "x": 0, "y": 0, "heading": 1}]})"), Error,
                   "/team/0/heading: unknown key 'heading'");
  EXPECT_THROW_MSG(bad(R"({"team": [{"id": 2, "x": "0", "y": 0}]})"), Error,
                   "/team/0/x: expected a number, got string");
  EXPECT_THROW_MSG(bad(R"({"team": [], "ball": {"x": 0, "y": 0, "owner": "them"}})"), Error,
                   "/ball/owner: expected one of our robot ids, \"opponent\" or null");
}

TEST(Refbox, EveryCommandNameRoundTrips) {
  for (int i = 0; i <= static_cast<int>(sdk::RefboxCommand::kTestmodeOff); ++i) {
    const auto c = static_cast<sdk::RefboxCommand>(i);
    EXPECT_EQ(RefboxCommandFromString(ToString(c)), c) << ToString(c);
  }
  EXPECT_EQ(RefboxCommandFromString("GAME_OVER"), sdk::RefboxCommand::kGameOver);
  EXPECT_FALSE(RefboxCommandFromString("NOPE").has_value());
}

TEST(Field, DefaultsAreMslAndOverridesStrict) {
  const sdk::Field f = FieldFromJson(JsonObject(Json::object(), "f", ""));
  EXPECT_DOUBLE_EQ(f.length_m, 22);
  EXPECT_DOUBLE_EQ(f.width_m, 14);
  EXPECT_DOUBLE_EQ(f.border_m, 1);
  EXPECT_DOUBLE_EQ(f.goal_width_m, 2);
  EXPECT_EQ(f.their_goal(), (sdk::Vec2{11, 0}));
  EXPECT_EQ(f.our_goal(), (sdk::Vec2{-11, 0}));
  const Json j = FieldToJson(f);
  EXPECT_DOUBLE_EQ(FieldFromJson(JsonObject(j, "f", "")).penalty_area_width_m, 6.5);
  EXPECT_THROW_MSG(
      FieldFromJson(JsonObject(Json::parse(R"({"lenght_m": 20})"), "f.json", "/field")), Error,
      "f\\.json: /field/lenght_m: unknown key 'lenght_m' \\(did you mean 'length_m'\\?\\)");
}

}  // namespace
}  // namespace pbs
