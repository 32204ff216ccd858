#include "pbs/tune/spec.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "pbs/core/error.h"
#include "pbs/core/strategy.h"
#include "pbs/core/text_file.h"
#include "pbs/core/trees.h"

namespace pbs::tune {

namespace fs = std::filesystem;

std::string TunedParam::Name() const {
  return kind == Kind::kWeight ? state + ":" + map : plugin + "." + param;
}

std::vector<double> TuningSpec::StartValues() const {
  std::vector<double> v;
  for (const TunedParam& p : params) v.push_back(p.start);
  return v;
}

std::vector<double> TuningSpec::ToUnit(const std::vector<double>& values) const {
  std::vector<double> u(params.size());
  for (std::size_t i = 0; i < params.size(); ++i)
    u[i] = std::clamp((values[i] - params[i].min) / (params[i].max - params[i].min), 0.0, 1.0);
  return u;
}

std::vector<double> TuningSpec::FromUnit(const std::vector<double>& unit) const {
  std::vector<double> v(params.size());
  for (std::size_t i = 0; i < params.size(); ++i)
    v[i] = params[i].min + std::clamp(unit[i], 0.0, 1.0) * (params[i].max - params[i].min);
  return v;
}

namespace {

std::string PlayerTreePath(const StrategyConfig& c) {
  return c.player_tree.empty() ? ShareDir() + "/trees/player.json" : c.player_tree;
}

/// The bounds of an entry: its "min"/"max" when given (inside the declared range), else the
/// declared range.
void ReadBounds(const JsonObject& o, double decl_min, double decl_max, TunedParam& p) {
  p.min = o.Number("min", decl_min);
  p.max = o.Number("max", decl_max);
  if (p.min < decl_min || p.max > decl_max)
    o.Fail(p.min < decl_min ? "min" : "max",
           "bounds [" + FormatNumber(p.min) + ", " + FormatNumber(p.max) + "] of '" + p.Name() +
               "' leave its declared range [" + FormatNumber(decl_min) + ", " +
               FormatNumber(decl_max) + "]");
  if (!(p.min < p.max))
    o.Fail("max", "expected min < max for '" + p.Name() + "', got [" + FormatNumber(p.min) + ", " +
                      FormatNumber(p.max) + "]");
}

}  // namespace

TuningSpec LoadTuningSpec(const std::string& path, const StrategyConfig& start, PluginHost& host) {
  return ParseTuningSpec(LoadJsonFile(path), path, start, host);
}

TuningSpec ParseTuningSpec(const Json& json, const std::string& file, const StrategyConfig& start,
                           PluginHost& host) {
  // The starting tree's states and weights, as the strategy loads them.
  Strategy strategy(start, host);
  const std::shared_ptr<const Tree> tree = strategy.player_tree().tree();
  const std::vector<TreeLeaf>& leaves = tree->leaves();
  std::vector<std::string> states;
  for (const TreeLeaf& l : leaves) states.push_back(l.name);
  const std::vector<std::string>& maps = tree->base_maps();

  TuningSpec spec;
  spec.file = file;
  JsonObject root(json, file, "");
  root.Allow("description");
  const Json& list = root.Get("parameters");
  if (!list.is_array())
    root.Fail("parameters", "expected an array of parameters, got " + JsonTypeName(list));
  std::set<std::string> seen;
  const auto add = [&](const JsonObject& o, TunedParam p) {
    if (!seen.insert(p.Name()).second)
      JsonFail(file, o.pointer(), "'" + p.Name() + "' is tuned twice");
    if (p.start < p.min || p.start > p.max)
      JsonFail(file, o.pointer(),
               "the starting value " + FormatNumber(p.start) + " of '" + p.Name() +
                   "' is outside its bounds [" + FormatNumber(p.min) + ", " + FormatNumber(p.max) +
                   "]");
    spec.params.push_back(std::move(p));
  };
  const auto leaf_of = [&](const JsonObject& o, const std::string& name) -> const TreeLeaf& {
    for (const TreeLeaf& l : leaves)
      if (l.name == name) return l;
    o.Fail("state",
           "no player state '" + name + "' in " + PlayerTreePath(start) + DidYouMean(name, states));
  };
  const auto weight_of = [](const TreeLeaf& l, const std::string& map) {
    for (const auto& [m, w] : l.weights)
      if (m == map) return w;
    return 0.0;
  };

  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string ptr = JoinPointer("/parameters", i);
    if (!list[i].is_object())
      JsonFail(file, ptr, "expected an object, got " + JsonTypeName(list[i]));
    JsonObject o(list[i], file, ptr);
    if (o.Has("weights")) {
      // Every non-zero weight of the tree (or of the listed states), but the excepted maps.
      const std::string which = o.String("weights");
      if (which != "non-zero") o.Fail("weights", "expected \"non-zero\", got '" + which + "'");
      std::set<std::string> except;
      if (const Json* e = o.Find("except_maps")) {
        if (!e->is_array()) o.Fail("except_maps", "expected an array of base-map names");
        for (const Json& m : *e) {
          if (!m.is_string()) o.Fail("except_maps", "expected an array of base-map names");
          const std::string name = m.get<std::string>();
          if (std::find(maps.begin(), maps.end(), name) == maps.end())
            o.Fail("except_maps", "no base map '" + name + "'" + DidYouMean(name, maps));
          except.insert(name);
        }
      }
      TunedParam bounds;
      bounds.state = "*";
      bounds.map = "*";
      ReadBounds(o, 0, 1, bounds);
      o.Finish();
      for (const TreeLeaf& l : leaves)
        for (const auto& [map, w] : l.weights) {
          if (w == 0 || except.count(map)) continue;
          TunedParam p = bounds;
          p.state = l.name;
          p.map = map;
          p.start = w;
          p.leaf_pointer = l.pointer;
          if (!seen.count(p.Name())) add(o, std::move(p));
        }
    } else if (o.Has("state")) {
      TunedParam p;
      p.kind = TunedParam::Kind::kWeight;
      p.state = o.String("state");
      p.map = o.String("map");
      const TreeLeaf& leaf = leaf_of(o, p.state);
      if (std::find(maps.begin(), maps.end(), p.map) == maps.end())
        o.Fail("map", "no base map '" + p.map + "'" + DidYouMean(p.map, maps));
      p.start = weight_of(leaf, p.map);
      p.leaf_pointer = leaf.pointer;
      ReadBounds(o, 0, 1, p);
      o.Finish();
      add(o, std::move(p));
    } else if (o.Has("plugin")) {
      TunedParam p;
      p.kind = TunedParam::Kind::kPluginParam;
      p.plugin = o.String("plugin");
      p.param = o.String("param");
      std::vector<std::string> names;
      for (const auto& info : host.plugins()) names.push_back(info->manifest.name);
      if (!host.Find(p.plugin))
        o.Fail("plugin", "no plugin '" + p.plugin + "'" + DidYouMean(p.plugin, names));
      const PluginInfo& info = host.Load(p.plugin);
      const sdk::ParamDecl* decl = nullptr;
      std::vector<std::string> params;
      for (const sdk::ParamDecl& d : info.decls) {
        params.push_back(d.name);
        if (d.name == p.param) decl = &d;
      }
      if (!decl)
        o.Fail("param", "plugin '" + p.plugin + "' has no parameter '" + p.param + "'" +
                            DidYouMean(p.param, params));
      if (decl->type == sdk::ParamType::kBoolean)
        o.Fail("param", "'" + p.Name() + "' is a boolean: only numbers can be tuned");
      p.integer = decl->type == sdk::ParamType::kInteger;
      p.start = host.ResolveParams(p.plugin, start.OverridesFor(p.plugin)).Get(p.param);
      ReadBounds(o, decl->min, decl->max, p);
      o.Finish();
      add(o, std::move(p));
    } else {
      JsonFail(file, ptr,
               "expected \"weights\": \"non-zero\", a \"state\" and \"map\", or a \"plugin\" and "
               "\"param\"");
    }
  }
  root.Finish();
  if (spec.params.empty()) root.Fail("parameters", "nothing to tune: the list is empty");
  return spec;
}

struct CandidateWriter::Impl {
  const TuningSpec* spec = nullptr;
  StrategyConfig start;
  Json config;  // the starting config's file ({} for the built-in defaults)
  Json tree;
};

CandidateWriter::CandidateWriter(const TuningSpec& spec, const StrategyConfig& start)
    : impl_(std::make_unique<Impl>()) {
  impl_->spec = &spec;
  impl_->start = start;
  impl_->config = start.file.empty() ? Json::object() : LoadJsonFile(start.file);
  const std::string tree_path = PlayerTreePath(start);
  impl_->tree = LoadJsonFile(tree_path);
  for (const TunedParam& p : spec.params)
    if (p.kind == TunedParam::Kind::kWeight) {
      const Json::json_pointer ptr(p.leaf_pointer);
      if (!impl_->tree.contains(ptr) || !impl_->tree[ptr].is_object())
        throw Error(tree_path + ": " + p.leaf_pointer + ": no leaf for player state '" + p.state +
                    "' (the file changed since the spec was read?)");
    }
}

CandidateWriter::~CandidateWriter() = default;

std::vector<double> CandidateWriter::Written(const std::vector<double>& values) const {
  const TuningSpec& spec = *impl_->spec;
  if (values.size() != spec.params.size())
    throw Error("a candidate has " + std::to_string(values.size()) + " values, the spec " +
                std::to_string(spec.params.size()));
  std::vector<double> out(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const TunedParam& p = spec.params[i];
    const double v = std::clamp(values[i], p.min, p.max);
    out[i] = p.integer ? std::round(v) : std::clamp(std::round(v * 1e4) / 1e4, p.min, p.max);
  }
  return out;
}

namespace {

Json NumberJson(double v) {
  if (v == std::round(v) && std::abs(v) < 1e15) return Json(static_cast<long long>(v));
  return Json(v);
}

std::string RelativeTo(const std::string& path, const fs::path& dir) {
  std::error_code ec;
  const fs::path rel = fs::relative(fs::absolute(path), dir, ec);
  return ec || rel.empty() ? fs::absolute(path).string() : rel.string();
}

}  // namespace

StrategyConfig CandidateWriter::Write(const std::vector<double>& values,
                                      const std::string& dir) const {
  const TuningSpec& spec = *impl_->spec;
  const std::vector<double> v = Written(values);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create the folder: " + ec.message());
  const fs::path out = fs::absolute(dir);

  Json tree = impl_->tree;
  Json config = impl_->config;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const TunedParam& p = spec.params[i];
    if (p.kind == TunedParam::Kind::kWeight) {
      Json& leaf = tree[Json::json_pointer(p.leaf_pointer)];
      leaf["weights"][p.map] = NumberJson(v[i]);
    } else {
      config["plugins"][p.plugin][p.param] = NumberJson(v[i]);
    }
  }
  const StrategyConfig& s = impl_->start;
  Json trees = Json::object();
  if (!s.game_tree.empty()) trees["game"] = RelativeTo(s.game_tree, out);
  trees["player"] = "player.json";
  config["trees"] = trees;
  if (!s.formations.empty()) config["formations"] = RelativeTo(s.formations, out);
  if (!s.plugin_paths.empty()) {
    Json paths = Json::array();
    for (const std::string& p : s.plugin_paths) paths.push_back(RelativeTo(p, out));
    config["plugin_paths"] = paths;
  }
  WriteTextFileAtomically((out / "player.json").string(), tree.dump(2) + "\n");
  WriteTextFileAtomically((out / "strategy.json").string(), config.dump(2) + "\n");
  return LoadStrategyConfig((out / "strategy.json").string());
}

}  // namespace pbs::tune
