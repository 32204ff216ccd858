// The skills a strategy, a simulator's robots and the GUI know: every `skill` plugin the plugin
// host found, each with the declaration its code gives (wire id, tree name, role, arguments,
// drawing) checked at load, its object and its resolved parameters (code default, manifest,
// then the strategy config's `plugins` overrides). Looked up by wire id (the robot side, the
// GUI) or by tree name (the trees). Not for handing skills out (the tick does that by role), nor
// for the wire (the codecs carry ids and arguments).
//
// @code
//   pbs::PluginHost host;
//   pbs::PreparePluginHost(host, config);
//   auto skills = pbs::SkillRegistry::Load(host, config);  // throws on a bad declaration
//   const pbs::LoadedSkill* kick = skills->ByName("Kick");  // null when unknown
//   kick->skill->Step(view, command, kick->params, memory, out);
// @endcode
#pragma once

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "pbs/core/config.h"
#include "pbs/core/plugin_host.h"
#include "pbs/sdk/skill.h"

namespace pbs {

/// One loaded skill plugin.
struct LoadedSkill {
  std::string plugin;  ///< the plugin's name ("kick")
  sdk::SkillDecl decl;
  std::shared_ptr<const sdk::Skill> skill;
  sdk::Params params;       ///< resolved with the config's overrides
  std::string description;  ///< the manifest's
};

class SkillRegistry {
 public:
  SkillRegistry(const SkillRegistry&) = delete;
  SkillRegistry& operator=(const SkillRegistry&) = delete;

  /// Every skill plugin `host` found, with parameters resolved with `config`'s overrides.
  /// Throws pbs::Error naming the plugin for a bad declaration (an id outside 0..255, a name
  /// that is not CamelCase, more than seven arguments, a range with min > max, a point's x
  /// without its y, a mark naming an argument that is not a point) and naming both plugins for
  /// two skills with one id or one name.
  static std::shared_ptr<const SkillRegistry> Load(PluginHost& host, const StrategyConfig& config);
  /// The same without a config (the manifests' parameters).
  static std::shared_ptr<const SkillRegistry> Load(PluginHost& host);

  /// The skill with wire id `id`, or null.
  const LoadedSkill* ById(int id) const {
    return id >= 0 && id <= sdk::kMaxSkillId ? by_id_[static_cast<std::size_t>(id)] : nullptr;
  }
  /// The skill the trees call `name`, or null.
  const LoadedSkill* ByName(std::string_view name) const;
  /// The skill of `role` with the lowest id (the one the tick uses when it changes a skill
  /// itself), or null.
  const LoadedSkill* First(sdk::SkillRole role) const {
    return first_[static_cast<std::size_t>(role)];
  }
  /// Tree names in id order.
  std::vector<std::string> Names() const;
  /// Every skill, in id order.
  const std::vector<LoadedSkill>& skills() const { return skills_; }
  /// The name the trees use for wire id `id`, or "skill <id>" for an id no plugin declares.
  std::string NameOf(int id) const;

  /// Checks one declaration; throws pbs::Error "skill plugin 'x': ..." naming the first problem.
  static void Check(const std::string& plugin, const sdk::SkillDecl& decl);

 private:
  SkillRegistry() = default;
  static std::shared_ptr<const SkillRegistry> Build(PluginHost& host, const StrategyConfig* config);

  std::vector<LoadedSkill> skills_;
  std::array<const LoadedSkill*, sdk::kMaxSkillId + 1> by_id_{};
  std::array<const LoadedSkill*, sdk::kSkillRoleCount> first_{};
};

}  // namespace pbs
