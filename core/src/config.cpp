#include "pbs/core/config.h"

#include <algorithm>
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

// Every leaf of `j` by JSON pointer; arrays are one leaf (a layer's list replaces or adds whole).
void Flatten(const Json& j, const std::string& pointer,
             std::vector<std::pair<std::string, Json>>& out) {
  if (j.is_object() && !j.empty()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      Flatten(it.value(), JoinPointer(pointer, it.key()), out);
  } else {
    out.emplace_back(pointer, j);
  }
}

Json StrategyConfigToJson(const StrategyConfig& c) {
  Json plugins = Json::object();
  for (const auto& [name, overrides] : c.plugin_params) {
    Json params = Json::object();
    for (const ParamOverride& ov : overrides) {
      if (ov.is_boolean)
        params[ov.name] = ov.value != 0;
      else if (ov.is_integer)
        params[ov.name] = static_cast<long long>(ov.value);
      else
        params[ov.name] = ov.value;
    }
    plugins[name] = params;
  }
  Json j = Json::object();
  if (!c.name.empty()) j["name"] = c.name;
  j["plugin_paths"] = c.plugin_paths;
  j["formulas"] = {{"pass", c.pass_formula}, {"goal", c.goal_formula}};
  j["plugins"] = plugins;
  j["field"] = FieldToJson(c.field);
  j["grid"] = {{"cell_m", c.cell_m}, {"target_tolerance", c.target_tolerance}};
  j["trees"] = {{"game", c.game_tree}, {"player", c.player_tree}};
  j["formations"] = c.formations;
  j["tick"] = {{"taker_distance_m", c.tick.taker_distance_m},
               {"park_margin_m", c.tick.park_margin_m},
               {"goalkeeper_receives", c.tick.goalkeeper_receives},
               {"attacker_margin_m", c.tick.attacker_margin_m}};
  return j;
}

}  // namespace

const std::vector<ParamOverride>& StrategyConfig::OverridesFor(const std::string& plugin) const {
  static const std::vector<ParamOverride> kNone;
  auto it = plugin_params.find(plugin);
  return it == plugin_params.end() ? kNone : it->second;
}

StrategyConfig LoadStrategyConfig(const std::string& path) {
  return LoadStrategyConfigOver(path, StrategyConfig{});
}

StrategyConfig LoadStrategyConfigOver(const std::string& path, StrategyConfig c) {
  const Json doc = LoadJsonFile(path);
  JsonObject o(doc, path, "");
  c.file = path;
  c.name.clear();  // a name is the top layer's own
  c.layers.push_back(path);
  if (doc.is_object()) {
    std::vector<std::pair<std::string, Json>> leaves;
    Flatten(doc, "", leaves);
    for (const auto& [pointer, value] : leaves) c.sources[pointer] = path;
  }
  if (o.Has("base")) {
    const std::string b = o.String("base");
    if (b != "shipped" && b != "none")
      o.Fail("base",
             "expected \"shipped\" (layer over the shipped config, the default) or "
             "\"none\" (over the built-in defaults), got '" +
                 b + "'");
  }
  const std::string base = fs::path(path).parent_path().string();

  if (o.Has("name")) {
    c.name = o.String("name");
    if (c.name.empty() || c.name.size() > 40 ||
        c.name.find_first_of(" \t\r\n\"") != std::string::npos)
      o.Fail("name", "expected a team name of 1 to 40 characters without spaces or quotes, got '" +
                         c.name + "'");
  }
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
      // Parameter by parameter over the layer below: an override this layer names replaces it.
      std::vector<ParamOverride>& merged = c.plugin_params[name];
      for (ParamOverride& ov : list) {
        auto same = std::find_if(merged.begin(), merged.end(),
                                 [&](const ParamOverride& m) { return m.name == ov.name; });
        if (same != merged.end())
          *same = std::move(ov);
        else
          merged.push_back(std::move(ov));
      }
    }
  }
  if (const Json* f = o.Find("field")) {
    // Key by key over the layer below; FieldFromJson checks the merged field as one.
    Json merged = FieldToJson(c.field);
    if (f->is_object())
      for (auto it = f->begin(); it != f->end(); ++it) merged[it.key()] = it.value();
    else
      merged = *f;  // not an object: JsonObject reports it
    c.field = FieldFromJson(JsonObject(merged, path, "/field"));
  }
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
  const std::string def = DefaultConfigPath();
  std::error_code ec;
  const bool shipped = fs::exists(def, ec);
  if (path.empty()) return shipped ? LoadStrategyConfig(def) : StrategyConfig{};
  if (!shipped || fs::equivalent(path, def, ec)) return LoadStrategyConfig(path);
  // Peek at "base" before layering: "none" keeps the built-in defaults below the file.
  const Json doc = LoadJsonFile(path);
  if (doc.is_object() && doc.contains("base") && doc["base"] == "none")
    return LoadStrategyConfig(path);
  return LoadStrategyConfigOver(path, LoadStrategyConfig(def));
}

std::string ExplainStrategyConfig(const StrategyConfig& config) {
  std::string out = "layers (bottom first): built-in defaults";
  for (const std::string& f : config.layers) out += ", " + f;
  out += "\n";
  std::vector<std::pair<std::string, Json>> leaves;
  Flatten(StrategyConfigToJson(config), "", leaves);
  std::size_t width = 0;
  for (const auto& [pointer, value] : leaves)
    width = std::max(width, pointer.size() + 3 + value.dump().size());
  for (const auto& [pointer, value] : leaves) {
    std::string line = pointer + " = " + value.dump();
    // plugin_paths gathers every layer's folders; it names the top layer that added some.
    auto it = config.sources.find(pointer);
    const std::string from = it == config.sources.end() ? "built-in default" : it->second;
    line.resize(std::max(line.size() + 3, std::min<std::size_t>(width + 3, 72)), ' ');
    out += line + from + "\n";
  }
  return out;
}

std::string StrategyConfigName(const StrategyConfig& config) {
  if (!config.name.empty()) return config.name;
  if (config.file.empty()) return "built-in";
  std::error_code ec;
  if (fs::equivalent(config.file, DefaultConfigPath(), ec)) return "shipped";
  return fs::path(config.file).stem().string();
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
