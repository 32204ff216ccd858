#include "pbs/gui/json_view.h"

namespace pbs::gui {
namespace {

const Json kNull;

const Json& At(const Json& j, const char* key) {
  if (!j.is_object()) return kNull;
  const auto it = j.find(key);
  return it == j.end() ? kNull : *it;
}
double Num(const Json& j, const char* key, double otherwise = 0) {
  const Json& v = At(j, key);
  return v.is_number() ? v.get<double>() : otherwise;
}
std::string Str(const Json& j, const char* key) {
  const Json& v = At(j, key);
  return v.is_string() ? v.get<std::string>() : "";
}
std::vector<std::string> Strings(const Json& v) {
  std::vector<std::string> out;
  if (v.is_array())
    for (const Json& s : v)
      if (s.is_string()) out.push_back(s.get<std::string>());
  return out;
}
std::optional<sdk::Vec2> Point(const Json& v) {
  if (v.is_array() && v.size() >= 2 && v[0].is_number() && v[1].is_number())
    return sdk::Vec2{v[0].get<double>(), v[1].get<double>()};
  if (v.is_object() && At(v, "x").is_number() && At(v, "y").is_number())
    return sdk::Vec2{Num(v, "x"), Num(v, "y")};
  return std::nullopt;
}

}  // namespace

DecisionView::DecisionView(const Json& d) {
  time_s_ = Num(d, "time");
  phase_ = Str(d, "phase");
  const Json& refbox = At(d, "refbox");
  refbox_command_ = Str(refbox, "command");
  refbox_team_ = Str(refbox, "team");
  const Json& world = At(d, "world");
  if (At(world, "team").is_array())
    for (const Json& r : At(world, "team")) {
      RobotView v;
      v.id = static_cast<int>(Num(r, "id"));
      v.position = {Num(r, "x"), Num(r, "y")};
      v.theta = Num(r, "theta");
      v.goalkeeper = At(r, "goalkeeper").is_boolean() && At(r, "goalkeeper").get<bool>();
      team_.push_back(v);
    }
  if (At(world, "opponents").is_array())
    for (const Json& o : At(world, "opponents")) opponents_.push_back({Num(o, "x"), Num(o, "y")});
  const Json& ball = At(world, "ball");
  if (ball.is_object() && (!At(ball, "known").is_boolean() || At(ball, "known").get<bool>()))
    ball_ = Point(ball);
  if (At(d, "robots").is_array())
    for (const Json& r : At(d, "robots")) {
      const int id = static_cast<int>(Num(r, "id"));
      RobotView* v = nullptr;
      for (RobotView& t : team_)
        if (t.id == id) v = &t;
      if (!v) continue;
      v->skill = Str(r, "skill");
      v->skill_id = static_cast<int>(Num(r, "skill_id", -1));
      const Json& args = At(r, "args");
      if (args.is_array())
        for (std::size_t i = 0; i < args.size() && i < v->args.size(); ++i)
          v->args[i] = args[i].is_number() ? args[i].get<double>() : 0;
      v->player_state = Str(r, "player_state");
      v->player_path = Strings(At(r, "player_path"));
      v->target = Point(At(r, "target"));
      v->zone = Str(r, "zone");
    }
  if (At(d, "edges").is_array())
    for (const Json& e : At(d, "edges")) {
      EdgeView v;
      v.from = static_cast<int>(Num(e, "from"));
      const Json& to = At(e, "to");
      v.to_goal = to.is_string() && to.get<std::string>() == "goal";
      v.to = to.is_number() ? to.get<int>() : 0;
      v.probability = Num(e, "probability");
      if (At(e, "influences").is_array())
        for (const Json& i : At(e, "influences"))
          v.influences.push_back({static_cast<int>(Num(i, "opponent", -1)), Num(i, "distance_m"),
                                  Num(i, "factor", 1)});
      edges_.push_back(std::move(v));
    }
  const Json& play = At(d, "play");
  if (At(play, "path").is_array())
    for (const Json& n : At(play, "path")) {
      if (n.is_number()) play_path_.push_back(n.get<int>());
      if (n.is_string() && n.get<std::string>() == "goal") play_goal_ = true;
    }
  play_probability_ = Num(play, "probability");
  const Json& game = At(d, "game_tree");
  game_leaf_ = Str(game, "leaf");
  game_path_ = Strings(At(game, "path"));
  game_skills_ = Strings(At(game, "skills"));
}

const RobotView* DecisionView::robot(int id) const {
  for (const RobotView& r : team_)
    if (r.id == id) return &r;
  return nullptr;
}

std::optional<sdk::Vec2> DecisionView::RobotPosition(int id) const {
  const RobotView* r = robot(id);
  return r ? std::optional<sdk::Vec2>(r->position) : std::nullopt;
}

std::vector<sdk::Vec2> DecisionView::PlayPoints(const sdk::Field& field) const {
  std::vector<sdk::Vec2> out;
  for (int id : play_path_)
    if (auto p = RobotPosition(id)) out.push_back(*p);
  if (play_goal_ && !out.empty()) out.push_back({field.half_length(), 0});
  return out;
}

std::vector<InfluenceView> DecisionView::InfluencesOn(std::size_t segment) const {
  if (segment >= play_path_.size()) return {};
  const int from = play_path_[segment];
  const bool goal = segment + 1 >= play_path_.size();
  const int to = goal ? 0 : play_path_[segment + 1];
  for (const EdgeView& e : edges_) {
    if (goal) {
      if (e.to_goal && e.from == from) return e.influences;
    } else if (!e.to_goal && ((e.from == from && e.to == to) || (e.from == to && e.to == from))) {
      return e.influences;
    }
  }
  return {};
}

}  // namespace pbs::gui
