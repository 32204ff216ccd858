#include "pbs/core/skill_registry.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include "pbs/core/error.h"
#include "pbs/core/json.h"
#include "pbs/core/plugin_faults.h"

namespace pbs {
namespace {

bool CamelCase(const std::string& name) {
  if (name.empty() || !std::isupper(static_cast<unsigned char>(name[0]))) return false;
  return std::all_of(name.begin(), name.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; });
}

std::string Where(const PluginInfo& info) {
  return "skill plugin '" + info.manifest.name + "' (" +
         (info.manifest.library.empty() ? std::string("built in") : info.manifest.library) + ")";
}

}  // namespace

void SkillRegistry::Check(const std::string& plugin, const sdk::SkillDecl& d) {
  auto fail = [&](const std::string& what) {
    throw Error(plugin + ": declares " + (d.name.empty() ? "a skill" : "skill '" + d.name + "'") +
                " " + what);
  };
  if (d.id < 0 || d.id > sdk::kMaxSkillId)
    fail("with id " + std::to_string(d.id) + ", outside 0.." + std::to_string(sdk::kMaxSkillId));
  if (!CamelCase(d.name))
    fail("whose name '" + d.name + "' is not CamelCase (letters and digits, a capital first)");
  if (static_cast<int>(d.role) >= sdk::kSkillRoleCount)
    fail("with role " + std::to_string(static_cast<int>(d.role)) + ", which is none of the " +
         std::to_string(sdk::kSkillRoleCount) + " roles");
  if (d.args.size() > static_cast<std::size_t>(sdk::kSkillArgs))
    fail("with " + std::to_string(d.args.size()) + " arguments; a command has " +
         std::to_string(sdk::kSkillArgs));
  for (std::size_t i = 0; i < d.args.size(); ++i) {
    const sdk::SkillArg& a = d.args[i];
    const std::string which = "whose argument " + std::to_string(i) + " '" + a.name + "' ";
    if (a.name.empty()) fail("whose argument " + std::to_string(i) + " has no name");
    if (!std::isfinite(a.min) || !std::isfinite(a.max) || a.min > a.max)
      fail(which + "has the range [" + FormatNumber(a.min) + ", " + FormatNumber(a.max) +
           "] (finite, min <= max expected)");
    if (a.kind == sdk::SkillArgKind::kPointX &&
        (i + 1 == d.args.size() || d.args[i + 1].kind != sdk::SkillArgKind::kPointY))
      fail(which + "is a point's x not followed by its y");
    if (a.kind == sdk::SkillArgKind::kPointY &&
        (i == 0 || d.args[i - 1].kind != sdk::SkillArgKind::kPointX))
      fail(which + "is a point's y not preceded by its x");
  }
  auto point = [&](int at) {
    return at == sdk::kMarkAtRobot || at == sdk::kMarkAtBall ||
           (at >= 0 && static_cast<std::size_t>(at) < d.args.size() &&
            d.args[static_cast<std::size_t>(at)].kind == sdk::SkillArgKind::kPointX);
  };
  for (std::size_t i = 0; i < d.marks.size(); ++i) {
    const sdk::SkillMark& m = d.marks[i];
    const std::string which = "whose mark " + std::to_string(i) + " ";
    if (!point(m.from) || !point(m.to))
      fail(which + "starts or ends at " + std::to_string(point(m.from) ? m.to : m.from) +
           ", which is neither the robot (-1), the ball (-2) nor a point's x argument");
    if (m.when_arg < -1 || m.when_arg >= static_cast<int>(d.args.size()))
      fail(which + "depends on argument " + std::to_string(m.when_arg) +
           ", which it does not "
           "declare");
    if (m.rgb > 0xffffffu) fail(which + "has a colour beyond 0xffffff");
    if (!(m.width_px > 0 && m.width_px <= 20))
      fail(which + "has the width " + FormatNumber(m.width_px) + " px (0 < width <= 20)");
    if (!(m.radius_m >= 0 && m.radius_m <= 5))
      fail(which + "has the radius " + FormatNumber(m.radius_m) + " m (0 .. 5)");
  }
}

std::shared_ptr<const SkillRegistry> SkillRegistry::Load(PluginHost& host,
                                                         const StrategyConfig& config) {
  return Build(host, &config);
}

std::shared_ptr<const SkillRegistry> SkillRegistry::Load(PluginHost& host) {
  return Build(host, nullptr);
}

std::shared_ptr<const SkillRegistry> SkillRegistry::Build(PluginHost& host,
                                                          const StrategyConfig* config) {
  std::shared_ptr<SkillRegistry> r(new SkillRegistry);
  static const std::vector<ParamOverride> kNone;
  for (const std::string& name : host.Names(sdk::PluginKind::kSkill)) {
    const PluginInfo& info = host.Load(name);
    LoadedSkill s;
    s.plugin = name;
    s.skill = host.Create<sdk::Skill>(name);
    try {
      s.decl = s.skill->Declare();
    } catch (...) {
      throw Error(Where(info) + ": Declare() " + DescribeCurrentException());
    }
    Check(Where(info), s.decl);
    s.params = host.ResolveParams(name, config ? config->OverridesFor(name) : kNone);
    s.description = info.manifest.description;
    r->skills_.push_back(std::move(s));
  }
  std::stable_sort(
      r->skills_.begin(), r->skills_.end(),
      [](const LoadedSkill& a, const LoadedSkill& b) { return a.decl.id < b.decl.id; });
  std::map<std::string, const LoadedSkill*> names;
  for (const LoadedSkill& s : r->skills_) {
    const LoadedSkill*& same_id = r->by_id_[static_cast<std::size_t>(s.decl.id)];
    if (same_id)
      throw Error("skill plugins '" + same_id->plugin + "' and '" + s.plugin +
                  "' both declare id " + std::to_string(s.decl.id) +
                  " (a wire id names one skill)");
    same_id = &s;
    const auto [it, fresh] = names.emplace(s.decl.name, &s);
    if (!fresh)
      throw Error("skill plugins '" + it->second->plugin + "' and '" + s.plugin +
                  "' both declare the skill '" + s.decl.name + "' (a tree name names one skill)");
    const LoadedSkill*& first = r->first_[static_cast<std::size_t>(s.decl.role)];
    if (!first) first = &s;
  }
  return r;
}

const LoadedSkill* SkillRegistry::ByName(std::string_view name) const {
  for (const LoadedSkill& s : skills_)
    if (s.decl.name == name) return &s;
  return nullptr;
}

std::vector<std::string> SkillRegistry::Names() const {
  std::vector<std::string> out;
  out.reserve(skills_.size());
  for (const LoadedSkill& s : skills_) out.push_back(s.decl.name);
  return out;
}

std::string SkillRegistry::NameOf(int id) const {
  const LoadedSkill* s = ById(id);
  return s ? s->decl.name : "skill " + std::to_string(id);
}

}  // namespace pbs
