#include "pbs/core/config.h"

#include <filesystem>

#include "pbs/core/error.h"
#include "pbs/core/json.h"
#include "pbs/core/world_json.h"
#include "pbs/sdk/base_map.h"

namespace fs = std::filesystem;

namespace pbs {
namespace {

std::string Resolve(const std::string& base_dir, const std::string& path) {
  fs::path p(path);
  if (p.is_relative()) p = fs::path(base_dir) / p;
  return p.lexically_normal().string();
}

// A path the config names must be there when the config is read: the error names the key that
// points to it, not only the file that is missing later.
std::string ResolveExisting(const std::string& config, const std::string& pointer,
                            const std::string& base_dir, const std::string& path, bool folder) {
  const std::string resolved = Resolve(base_dir, path);
  std::error_code ec;
  const fs::file_status st = fs::status(resolved, ec);
  if (!fs::exists(st))
    JsonFail(config, pointer,
             std::string("no ") + (folder ? "folder" : "file") + " '" + resolved + "'" +
                 (path == resolved ? "" : " ('" + path + "' is relative to the config's folder)"));
  if (folder && !fs::is_directory(st))
    JsonFail(config, pointer, "'" + resolved + "' is a file, expected a folder of plugins");
  if (!folder && fs::is_directory(st))
    JsonFail(config, pointer, "'" + resolved + "' is a folder, expected a file");
  return resolved;
}

}  // namespace

const std::vector<ParamOverride>& StrategyConfig::OverridesFor(const std::string& plugin) const {
  static const std::vector<ParamOverride> kNone;
  auto it = plugin_params.find(plugin);
  return it == plugin_params.end() ? kNone : it->second;
}

StrategyConfig LoadStrategyConfig(const std::string& path) {
  const Json doc = LoadJsonFile(path);
  JsonObject o(doc, path, "");
  StrategyConfig c;
  c.file = path;
  const std::string base = fs::path(path).parent_path().string();

  if (const Json* paths = o.Find("plugin_paths")) {
    if (!paths->is_array())
      o.Fail("plugin_paths", "expected an array of folders, got " + JsonTypeName(*paths));
    for (std::size_t i = 0; i < paths->size(); ++i) {
      const Json& p = (*paths)[i];
      if (!p.is_string())
        JsonFail(path, JoinPointer("/plugin_paths", i),
                 "expected a folder name, got " + JsonTypeName(p));
      c.plugin_paths.push_back(ResolveExisting(path, JoinPointer("/plugin_paths", i), base,
                                               p.get<std::string>(), /*folder=*/true));
    }
  }
  if (const Json* f = o.Find("formulas")) {
    JsonObject fo(*f, path, "/formulas");
    c.pass_formula = fo.String("pass", c.pass_formula);
    c.goal_formula = fo.String("goal", c.goal_formula);
    fo.Finish();
  }
  if (const Json* p = o.Find("plugins")) {
    JsonObject po(*p, path, "/plugins");
    for (const auto& name : po.Keys()) {
      JsonObject params = po.Object(name);
      std::vector<ParamOverride> list;
      for (const auto& key : params.Keys()) {
        const Json& v = params.Get(key);
        ParamOverride ov;
        ov.name = key;
        ov.file = path;
        ov.pointer = params.PointerTo(key);
        if (v.is_boolean()) {
          ov.value = v.get<bool>() ? 1 : 0;
          ov.is_boolean = true;
        } else {
          ov.value = ExpectNumber(v, path, ov.pointer);
          ov.is_integer = v.is_number_integer();
        }
        list.push_back(std::move(ov));
      }
      c.plugin_params[name] = std::move(list);
    }
  }
  if (const Json* f = o.Find("field")) c.field = FieldFromJson(JsonObject(*f, path, "/field"));
  if (const Json* g = o.Find("grid")) {
    JsonObject go(*g, path, "/grid");
    c.cell_m = go.Number("cell_m", c.cell_m, 0.02, 1.0);
    if (!sdk::GridSpec::Fits(c.field, c.cell_m))
      go.Fail("cell_m", FormatNumber(c.cell_m) + " m does not divide the field plus its border (" +
                            FormatNumber(c.field.length_m + 2 * c.field.border_m) + " x " +
                            FormatNumber(c.field.width_m + 2 * c.field.border_m) +
                            " m) into whole cells");
    c.target_tolerance = go.Number("target_tolerance", c.target_tolerance, 0.0, 1.0);
    go.Finish();
  }
  if (const Json* t = o.Find("trees")) {
    JsonObject to(*t, path, "/trees");
    if (to.Has("game"))
      c.game_tree = ResolveExisting(path, "/trees/game", base, to.String("game"), false);
    if (to.Has("player"))
      c.player_tree = ResolveExisting(path, "/trees/player", base, to.String("player"), false);
    to.Finish();
  }
  if (o.Has("formations"))
    c.formations = ResolveExisting(path, "/formations", base, o.String("formations"), false);
  if (const Json* t = o.Find("tick")) {
    JsonObject to(*t, path, "/tick");
    c.tick.taker_distance_m = to.Number("taker_distance_m", c.tick.taker_distance_m, 0.0, 3.0);
    c.tick.park_margin_m = to.Number("park_margin_m", c.tick.park_margin_m, 0.0, 1.0);
    c.tick.goalkeeper_receives = to.Bool("goalkeeper_receives", c.tick.goalkeeper_receives);
    c.tick.attacker_margin_m = to.Number("attacker_margin_m", c.tick.attacker_margin_m, 0.0, 5.0);
    c.tick.cut_opponent_play = to.Bool("cut_opponent_play", c.tick.cut_opponent_play);
    to.Finish();
  }
  o.Finish();
  return c;
}

StrategyConfig LoadStrategyConfigOrDefault(const std::string& path) {
  if (!path.empty()) return LoadStrategyConfig(path);
  const std::string def = DefaultConfigPath();
  std::error_code ec;
  if (fs::exists(def, ec)) return LoadStrategyConfig(def);
  return StrategyConfig{};
}

std::string ShareDir() {
  return (fs::path(ExecutableDir()) / ".." / "share" / "pbs").lexically_normal().string();
}

std::string DefaultConfigPath() {
  return ShareDir() + "/config/strategy.json";
}

void PreparePluginHost(PluginHost& host, const StrategyConfig& config) {
  host.ScanDefaultDirs();
  for (const auto& dir : config.plugin_paths) host.ScanDir(dir, /*must_exist=*/true);
  std::vector<std::string> all;
  for (const auto& p : host.plugins()) all.push_back(p->manifest.name);
  for (const auto& [name, overrides] : config.plugin_params) {
    if (!host.Find(name))
      JsonFail(config.file, JoinPointer("/plugins", name),
               "no plugin '" + name + "'" + DidYouMean(name, all));
    host.ResolveParams(name, overrides);
  }
}

}  // namespace pbs
