#include <algorithm>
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
  p.Switch("--json", "print JSON for machines (a refused plugin has \"error\")")
      .Option("--config", "FILE", "strategy config (its plugin_paths and overrides apply)")
      .Option("--kind", "KIND", "only base_map, formula, condition, skill or backend")
      .Epilog(
          "Plugins are looked for in <pbs>/../lib/pbs/plugins, in each folder of\n"
          "PBS_PLUGIN_PATH (':'-separated) and in the config's plugin_paths. A plugin that\n"
          "cannot be loaded is listed with the reason, which also goes to stderr; the exit\n"
          "status is then 2.\n"
          "With --config the whole config is checked as `pbs station` loads it: its formulae,\n"
          "base maps, trees and formations.");
  if (!p.Parse(args)) return 0;
  const StrategyConfig config = LoadStrategyConfigOrDefault(p.Value("--config"));
  PluginHost host;
  PreparePluginHost(host, config);
  std::vector<std::string> refusals = host.LoadAllKeepGoing();
  // A config is checked whole, as `pbs station` would load it: its formulae, base maps, trees,
  // formations and skills (the first problem is the error, naming the file and the key). With a
  // plugin refused, the listing below says which and the exit status is 2 already.
  if (p.Has("--config") && refusals.empty()) Strategy check(config, host);
  const std::string kind = p.Value("--kind");
  if (!kind.empty() && kind != "base_map" && kind != "formula" && kind != "condition" &&
      kind != "skill" && kind != "backend")
    throw UsageError(
        "pbs plugins: --kind expects base_map, formula, condition, skill or backend, got '" + kind +
        "'");

  // What each skill declares in code (wire id, tree name, role, arguments); not listed when a
  // skill plugin is refused (reported above) or the declarations are (reported here).
  std::shared_ptr<const SkillRegistry> skills;
  try {
    skills = SkillRegistry::Load(host, config);
  } catch (const Error& e) {
    if (std::find(refusals.begin(), refusals.end(), e.what()) == refusals.end())
      refusals.push_back(e.what());
  }
  Json out = Json::array();
  for (const auto& info : host.plugins()) {
    if (!kind.empty() && kind != sdk::ToString(info->manifest.kind)) continue;
    if (!info->loaded) {
      out.push_back({{"name", info->manifest.name},
                     {"kind", sdk::ToString(info->manifest.kind)},
                     {"version", info->manifest.version},
                     {"library", info->manifest.library},
                     {"manifest", info->manifest.file},
                     {"description", info->manifest.description},
                     {"error", info->error}});
      continue;
    }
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
                        {"value", resolved.values()[i]}});
    }
    out.push_back({{"name", info->manifest.name},
                   {"kind", sdk::ToString(info->manifest.kind)},
                   {"version", info->manifest.version},
                   {"implementation", info->implementation},
                   {"abi", std::to_string(info->abi_major) + "." + std::to_string(info->abi_minor)},
                   {"toolchain", info->toolchain},
                   {"library", info->manifest.library},
                   {"manifest", info->manifest.file},
                   {"description", info->manifest.description},
                   {"parameters", params}});
    for (const LoadedSkill& s : skills ? skills->skills() : std::vector<LoadedSkill>{}) {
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
  for (const std::string& r : refusals) std::cerr << "pbs plugins: " << r << "\n";
  const int status = refusals.empty() ? 0 : 2;
  if (p.Has("--json")) {
    std::cout << out.dump(2) << "\n";
    return status;
  }
  for (const auto& plugin : out) {
    std::cout << plugin["name"].get<std::string>() << "  (" << plugin["kind"].get<std::string>()
              << ", version " << plugin["version"].get<std::string>() << ")\n";
    if (!plugin["description"].get<std::string>().empty())
      std::cout << "    " << plugin["description"].get<std::string>() << "\n";
    std::cout << "    library: " << plugin["library"].get<std::string>() << "\n";
    if (plugin.contains("error")) {
      std::cout << "    REFUSED: " << plugin["error"].get<std::string>() << "\n";
      continue;
    }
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
  if (p.Has("--config") && status == 0)
    std::cout << config.file << ": its formulae, base maps, trees and formations load\n";
  return status;
}

}  // namespace pbs::app
