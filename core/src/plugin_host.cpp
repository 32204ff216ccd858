#include "pbs/core/plugin_host.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "pbs/core/error.h"
#include "pbs/core/json.h"
#include "plugin_library.h"

namespace fs = std::filesystem;

namespace pbs {

struct PluginHost::Library {
  detail::OpenLibrary open;  // empty handle for static plugins
  const sdk::PluginEntry* entry = nullptr;
};

namespace {

const std::vector<std::string> kKinds = {"base_map", "formula", "condition", "skill", "backend"};

sdk::PluginKind KindFromString(const std::string& s, const std::string& file,
                               const std::string& pointer) {
  for (std::size_t i = 0; i < kKinds.size(); ++i)
    if (kKinds[i] == s) return static_cast<sdk::PluginKind>(i);
  JsonFail(file, pointer,
           "unknown plugin kind '" + s + "'" + DidYouMean(s, kKinds) +
               "; expected one of: base_map, formula, condition, skill, backend");
}

std::vector<ParamOverride> ReadOverrides(const JsonObject& params) {
  std::vector<ParamOverride> out;
  for (const auto& key : params.Keys()) {
    const Json& v = params.Get(key);
    ParamOverride o;
    o.name = key;
    o.file = params.file();
    o.pointer = params.PointerTo(key);
    if (v.is_boolean()) {
      o.value = v.get<bool>() ? 1 : 0;
      o.is_boolean = true;
    } else {
      o.value = ExpectNumber(v, o.file, o.pointer);
      o.is_integer = v.is_number_integer();
    }
    out.push_back(std::move(o));
  }
  return out;
}

Manifest ReadManifest(const std::string& path) {
  const Json doc = LoadJsonFile(path);
  JsonObject o(doc, path, "");
  Manifest m;
  m.file = path;
  m.name = o.String("name");
  if (m.name.empty()) o.Fail("name", "expected a non-empty name");
  m.kind = KindFromString(o.String("kind"), path, "/kind");
  m.version = o.String("version");
  const std::string library = o.String("library");
  fs::path lib(library);
  if (lib.is_relative()) lib = fs::path(path).parent_path() / lib;
  m.library = lib.lexically_normal().string();
  m.description = o.String("description", "");
  if (const Json* p = o.Find("parameters")) {
    m.parameters = ReadOverrides(JsonObject(*p, path, "/parameters"));
  }
  o.Finish();
  return m;
}

}  // namespace

void ApplyOverrides(const std::string& plugin, const std::vector<ParamOverride>& overrides,
                    sdk::Params& params) {
  std::vector<std::string> names;
  for (const auto& d : params.decls()) names.push_back(d.name);
  for (const auto& o : overrides) {
    auto it = std::find(names.begin(), names.end(), o.name);
    if (it == names.end()) {
      JsonFail(
          o.file, o.pointer,
          "plugin '" + plugin + "' has no parameter '" + o.name + "'" + DidYouMean(o.name, names));
    }
    const std::size_t i = static_cast<std::size_t>(it - names.begin());
    const sdk::ParamDecl& d = params.decls()[i];
    switch (d.type) {
      case sdk::ParamType::kBoolean:
        if (!o.is_boolean)
          JsonFail(o.file, o.pointer, "expected true or false for '" + d.name + "'");
        break;
      case sdk::ParamType::kInteger:
        if (o.is_boolean || std::floor(o.value) != o.value)
          JsonFail(o.file, o.pointer,
                   "expected an integer for '" + d.name + "', got " + FormatNumber(o.value));
        break;
      case sdk::ParamType::kNumber:
        if (o.is_boolean) JsonFail(o.file, o.pointer, "expected a number for '" + d.name + "'");
        break;
    }
    if (o.value < d.min || o.value > d.max) {
      JsonFail(o.file, o.pointer,
               FormatNumber(o.value) + " is out of range [" + FormatNumber(d.min) + ", " +
                   FormatNumber(d.max) + "]" +
                   (d.unit.empty() || d.unit == "1" ? "" : " " + d.unit) + " for '" + d.name +
                   "' of plugin '" + plugin + "'");
    }
    params.Set(i, o.value);
  }
}

std::string ExecutableDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : exe.parent_path().string();
}

std::vector<std::string> DefaultPluginDirs() {
  std::vector<std::string> dirs;
  dirs.push_back((fs::path(ExecutableDir()) / ".." / "lib" / "pbs" / "plugins").lexically_normal());
  if (const char* env = std::getenv("PBS_PLUGIN_PATH")) {
    std::string s = env;
    std::size_t start = 0;
    while (start <= s.size()) {
      const std::size_t end = s.find(':', start);
      const std::string part =
          s.substr(start, end == std::string::npos ? std::string::npos : end - start);
      if (!part.empty()) dirs.push_back(part);
      if (end == std::string::npos) break;
      start = end + 1;
    }
  }
  return dirs;
}

PluginHost::PluginHost() = default;
PluginHost::~PluginHost() = default;

PluginInfo& PluginHost::Add(Manifest manifest) {
  for (const auto& p : plugins_) {
    if (p->manifest.name == manifest.name) {
      throw Error("two plugins named '" + manifest.name +
                  "': " + (p->manifest.file.empty() ? "(built in)" : p->manifest.file) + " and " +
                  (manifest.file.empty() ? "(built in)" : manifest.file));
    }
  }
  auto info = std::make_unique<PluginInfo>();
  info->manifest = std::move(manifest);
  plugins_.push_back(std::move(info));
  return *plugins_.back();
}

void PluginHost::ScanDir(const std::string& dir, bool must_exist) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    if (must_exist) throw Error(dir + ": plugin folder not found");
    return;
  }
  std::vector<fs::path> manifests;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".json") manifests.push_back(e.path());
  std::sort(manifests.begin(), manifests.end());
  for (const auto& m : manifests) {
    // The same folder reached twice (build dir and install dir can coincide) is read once.
    const std::string canonical = fs::weakly_canonical(m).string();
    bool seen = false;
    for (const auto& p : plugins_)
      if (!p->manifest.file.empty() && fs::weakly_canonical(p->manifest.file).string() == canonical)
        seen = true;
    if (!seen) Add(ReadManifest(m.string()));
  }
}

void PluginHost::ScanDefaultDirs() {
  const std::vector<std::string> dirs = DefaultPluginDirs();
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    // The first is the executable's own folder; the others were asked for in PBS_PLUGIN_PATH,
    // where a folder that is not there is most often a typo.
    std::error_code ec;
    if (i > 0 && !fs::is_directory(dirs[i], ec))
      throw Error("PBS_PLUGIN_PATH: no folder '" + dirs[i] +
                  "' (it holds ':'-separated plugin folders; fix it or unset it)");
    ScanDir(dirs[i]);
  }
}

void PluginHost::AddStaticPlugins() {
  for (const sdk::PluginEntry* e : sdk::StaticPluginEntries()) {
    if (Find(e->implementation)) continue;
    Manifest m;
    m.name = e->implementation;
    m.kind = e->kind;
    m.version = "built in";
    PluginInfo& info = Add(std::move(m));
    auto lib = std::make_shared<Library>();
    lib->entry = e;
    libraries_[info.manifest.name] = lib;
  }
}

const PluginInfo* PluginHost::Find(const std::string& name) const {
  for (const auto& p : plugins_)
    if (p->manifest.name == name) return p.get();
  return nullptr;
}

std::vector<std::string> PluginHost::Names(sdk::PluginKind kind) const {
  std::vector<std::string> names;
  for (const auto& p : plugins_)
    if (p->manifest.kind == kind) names.push_back(p->manifest.name);
  std::sort(names.begin(), names.end());
  return names;
}

const PluginInfo& PluginHost::Require(const std::string& name, sdk::PluginKind kind,
                                      const std::string& file, const std::string& pointer) {
  const PluginInfo* p = Find(name);
  if (!p || p->manifest.kind != kind) {
    std::vector<std::string> names = Names(kind);
    std::string msg = std::string("no ") + sdk::ToString(kind) + " plugin '" + name + "'" +
                      DidYouMean(name, names);
    if (p) msg += " ('" + name + "' is a " + sdk::ToString(p->manifest.kind) + ")";
    JsonFail(file, pointer, msg);
  }
  return Load(name);
}

const PluginInfo& PluginHost::Load(const std::string& name) {
  PluginInfo* info = const_cast<PluginInfo*>(Find(name));
  if (!info)
    throw Error("no plugin '" + name + "'" + DidYouMean(name, [&] {
                  std::vector<std::string> all;
                  for (const auto& p : plugins_) all.push_back(p->manifest.name);
                  return all;
                }()));
  if (info->loaded) return *info;
  std::shared_ptr<Library>& lib = libraries_[name];
  if (!lib) {
    lib = std::make_shared<Library>();
    try {
      lib->open = detail::OpenPluginLibrary(name, info->manifest.library);
    } catch (...) {
      lib.reset();
      throw;
    }
    lib->entry = lib->open.entry;
  }
  const sdk::PluginEntry* e = lib->entry;
  const std::string who = "plugin '" + name + "' (" +
                          (info->manifest.library.empty() ? "built in" : info->manifest.library) +
                          ")";
  if (e->abi_major != PBS_SDK_ABI_MAJOR) {
    const std::string found = std::to_string(e->abi_major) + "." + std::to_string(e->abi_minor);
    lib.reset();
    throw Error(who + ": ABI version " + found + ", this pbs expects " +
                std::to_string(PBS_SDK_ABI_MAJOR) + ".x (rebuild the plugin against this SDK)");
  }
  if (e->kind != info->manifest.kind) {
    // Compose the message before unloading: `e` points into the library.
    const std::string message = std::string("manifest says '") +
                                sdk::ToString(info->manifest.kind) +
                                "' but the library's plugin '" + e->implementation + "' is a '" +
                                sdk::ToString(e->kind) + "'";
    lib.reset();
    JsonFail(info->manifest.file, "/kind", message);
  }
  // Ask the code for its declarations once, with a throwaway object.
  sdk::Plugin* probe = e->create();
  std::vector<sdk::ParamDecl> decls = probe->Parameters();
  e->destroy(probe);
  std::vector<double> values;
  for (const auto& d : decls) values.push_back(d.default_value);
  sdk::Params params(decls, values);
  ApplyOverrides(name, info->manifest.parameters, params);
  info->implementation = e->implementation;
  info->abi_major = e->abi_major;
  info->abi_minor = e->abi_minor;
  info->decls = std::move(decls);
  info->defaults = std::move(params);
  info->loaded = true;
  return *info;
}

void PluginHost::LoadAll() {
  for (const auto& p : plugins_) Load(p->manifest.name);
}

sdk::Params PluginHost::ResolveParams(const std::string& name,
                                      const std::vector<ParamOverride>& overrides) {
  sdk::Params params = Load(name).defaults;
  ApplyOverrides(name, overrides, params);
  return params;
}

std::shared_ptr<const sdk::Plugin> PluginHost::CreatePlugin(const std::string& name,
                                                            sdk::PluginKind kind) {
  const PluginInfo& info = Load(name);
  if (info.manifest.kind != kind)
    throw Error("plugin '" + name + "' is a " + sdk::ToString(info.manifest.kind) + ", not a " +
                sdk::ToString(kind));
  std::shared_ptr<Library> lib = libraries_.at(name);
  sdk::Plugin* object = lib->entry->create();
  // The deleter holds the library: it stays loaded until the last object from it is gone.
  return std::shared_ptr<const sdk::Plugin>(
      object, [lib](const sdk::Plugin* p) { lib->entry->destroy(const_cast<sdk::Plugin*>(p)); });
}

}  // namespace pbs
