// The plugin host: finds plugin manifests, loads plugin libraries with Boost.DLL, checks their
// ABI version, resolves their parameters (code default, manifest, strategy config) and creates
// plugin objects that keep their library loaded for as long as they live.
// Not for deciding which plugins a strategy uses: the strategy config names them.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "pbs/sdk/plugin.h"

namespace pbs {

/// A parameter override read from JSON (a manifest's or a config's), kept with where it was.
struct ParamOverride {
  std::string name;
  double value = 0;
  bool is_boolean = false;  ///< written as true/false
  bool is_integer = false;  ///< written without a fraction
  std::string file;
  std::string pointer;
};

/// What a manifest says of one plugin.
struct Manifest {
  std::string file;  ///< the manifest's path ("" for statically linked built-ins)
  std::string name;  ///< unique among all plugins found
  sdk::PluginKind kind = sdk::PluginKind::kBaseMap;
  std::string version;
  std::string library;  ///< resolved path of the library ("" when static)
  std::string description;
  std::vector<ParamOverride> parameters;
};

/// One plugin the host knows, and (once loaded) what its code declares.
struct PluginInfo {
  Manifest manifest;
  bool loaded = false;
  std::string implementation;  ///< the name its library registered
  std::uint32_t abi_major = 0, abi_minor = 0;
  std::vector<sdk::ParamDecl> decls;  ///< declared in code
  sdk::Params defaults;               ///< code defaults with the manifest's overrides applied
};

/// Where manifests are looked for, in order: the build's plugin folder, the install folder
/// (both `<folder of the executable>/../lib/pbs/plugins`), each folder of PBS_PLUGIN_PATH
/// (':'-separated), then folders named in the strategy config.
std::vector<std::string> DefaultPluginDirs();

/// Folder of the running executable.
std::string ExecutableDir();

class PluginHost {
 public:
  PluginHost();
  ~PluginHost();
  PluginHost(const PluginHost&) = delete;
  PluginHost& operator=(const PluginHost&) = delete;

  /// Reads every `*.json` manifest in `dir` (sorted by name). A missing folder is skipped when
  /// `must_exist` is false. Throws on a bad manifest or a second plugin with a known name.
  void ScanDir(const std::string& dir, bool must_exist = false);
  /// ScanDir over DefaultPluginDirs().
  void ScanDefaultDirs();
  /// Adds the plugins linked into this executable (PBS_PLUGIN_STATIC), named by implementation.
  /// A name already found in a manifest keeps the manifest's entry.
  void AddStaticPlugins();

  /// Loads the library of `name` (if not yet) and checks it; throws naming the plugin and reason.
  const PluginInfo& Load(const std::string& name);
  /// Loads every plugin found (what `pbs plugins` shows); throws on the first failure.
  void LoadAll();

  const std::vector<std::unique_ptr<PluginInfo>>& plugins() const { return plugins_; }
  const PluginInfo* Find(const std::string& name) const;
  /// Names of all plugins of a kind, sorted.
  std::vector<std::string> Names(sdk::PluginKind kind) const;
  /// The plugin called `name` of `kind`; otherwise throws "FILE: POINTER: no KIND plugin 'x'
  /// (did you mean 'y'?)" naming where the name was read.
  const PluginInfo& Require(const std::string& name, sdk::PluginKind kind, const std::string& file,
                            const std::string& pointer);

  /// Parameters of `name`: its defaults with `overrides` applied, each checked for name, type
  /// and range against the declarations.
  sdk::Params ResolveParams(const std::string& name,
                            const std::vector<ParamOverride>& overrides = {});

  /// A new object of plugin `name`, which must be of kind T::kKind. It keeps the library loaded.
  template <class T>
  std::shared_ptr<const T> Create(const std::string& name) {
    return std::static_pointer_cast<const T>(CreatePlugin(name, T::kKind));
  }
  std::shared_ptr<const sdk::Plugin> CreatePlugin(const std::string& name, sdk::PluginKind kind);

 private:
  struct Library;
  PluginInfo& Add(Manifest manifest);

  std::vector<std::unique_ptr<PluginInfo>> plugins_;
  std::map<std::string, std::shared_ptr<Library>> libraries_;  // by plugin name
};

/// Checks overrides against declarations and applies them to `params` (used for manifests and
/// configs alike). Throws "FILE: POINTER: ..." for an unknown name, a wrong type or a value out
/// of range.
void ApplyOverrides(const std::string& plugin, const std::vector<ParamOverride>& overrides,
                    sdk::Params& params);

}  // namespace pbs
