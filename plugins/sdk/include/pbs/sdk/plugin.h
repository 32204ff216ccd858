// The common half of the PBS plugin SDK: parameter declarations, the versioned entry point every
// plugin library exports, and the registration macro.
//
// This is the only folder of headers a plugin author includes. It is not a stable C ABI: the
// interfaces are C++ classes, so a plugin must be built with the same compiler (GCC 12 on
// Debian 12) and an SDK of the same major ABI version as the `pbs` that loads it. The host
// checks the major version and refuses a mismatch, naming the file and both versions.
//
// @code
//   #include <pbs/sdk/base_map.h>
//   class MyMap : public pbs::sdk::BaseMap { ... };
//   PBS_REGISTER_PLUGIN(MyMap, "my_map")
// @endcode
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#ifndef PBS_SDK_ABI_MAJOR
/// Bumped when an interface of the SDK changes incompatibly; the host refuses other majors.
/// 2: skills declare themselves (sdk::Skill::Declare) and report a kick's intent.
#define PBS_SDK_ABI_MAJOR 2
#endif
#ifndef PBS_SDK_ABI_MINOR
/// Bumped when the SDK grows compatibly (new optional virtuals at the end, new helpers).
/// 1: SkillContext::opponent_play (a field at the end: a plugin built against 2.0 reads its
/// prefix).
#define PBS_SDK_ABI_MINOR 1
#endif

#define PBS_SDK_API __attribute__((visibility("default")))

namespace pbs::sdk {

/// The five kinds of plugin PBS knows.
enum class PluginKind : std::uint8_t { kBaseMap, kFormula, kCondition, kSkill, kBackend };

/// The manifest spelling of a kind: "base_map", "formula", "condition", "skill", "backend".
inline const char* ToString(PluginKind kind) {
  switch (kind) {
    case PluginKind::kBaseMap:
      return "base_map";
    case PluginKind::kFormula:
      return "formula";
    case PluginKind::kCondition:
      return "condition";
    case PluginKind::kSkill:
      return "skill";
    case PluginKind::kBackend:
      return "backend";
  }
  return "unknown";
}

/// The type of a declared parameter. All values travel as double; the host checks that an
/// integer is integral and a boolean is 0 or 1 (JSON true/false are accepted for booleans).
enum class ParamType : std::uint8_t { kNumber, kInteger, kBoolean };

inline const char* ToString(ParamType type) {
  switch (type) {
    case ParamType::kNumber:
      return "number";
    case ParamType::kInteger:
      return "integer";
    case ParamType::kBoolean:
      return "boolean";
  }
  return "unknown";
}

/// One declared parameter: the code is the source of truth, JSON only overrides the default.
struct ParamDecl {
  std::string name;  ///< snake_case with a unit suffix where one applies: `radius_m`
  ParamType type = ParamType::kNumber;
  double default_value = 0;
  double min = 0;
  double max = 0;
  std::string unit;         ///< "m", "rad", "s", "1" for dimensionless
  std::string description;  ///< one line
};

/// Shorthand for declaring a number parameter.
inline ParamDecl Number(std::string name, double def, double min, double max, std::string unit,
                        std::string description) {
  return {std::move(name), ParamType::kNumber,    def, min, max,
          std::move(unit), std::move(description)};
}
inline ParamDecl Integer(std::string name, double def, double min, double max, std::string unit,
                         std::string description) {
  return {std::move(name), ParamType::kInteger,   def, min, max,
          std::move(unit), std::move(description)};
}
inline ParamDecl Boolean(std::string name, bool def, std::string description) {
  return {std::move(name), ParamType::kBoolean, def ? 1.0 : 0.0, 0, 1, "1", std::move(description)};
}

/// The resolved values of a plugin's parameters, in declaration order (code default, then the
/// manifest's override, then the strategy config's). Index with the position of the declaration
/// for speed in hot paths, or look up by name.
class Params {
 public:
  Params() = default;
  Params(std::vector<ParamDecl> decls, std::vector<double> values)
      : decls_(std::move(decls)), values_(std::move(values)) {}

  double operator[](std::size_t index) const { return values_[index]; }
  std::size_t size() const { return values_.size(); }
  const std::vector<ParamDecl>& decls() const { return decls_; }
  const std::vector<double>& values() const { return values_; }

  /// Value of the parameter called `name`; throws std::out_of_range naming it when undeclared.
  double Get(std::string_view name) const {
    for (std::size_t i = 0; i < decls_.size(); ++i)
      if (decls_[i].name == name) return values_[i];
    throw std::out_of_range("no parameter '" + std::string(name) + "'");
  }
  /// Replaces one value (used by the host and by live tuning; no range check here).
  void Set(std::size_t index, double value) { values_[index] = value; }

 private:
  std::vector<ParamDecl> decls_;
  std::vector<double> values_;
};

/// Base of every plugin object. Plugins are stateless: anything that must persist between ticks
/// (hysteresis memory, caches) lives in a context object the host owns and passes in.
class PBS_SDK_API Plugin {
 public:
  virtual ~Plugin() = default;
  /// The parameters this plugin reads, with defaults, ranges and units.
  virtual std::vector<ParamDecl> Parameters() const { return {}; }
};

/// What a plugin library's entry point returns. Plain data so the host can read the ABI version
/// before it touches any C++ object from the library.
struct PluginEntry {
  std::uint32_t abi_major;
  std::uint32_t abi_minor;
  const char* implementation;  ///< the name given to PBS_REGISTER_PLUGIN
  PluginKind kind;
  Plugin* (*create)();
  void (*destroy)(Plugin*);
};

/// The entry points of plugins linked statically into an executable (unit tests do this).
inline std::vector<const PluginEntry*>& StaticPluginEntries() {
  static std::vector<const PluginEntry*> entries;
  return entries;
}

}  // namespace pbs::sdk

/// The symbol every plugin library exports; the `_v1` names the entry-point layout, and the
/// ABI version inside it names the interfaces.
#define PBS_PLUGIN_ENTRY_SYMBOL "pbs_plugin_entry_v1"

#define PBS_DETAIL_CAT2(a, b) a##b
#define PBS_DETAIL_CAT(a, b) PBS_DETAIL_CAT2(a, b)

#define PBS_DETAIL_ENTRY_BODY(Class, name)                           \
  static const ::pbs::sdk::PluginEntry entry{                        \
      PBS_SDK_ABI_MAJOR,                                             \
      PBS_SDK_ABI_MINOR,                                             \
      name,                                                          \
      Class::kKind,                                                  \
      []() -> ::pbs::sdk::Plugin* { return new Class(); },           \
      [](::pbs::sdk::Plugin* p) { delete static_cast<Class*>(p); }}; \
  return &entry;

#if defined(PBS_PLUGIN_STATIC)
/// Registers `Class` as the plugin of this library. Built with PBS_PLUGIN_STATIC (unit tests
/// link built-ins statically) it adds the entry to StaticPluginEntries() instead of exporting it.
#define PBS_REGISTER_PLUGIN(Class, name)                                                           \
  namespace {                                                                                      \
  const ::pbs::sdk::PluginEntry* PBS_DETAIL_CAT(pbs_static_entry_, __LINE__)() {                   \
    PBS_DETAIL_ENTRY_BODY(Class, name)                                                             \
  }                                                                                                \
  [[maybe_unused]] const bool PBS_DETAIL_CAT(pbs_static_registered_, __LINE__) =                   \
      (::pbs::sdk::StaticPluginEntries().push_back(PBS_DETAIL_CAT(pbs_static_entry_, __LINE__)()), \
       true);                                                                                      \
  }
#else
#define PBS_REGISTER_PLUGIN(Class, name)                                           \
  extern "C" __attribute__((visibility("default"))) const ::pbs::sdk::PluginEntry* \
  pbs_plugin_entry_v1() {                                                          \
    PBS_DETAIL_ENTRY_BODY(Class, name)                                             \
  }
#endif
