#include <iostream>

#include "commands.h"
#include "pbs/core/cli.h"
#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/json.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/skill_registry.h"
#include "pbs/core/strategy.h"

namespace pbs::app {

int RunPlugins(const Args& args) {
  ArgParser p("pbs plugins",
              "Lists every plugin found, with its parameters, defaults, ranges and units.",
              "[--json] [--config FILE] [--kind KIND]");
  p.Switch("--json", "print JSON for machines")
      .Option("--config", "FILE", "strategy config (its plugin_paths and overrides apply)")
      .Option("--kind", "KIND", "only base_map, formula, condition, skill or backend")
      .Epilog(
          "Plugins are looked for in <pbs>/../lib/pbs/plugins, in each folder of\n"
          "PBS_PLUGIN_PATH (':'-separated) and in the config's plugin_paths.\n"
          "With --config the whole config is checked as `pbs station` loads it: its formulae,\n"
          "base maps, trees and formations.");
  if (!p.Parse(args)) return 0;
  const StrategyConfig config = LoadStrategyConfigOrDefault(p.Value("--config"));
  PluginHost host;
  PreparePluginHost(host, config);
  host.LoadAll();
  // A config is checked whole, as `pbs station` would load it: its formulae, base maps, trees,
  // formations and skills (the first problem is the error, naming the file and the key).
  if (p.Has("--config")) Strategy check(config, host);
  const std::string kind = p.Value("--kind");
  if (!kind.empty() && kind != "base_map" && kind != "formula" && kind != "condition" &&
      kind != "skill" && kind != "backend")
    throw UsageError(
        "pbs plugins: --kind expects base_map, formula, condition, skill or backend, got '" + kind +
        "'");

  // What each skill declares in code (wire id, tree name, role, arguments).
  const std::shared_ptr<const SkillRegistry> skills = SkillRegistry::Load(host, config);
  Json out = Json::array();
  for (const auto& info : host.plugins()) {
    if (!kind.empty() && kind != sdk::ToString(info->manifest.kind)) continue;
    const sdk::Params resolved =
        host.ResolveParams(info->manifest.name, config.OverridesFor(info->manifest.name));
    Json params = Json::array();
    for (std::size_t i = 0; i < info->decls.size(); ++i) {
      const auto& d = info->decls[i];
      params.push_back({{"name", d.name},
                        {"type", sdk::ToString(d.type)},
                        {"default", d.default_value},
                        {"min", d.min},
                        {"max", d.max},
                        {"unit", d.unit},
                        {"description", d.description},
                        {"value", resolved[i]}});
    }
    out.push_back({{"name", info->manifest.name},
                   {"kind", sdk::ToString(info->manifest.kind)},
                   {"version", info->manifest.version},
                   {"implementation", info->implementation},
                   {"abi", std::to_string(info->abi_major) + "." + std::to_string(info->abi_minor)},
                   {"library", info->manifest.library},
                   {"manifest", info->manifest.file},
                   {"description", info->manifest.description},
                   {"parameters", params}});
    for (const LoadedSkill& s : skills->skills()) {
      if (s.plugin != info->manifest.name) continue;
      Json args = Json::array();
      for (const sdk::SkillArg& a : s.decl.args)
        args.push_back({{"name", a.name},
                        {"kind", sdk::ToString(a.kind)},
                        {"min", a.min},
                        {"max", a.max},
                        {"unit", a.unit},
                        {"description", a.description}});
      out.back()["skill"] = {{"id", s.decl.id},
                             {"name", s.decl.name},
                             {"role", sdk::ToString(s.decl.role)},
                             {"arguments", args}};
    }
  }
  if (p.Has("--json")) {
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  for (const auto& plugin : out) {
    std::cout << plugin["name"].get<std::string>() << "  (" << plugin["kind"].get<std::string>()
              << ", version " << plugin["version"].get<std::string>() << ")\n";
    if (!plugin["description"].get<std::string>().empty())
      std::cout << "    " << plugin["description"].get<std::string>() << "\n";
    std::cout << "    library: " << plugin["library"].get<std::string>() << "\n";
    if (plugin.contains("skill")) {
      const Json& s = plugin["skill"];
      std::cout << "    skill " << s["id"].get<int>() << " '" << s["name"].get<std::string>()
                << "', handed out as " << s["role"].get<std::string>() << "; arguments:";
      for (const auto& a : s["arguments"])
        std::cout << " " << a["name"].get<std::string>() << " (" << a["kind"].get<std::string>()
                  << (a["unit"] == "1" ? std::string() : ", " + a["unit"].get<std::string>())
                  << ")";
      std::cout << (s["arguments"].empty() ? " none\n" : "\n");
    }
    for (const auto& prm : plugin["parameters"]) {
      std::string unit = prm["unit"].get<std::string>();
      std::cout << "    - " << prm["name"].get<std::string>() << " ("
                << prm["type"].get<std::string>()
                << ") = " << FormatNumber(prm["value"].get<double>())
                << (unit.empty() || unit == "1" ? "" : " " + unit) << "  default "
                << FormatNumber(prm["default"].get<double>()) << ", range ["
                << FormatNumber(prm["min"].get<double>()) << ", "
                << FormatNumber(prm["max"].get<double>())
                << "]: " << prm["description"].get<std::string>() << "\n";
    }
  }
  if (out.empty()) std::cout << "no plugins found\n";
  if (p.Has("--config"))
    std::cout << config.file << ": its formulae, base maps, trees and formations load\n";
  return 0;
}

}  // namespace pbs::app
