#include "pbs/core/plugin_host.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "pbs/core/error.h"
#include "pbs/core/json.h"
#include "pbs/core/plugin_faults.h"
#include "pbs/core/static_plugins.h"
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

bool RegisterStaticPlugins(std::initializer_list<PluginEntryFunction> entries) {
  std::vector<PluginEntryFunction>& all =
      const_cast<std::vector<PluginEntryFunction>&>(StaticPlugins());
  all.insert(all.end(), entries.begin(), entries.end());
  return true;
}

const std::vector<PluginEntryFunction>& StaticPlugins() {
  static std::vector<PluginEntryFunction> entries;
  return entries;
}

void PluginHost::AddStaticPlugins() {
  for (const PluginEntryFunction entry : StaticPlugins()) {
    const sdk::PluginEntry* e = entry();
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

namespace {

// What a library's entry point claims, checked before anything of it is called. The layout
// past the first two fields is this major's, so nothing else is read for another major.
std::string CheckEntry(const sdk::PluginEntry& e, sdk::PluginKind manifest_kind,
                       const std::string& manifest_file, std::string* kind_error) {
  const std::string found = std::to_string(e.abi_major) + "." + std::to_string(e.abi_minor);
  if (e.abi_major != sdk::kAbiMajor)
    return "ABI version " + found + ", this pbs expects " + std::to_string(sdk::kAbiMajor) +
           ".x (rebuild the plugin against this SDK)";
  if (e.abi_minor > sdk::kAbiMinor)
    return "ABI version " + found + " is newer than this pbs's " + std::to_string(sdk::kAbiMajor) +
           "." + std::to_string(sdk::kAbiMinor) +
           " (it may use what this pbs does not have: update pbs, or rebuild the plugin against "
           "this SDK)";
  if (const std::string why = CheckToolchain(e.toolchain, sdk::ThisToolchain()); !why.empty())
    return why;
  if (!e.implementation || !*e.implementation)
    return "the entry point has no implementation name (PBS_REGISTER_PLUGIN's second argument)";
  if (static_cast<int>(e.kind) >= sdk::kPluginKindCount)
    return "the entry point's kind " + std::to_string(static_cast<int>(e.kind)) +
           " is not a plugin kind";
  if (!e.create || !e.destroy)
    return std::string("the entry point has no ") + (e.create ? "destroy" : "create") + " function";
  if (e.kind != manifest_kind) {
    *kind_error = manifest_file;
    return std::string("manifest says '") + sdk::ToString(manifest_kind) +
           "' but the library's plugin '" + e.implementation + "' is a '" + sdk::ToString(e.kind) +
           "'";
  }
  return "";
}

// One object from the library's create(), or why not.
sdk::Plugin* CreateChecked(const sdk::PluginEntry& e, std::string* why) {
  sdk::Plugin* object = nullptr;
  try {
    object = e.create();
  } catch (...) {
    *why = "create() " + DescribeCurrentException();
    return nullptr;
  }
  if (!object) *why = "create() returned null";
  return object;
}

}  // namespace

std::string CheckParamDecls(const std::vector<sdk::ParamDecl>& decls) {
  for (std::size_t i = 0; i < decls.size(); ++i) {
    const sdk::ParamDecl& d = decls[i];
    if (d.name.empty()) return "parameter " + std::to_string(i) + " has no name";
    const std::string who = "parameter '" + d.name + "'";
    for (std::size_t j = 0; j < i; ++j)
      if (decls[j].name == d.name) return who + " is declared twice";
    if (std::isnan(d.default_value)) return who + ": default nan is not a number";
    if (!std::isfinite(d.default_value))
      return who + ": default " + FormatNumber(d.default_value) + " is not finite";
    if (std::isnan(d.min) || std::isnan(d.max)) return who + ": min or max is not a number";
    if (d.min > d.max)
      return who + ": min " + FormatNumber(d.min) + " is above max " + FormatNumber(d.max);
    if (d.default_value < d.min || d.default_value > d.max)
      return who + ": default " + FormatNumber(d.default_value) + " is outside [" +
             FormatNumber(d.min) + ", " + FormatNumber(d.max) + "]";
    switch (d.type) {
      case sdk::ParamType::kInteger:
        for (const double v : {d.default_value, d.min, d.max})
          if (std::isfinite(v) && std::floor(v) != v)
            return who + ": an integer with " + FormatNumber(v) + " in its declaration";
        break;
      case sdk::ParamType::kBoolean:
        if (d.min != 0 || d.max != 1) return who + ": a boolean's range must be [0, 1]";
        if (d.default_value != 0 && d.default_value != 1)
          return who + ": a boolean's default must be 0 or 1, not " + FormatNumber(d.default_value);
        break;
      case sdk::ParamType::kNumber:
        break;
      default:
        return who + ": type " + std::to_string(static_cast<int>(d.type)) + " is not a type";
    }
  }
  return "";
}

std::string ToolchainText(const sdk::Toolchain& t) {
  std::string s;
  switch (t.compiler) {
    case sdk::Toolchain::kGcc:
      s = "GCC " + std::to_string(t.compiler_major);
      break;
    case sdk::Toolchain::kClang:
      s = "Clang " + std::to_string(t.compiler_major);
      break;
    default:
      s = "an unknown compiler";
  }
  if (t.description && *t.description) s += std::string(" (") + t.description + ")";
  switch (t.library) {
    case sdk::Toolchain::kLibstdcxx:
      s += t.library_abi ? ", libstdc++ with the C++11 ABI" : ", libstdc++ with the old ABI";
      break;
    case sdk::Toolchain::kLibcxx:
      s += ", libc++ ABI " + std::to_string(t.library_abi);
      break;
    default:
      s += ", an unknown C++ library";
  }
  return s + ", C++ " + std::to_string(t.cplusplus);
}

std::string CheckToolchain(const sdk::Toolchain& plugin, const sdk::Toolchain& host) {
  if (plugin.compiler == host.compiler && plugin.compiler_major == host.compiler_major &&
      plugin.library == host.library && plugin.library_abi == host.library_abi)
    return "";
  return "built with " + ToolchainText(plugin) + ", this pbs with " + ToolchainText(host) +
         " (C++ classes cross the boundary: rebuild the plugin with the same compiler and "
         "library)";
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
  const std::string who = "plugin '" + name + "' (" +
                          (info->manifest.library.empty() ? "built in" : info->manifest.library) +
                          ")";
  try {
    std::shared_ptr<Library>& lib = libraries_[name];
    if (!lib) {
      auto opened = std::make_shared<Library>();
      opened->open = detail::OpenPluginLibrary(name, info->manifest.library);
      opened->entry = opened->open.entry;
      lib = std::move(opened);
    }
    // Everything read from the entry is copied before a refusal unloads the library.
    const sdk::PluginEntry* e = lib->entry;
    std::string kind_file;
    std::string why = CheckEntry(*e, info->manifest.kind, info->manifest.file, &kind_file);
    if (!why.empty()) {
      lib.reset();
      libraries_.erase(name);
      if (!kind_file.empty()) JsonFail(kind_file, "/kind", why);
      throw Error(who + ": " + why);
    }
    // Ask the code for its declarations once, with a throwaway object.
    std::vector<sdk::ParamDecl> decls;
    sdk::Plugin* probe = CreateChecked(*e, &why);
    if (probe) {
      try {
        decls = probe->Parameters();
      } catch (...) {
        why = "Parameters() " + DescribeCurrentException();
      }
      e->destroy(probe);
    }
    if (why.empty()) why = CheckParamDecls(decls);
    if (!why.empty()) {
      libraries_.erase(name);
      throw Error(who + ": " + why);
    }
    std::vector<double> values;
    for (const auto& d : decls) values.push_back(d.default_value);
    sdk::Params params(decls, values);
    ApplyOverrides(name, info->manifest.parameters, params);
    info->implementation = e->implementation;
    info->abi_major = e->abi_major;
    info->abi_minor = e->abi_minor;
    info->toolchain = ToolchainText(e->toolchain);
    info->decls = std::move(decls);
    info->defaults = std::move(params);
    info->loaded = true;
    info->error.clear();
    return *info;
  } catch (const std::exception& e) {
    info->error = e.what();
    throw;
  }
}

void PluginHost::LoadAll() {
  for (const auto& p : plugins_) Load(p->manifest.name);
}

std::vector<std::string> PluginHost::LoadAllKeepGoing() {
  std::vector<std::string> refusals;
  for (const auto& p : plugins_) {
    try {
      Load(p->manifest.name);
    } catch (const std::exception& e) {
      refusals.push_back(e.what());
    }
  }
  return refusals;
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
  std::string why;
  sdk::Plugin* object = CreateChecked(*lib->entry, &why);
  if (!object)
    throw Error("plugin '" + name + "' (" +
                (info.manifest.library.empty() ? "built in" : info.manifest.library) + "): " + why);
  // The deleter holds the library: it stays loaded until the last object from it is gone.
  return std::shared_ptr<const sdk::Plugin>(
      object, [lib](const sdk::Plugin* p) { lib->entry->destroy(const_cast<sdk::Plugin*>(p)); });
}

std::shared_ptr<sdk::BackendSession> OpenBackendSession(PluginHost& host, const std::string& name,
                                                        const std::string& options_json,
                                                        const sdk::Params& params) {
  std::shared_ptr<const sdk::Backend> backend = host.Create<sdk::Backend>(name);
  std::unique_ptr<sdk::BackendSession> session = backend->Open(options_json, params);
  if (!session) throw Error("backend '" + name + "': Open() returned no session");
  // The deleter holds the backend, and the backend its library: the session's code (its
  // destructor included) stays mapped until the session is gone.
  sdk::BackendSession* raw = session.release();
  return std::shared_ptr<sdk::BackendSession>(raw, [backend](sdk::BackendSession* s) { delete s; });
}

}  // namespace pbs
