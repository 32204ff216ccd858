#include "pbs/core/error.h"
#include "pbs/core/json.h"
#include "test_util.h"

namespace pbs {
namespace {

TEST(Json, SyntaxErrorNamesFileLineAndColumn) {
  EXPECT_THROW_MSG(ParseJson("{\n  \"a\": 1,\n  \"b\" 2\n}", "x.json"), Error,
                   "^x\\.json:3:7: not valid JSON: ");
}

TEST(Json, MissingFileIsNamed) {
  EXPECT_THROW_MSG(LoadJsonFile("/no/such/file.json"), Error,
                   "^/no/such/file\\.json: cannot open: No such file");
}

TEST(JsonObject, UnknownKeySuggestsNearMiss) {
  const Json j = Json::parse(R"({"radius_m": 1, "radus": 2})");
  JsonObject o(j, "f.json", "/maps/0");
  EXPECT_EQ(o.Number("radius_m"), 1);
  EXPECT_THROW_MSG(
      o.Finish(), Error,
      "^f\\.json: /maps/0/radus: unknown key 'radus' \\(did you mean 'radius_m'\\?\\)");
}

TEST(JsonObject, UnknownKeyWithoutNearMissListsExpected) {
  const Json j = Json::parse(R"({"a": 1, "zzzzzzzz": 2})");
  JsonObject o(j, "f.json", "");
  o.Number("a");
  EXPECT_THROW_MSG(o.Finish(), Error, "/zzzzzzzz: unknown key 'zzzzzzzz'; expected one of: a$");
}

TEST(JsonObject, WrongTypeAndRange) {
  const Json j = Json::parse(R"({"n": "five", "r": 12, "b": 1, "i": 1.5, "o": [1]})");
  JsonObject o(j, "f.json", "");
  EXPECT_THROW_MSG(o.Number("n"), Error, "^f\\.json: /n: expected a number, got string$");
  EXPECT_THROW_MSG(o.Number("r", 0, 0, 10), Error,
                   "^f\\.json: /r: 12 is out of range \\[0, 10\\]$");
  EXPECT_THROW_MSG(o.Bool("b", false), Error, "/b: expected true or false, got number");
  EXPECT_THROW_MSG(o.Integer("i"), Error, "/i: expected an integer, got 1.5");
  EXPECT_THROW_MSG(o.Object("o"), Error, "/o: expected an object, got array");
  EXPECT_THROW_MSG(o.String("missing"), Error, "^f\\.json: /: missing required key 'missing'$");
}

TEST(JsonObject, PointerEscapesSlashAndTilde) {
  EXPECT_EQ(JoinPointer("/a", "b/c~d"), "/a/b~1c~0d");
  EXPECT_EQ(JoinPointer("/a", 3), "/a/3");
}

TEST(NearMiss, OnlyPlausibleTypos) {
  EXPECT_EQ(NearMiss("opponnets", {"opponents", "teammates"}), "opponents");
  EXPECT_EQ(NearMiss("xyz", {"opponents", "teammates"}), "");
  EXPECT_EQ(DidYouMean("--jsn", {"--json", "--config"}), " (did you mean '--json'?)");
}

}  // namespace
}  // namespace pbs
