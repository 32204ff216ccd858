#include "pbs/core/decision_diff.h"

#include <algorithm>
#include <map>

#include "pbs/core/json.h"

namespace pbs {

const nlohmann::json& DecisionMember(const nlohmann::json& decision, const char* key) {
  static const nlohmann::json kNull;
  if (!decision.is_object()) return kNull;
  auto it = decision.find(key);
  return it == decision.end() ? kNull : *it;
}

namespace {

const nlohmann::json& Member(const nlohmann::json& j, const char* key) {
  return DecisionMember(j, key);
}

std::map<int, nlohmann::json> RobotsById(const nlohmann::json& decision) {
  std::map<int, nlohmann::json> out;
  const nlohmann::json& robots = Member(decision, "robots");
  if (!robots.is_array()) return out;
  for (const auto& r : robots)
    if (r.is_object() && r.contains("id") && r["id"].is_number_integer())
      out[r["id"].get<int>()] = r;
  return out;
}

std::string LeafOf(const nlohmann::json& decision) {
  const nlohmann::json& leaf = Member(Member(decision, "game_tree"), "leaf");
  return leaf.is_string() ? leaf.get<std::string>() : leaf.dump();
}

}  // namespace

DecisionDiff DiffDecisions(const std::string& recorded_text, const std::string& fresh_text) {
  DecisionDiff diff;
  nlohmann::json recorded, fresh;
  if (!TryParseJson(recorded_text, recorded) || !TryParseJson(fresh_text, fresh)) {
    if (recorded_text != fresh_text) diff.other_keys.push_back("(not JSON)");
    return diff;
  }
  diff.game_leaf_recorded = LeafOf(recorded);
  diff.game_leaf_fresh = LeafOf(fresh);
  diff.game_leaf_changed = diff.game_leaf_recorded != diff.game_leaf_fresh;
  diff.play_changed = Member(recorded, "play") != Member(fresh, "play");
  const auto a = RobotsById(recorded), b = RobotsById(fresh);
  std::vector<int> ids;
  for (const auto& [id, _] : a) ids.push_back(id);
  for (const auto& [id, _] : b)
    if (!a.count(id)) ids.push_back(id);
  std::sort(ids.begin(), ids.end());
  for (const int id : ids) {
    DecisionDiff::Robot r;
    r.id = id;
    auto ia = a.find(id), ib = b.find(id);
    r.recorded = ia == a.end() ? nlohmann::json() : ia->second;
    r.fresh = ib == b.end() ? nlohmann::json() : ib->second;
    if (r.recorded == r.fresh) continue;
    for (const char* key : {"skill", "args", "target", "player_state"})
      if (Member(r.recorded, key) != Member(r.fresh, key)) r.changed.push_back(key);
    if (r.changed.empty()) r.changed.push_back("other");
    diff.robots.push_back(std::move(r));
  }
  std::vector<std::string> keys;
  for (const auto& [k, _] : recorded.items()) keys.push_back(k);
  for (const auto& [k, _] : fresh.items())
    if (!recorded.contains(k)) keys.push_back(k);
  for (const std::string& k : keys) {
    if (k == "timing_us" || k == "robots" || k == "play" || k == "game_tree") continue;
    if (Member(recorded, k.c_str()) != Member(fresh, k.c_str())) diff.other_keys.push_back(k);
  }
  // The game tree's path and skills count with its leaf.
  if (!diff.game_leaf_changed && Member(recorded, "game_tree") != Member(fresh, "game_tree"))
    diff.other_keys.push_back("game_tree");
  return diff;
}

Json DiffToJson(const DecisionDiff& diff) {
  Json robots = Json::array();
  for (const auto& r : diff.robots) {
    Json rj{{"id", r.id}, {"changed", r.changed}};
    for (const char* key : {"skill", "args", "target"}) {
      if (std::find(r.changed.begin(), r.changed.end(), key) == r.changed.end()) continue;
      rj[key] = {{"recorded", Json::parse(Member(r.recorded, key).dump())},
                 {"now", Json::parse(Member(r.fresh, key).dump())}};
    }
    robots.push_back(std::move(rj));
  }
  Json j{{"game_leaf_changed", diff.game_leaf_changed}};
  if (diff.game_leaf_changed)
    j["game_leaf"] = {{"recorded", diff.game_leaf_recorded}, {"now", diff.game_leaf_fresh}};
  j["play_changed"] = diff.play_changed;
  j["robots"] = robots;
  j["other"] = diff.other_keys;
  return j;
}

}  // namespace pbs
