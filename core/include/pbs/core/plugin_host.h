// The plugin host: finds plugin manifests, loads plugin libraries with Boost.DLL, checks them
// against the SDK's contract (pbs/sdk/plugin.h: the ELF file, the entry point, the ABI version,
// the toolchain, the parameter declarations), resolves their parameters (code default,
// manifest, strategy config) and creates plugin objects that keep their library loaded for as
// long as they live. Every refusal names the plugin, its file and the reason.
// Not for deciding which plugins a strategy uses (the strategy config names them), nor for the
// faults of plugin calls in a tick (plugin_faults.h).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "pbs/sdk/backend.h"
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
  std::string toolchain;              ///< what built it (ToolchainText)
  std::vector<sdk::ParamDecl> decls;  ///< declared in code
  sdk::Params defaults;               ///< code defaults with the manifest's overrides applied
  std::string error;                  ///< why the last Load() refused it ("" when it did not)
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
  /// Loads every plugin found; throws on the first failure.
  void LoadAll();
  /// Loads every plugin found and keeps going past a refusal (what `pbs plugins` shows): returns
  /// the refusals' messages, in the plugins' order; each refused PluginInfo has its `error`.
  std::vector<std::string> LoadAllKeepGoing();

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

/// "" when a plugin's declarations keep the SDK's rules, else the first broken one: "parameter
/// 'x': default nan is not a number" (names non-empty and unique; default, min and max numbers,
/// min <= max, the default inside [min, max]; integers integral; booleans 0 or 1).
std::string CheckParamDecls(const std::vector<sdk::ParamDecl>& decls);

/// "" when a plugin built by `plugin` may be loaded by a host built by `host` (same compiler and
/// major version, same standard library and ABI), else why not, naming both.
std::string CheckToolchain(const sdk::Toolchain& plugin, const sdk::Toolchain& host);
/// "GCC 12 (12.2.0), libstdc++ with the C++11 ABI, C++ 202002".
std::string ToolchainText(const sdk::Toolchain& t);

/// A backend session that keeps the backend's library loaded for as long as it lives (the
/// session's code is in that library, and Backend::Open's unique_ptr alone would not hold it).
/// Use this, never backend->Open() directly. Throws what Open() throws, naming the plugin.
std::shared_ptr<sdk::BackendSession> OpenBackendSession(PluginHost& host, const std::string& name,
                                                        const std::string& options_json,
                                                        const sdk::Params& params);

}  // namespace pbs
