#include "pbs/core/refbox/world_state.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "pbs/core/json.h"

namespace pbs::refbox {

namespace {

constexpr double kHuge = 1e9;  // "no upper bound" for CheckNumber

void AppendNumber(std::string* out, double v) {
  if (!std::isfinite(v)) v = 0;  // JSON has no NaN; a world state must stay parseable
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  if (std::string_view(buf) == "-0.000") {
    out->append("0.000");
    return;
  }
  out->append(buf);
}

void AppendString(std::string* out, std::string_view s) {
  out->push_back('"');
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out->push_back('\\');
      out->push_back(ch);
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out->append(buf);
    } else {
      out->push_back(ch);
    }
  }
  out->push_back('"');
}

void AppendArray(std::string* out, std::initializer_list<double> values) {
  out->push_back('[');
  bool first = true;
  for (const double v : values) {
    if (!first) out->push_back(',');
    first = false;
    AppendNumber(out, v);
  }
  out->push_back(']');
}

std::string Plural(std::size_t n, const char* what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

// Each check returns "" or the problem, prefixed by the JSON pointer.
std::string CheckNumberArray(const Json& o, const std::string& ptr, const char* key,
                             std::size_t n) {
  const std::string p = JoinPointer(ptr, key);
  const auto it = o.find(key);
  if (it == o.end()) return p + ": missing";
  if (!it->is_array())
    return p + ": expected an array of " + Plural(n, "number") + ", got " + JsonTypeName(*it);
  if (it->size() != n)
    return p + ": expected an array of " + Plural(n, "number") + ", got an array of " +
           std::to_string(it->size());
  for (std::size_t i = 0; i < n; ++i)
    if (!(*it)[i].is_number())
      return JoinPointer(p, i) + ": expected a number, got " + JsonTypeName((*it)[i]);
  return "";
}

std::string CheckNumber(const Json& o, const std::string& ptr, const char* key, double min,
                        double max, bool integer) {
  const std::string p = JoinPointer(ptr, key);
  const auto it = o.find(key);
  if (it == o.end()) return p + ": missing";
  if (integer ? !it->is_number_integer() : !it->is_number())
    return p + ": expected " + (integer ? "an integer" : "a number") + ", got " +
           (it->is_number() ? "a fraction" : JsonTypeName(*it));
  const double v = it->get<double>();
  if (max >= kHuge && v < min)
    return p + ": expected >= " + FormatNumber(min) + ", got " + FormatNumber(v);
  if (v < min || v > max)
    return p + ": " + FormatNumber(v) + " is outside [" + FormatNumber(min) + ", " +
           FormatNumber(max) + "]";
  return "";
}

std::string CheckString(const Json& o, const std::string& ptr, const char* key) {
  const std::string p = JoinPointer(ptr, key);
  const auto it = o.find(key);
  if (it == o.end()) return p + ": missing";
  if (!it->is_string()) return p + ": expected a string, got " + JsonTypeName(*it);
  return "";
}

template <typename Check>
std::string CheckArrayOf(const Json& j, const char* key, Check check) {
  const std::string p = JoinPointer("", key);
  const auto it = j.find(key);
  if (it == j.end()) return p + ": missing";
  if (!it->is_array()) return p + ": expected an array, got " + JsonTypeName(*it);
  for (std::size_t i = 0; i < it->size(); ++i) {
    const Json& item = (*it)[i];
    const std::string ip = JoinPointer(p, i);
    if (!item.is_object()) return ip + ": expected an object, got " + JsonTypeName(item);
    std::string why = check(item, ip);
    if (!why.empty()) return why;
  }
  return "";
}

}  // namespace

std::string BuildWorldStateMessage(const WorldStateInput& in, double age_ms) {
  std::string s;
  s.reserve(256 + 256 * in.world.team.size() + 128 * in.world.opponents.size());
  s.append("{\"type\":\"worldstate\",\"teamName\":");
  AppendString(&s, in.team_name);
  s.append(",\"intention\":");
  AppendString(&s, in.intention);
  s.append(",\"ageMs\":");
  s.append(std::to_string(static_cast<long long>(std::llround(std::max(0.0, age_ms)))));
  s.append(",\"robots\":[");
  bool first = true;
  for (const auto& r : in.world.team) {
    const RobotIntent* intent = nullptr;
    for (const auto& i : in.robots)
      if (i.id == r.id) intent = &i;
    const sdk::Pose target = intent ? intent->target : r.pose;
    if (!first) s.push_back(',');
    first = false;
    s.append("{\"id\":").append(std::to_string(r.id)).append(",\"pose\":");
    AppendArray(&s, {r.pose.x, r.pose.y, r.pose.theta});
    s.append(",\"targetPose\":");
    AppendArray(&s, {target.x, target.y, target.theta});
    s.append(",\"velocity\":");
    AppendArray(&s, {r.velocity.x, r.velocity.y, intent ? intent->omega_rad_s : 0.0});
    s.append(",\"intention\":");
    AppendString(&s, intent ? intent->intention : "");
    s.append(",\"batteryLevel\":");
    AppendNumber(&s, intent ? intent->battery_pct : 0.0);
    s.append(",\"ballEngaged\":").append(r.holds_ball ? "1" : "0").append("}");
  }
  s.append("],\"balls\":[");
  const sdk::Ball& b = in.world.ball;
  if (b.known) {
    s.append("{\"position\":");
    AppendArray(&s, {b.position.x, b.position.y, b.z_m});
    s.append(",\"velocity\":");
    AppendArray(&s, {b.velocity.x, b.velocity.y, 0.0});
    s.append(",\"confidence\":");
    AppendNumber(&s, std::clamp(b.confidence, 0.0, 1.0));
    s.append("}");
  }
  s.append("],\"obstacles\":[");
  first = true;
  for (const auto& o : in.world.opponents) {
    if (!first) s.push_back(',');
    first = false;
    s.append("{\"position\":");
    AppendArray(&s, {o.position.x, o.position.y});
    s.append(",\"velocity\":");
    AppendArray(&s, {o.velocity.x, o.velocity.y});
    s.append(",\"radius\":");
    AppendNumber(&s, in.obstacle_radius_m);
    s.append(",\"confidence\":");
    AppendNumber(&s, std::clamp(o.confidence, 0.0, 1.0));
    s.append("}");
  }
  s.append("]}");
  return s;
}

std::string ValidateWorldState(std::string_view text) {
  Json j;
  JsonParseError error;
  if (!TryParseJson(text, j, &error))
    return error.kind == JsonParseError::Kind::kSyntax ? std::string("not JSON")
           : error.pointer.empty()                     ? error.message
                                                       : error.pointer + ": " + error.message;
  if (!j.is_object()) return "expected a JSON object, got " + JsonTypeName(j);
  if (std::string why = CheckString(j, "", "type"); !why.empty()) return why;
  if (j["type"] != "worldstate")
    return "/type: expected \"worldstate\", got \"" + j["type"].get<std::string>() + "\"";
  for (const char* key : {"teamName", "intention"})
    if (std::string why = CheckString(j, "", key); !why.empty()) return why;
  if (std::string why = CheckNumber(j, "", "ageMs", 0, kHuge, true); !why.empty()) return why;
  std::string why = CheckArrayOf(j, "robots", [](const Json& r, const std::string& p) {
    std::string w = CheckNumber(r, p, "id", 0, 99, true);
    for (const char* key : {"pose", "targetPose", "velocity"})
      if (w.empty()) w = CheckNumberArray(r, p, key, 3);
    if (w.empty()) w = CheckString(r, p, "intention");
    if (w.empty()) w = CheckNumber(r, p, "batteryLevel", 0, 100, false);
    if (w.empty()) w = CheckNumber(r, p, "ballEngaged", 0, 1, true);
    return w;
  });
  if (!why.empty()) return why;
  why = CheckArrayOf(j, "balls", [](const Json& b, const std::string& p) {
    std::string w = CheckNumberArray(b, p, "position", 3);
    if (w.empty()) w = CheckNumberArray(b, p, "velocity", 3);
    if (w.empty()) w = CheckNumber(b, p, "confidence", 0, 1, false);
    return w;
  });
  if (!why.empty()) return why;
  return CheckArrayOf(j, "obstacles", [](const Json& o, const std::string& p) {
    std::string w = CheckNumberArray(o, p, "position", 2);
    if (w.empty()) w = CheckNumberArray(o, p, "velocity", 2);
    if (w.empty()) w = CheckNumber(o, p, "radius", 0, kHuge, false);
    if (w.empty()) w = CheckNumber(o, p, "confidence", 0, 1, false);
    return w;
  });
}

bool SendSchedule::Due(double now_s) {
  if (!started_) {
    started_ = true;
    next_s_ = now_s + period_s_;
    return true;
  }
  if (now_s < next_s_) return false;
  next_s_ += period_s_;
  // Woke more than a period late: restart from now rather than send a burst to catch up.
  if (next_s_ <= now_s) next_s_ = now_s + period_s_;
  return true;
}

}  // namespace pbs::refbox
