// The common half of the PBS plugin SDK: parameter declarations, the versioned entry point every
// plugin library exports, and the registration macro. docs/plugins.md tells the whole contract.
//
// This is the only folder of headers a plugin author includes. It is not a C ABI: the interfaces
// are C++ classes, so the contract between a plugin and the `pbs` that loads it is
//   - the same ABI major version (PBS_SDK_ABI_MAJOR); a different major is refused;
//   - an ABI minor no newer than the host's: a minor only adds (helpers, new virtuals at the end
//     of a class, which the host calls only on plugins whose minor has them; see "Versions");
//     a plugin built against a newer minor may need what this host lacks, so it is refused;
//   - the same compiler and major version, and the same standard library and its ABI, as the
//     `pbs` (GCC 12 and libstdc++ with the C++11 ABI on Debian 12); the entry records them
//     (Toolchain) and the host refuses a mismatch, naming both;
//   - noexcept-or-contained: every plugin function either returns a value inside its documented
//     range or throws. The host catches what a call made during a tick throws, and treats a
//     result out of range the same way: the fault names the plugin and the call, is counted,
//     recorded in the log and shown, and the call falls back (docs/plugins.md, "Faults").
//     What cannot be contained in-process is the plugin's to avoid: crashing, hanging, exiting,
//     throwing from a destructor.
// The host checks the rest at load and refuses the library, naming its file and the reason: the
// entry point itself (present, non-null create/destroy, implementation name, kind), the ELF
// file against its program headers (a truncated library would crash the loader), and the
// parameter declarations (finite default inside [min, max], unique names).
//
// @code
//   #include <pbs/sdk/base_map.h>
//   class MyMap : public pbs::sdk::BaseMap { ... };
//   PBS_REGISTER_PLUGIN(MyMap, "my_map")
// @endcode
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

// The ABI version is the SDK's, never the includer's: a plugin that could claim another version
// would be loaded against interfaces it was not built with.
#if defined(PBS_SDK_ABI_MAJOR) || defined(PBS_SDK_ABI_MINOR)
#error "PBS_SDK_ABI_MAJOR / PBS_SDK_ABI_MINOR are set by the PBS SDK; do not define them"
#endif
/// Bumped when an interface of the SDK changes incompatibly; the host refuses other majors.
/// 2: skills declare themselves (sdk::Skill::Declare) and report a kick's intent; the entry
/// records the toolchain; parameters are read by key.
#define PBS_SDK_ABI_MAJOR 2
/// Bumped when the SDK grows compatibly (new optional virtuals at the end, new helpers); reset to
/// 0 with each major. 1: SkillContext::opponent_play (a field at the end: a plugin built against
/// 2.0 reads its prefix).
#define PBS_SDK_ABI_MINOR 1

#define PBS_SDK_API __attribute__((visibility("default")))

namespace pbs::sdk {

/// The ABI this header describes (the macros above, as constants the entry point is built from).
inline constexpr std::uint32_t kAbiMajor = PBS_SDK_ABI_MAJOR;
inline constexpr std::uint32_t kAbiMinor = PBS_SDK_ABI_MINOR;

/// True when a plugin built against ABI minor `plugin_minor` has what minor `since` added. The
/// host asks this before calling a virtual added in a later minor: an older plugin has no vtable
/// slot for it, so the host uses the documented default instead.
///
/// Versions (minor: what it added):
///   2.0  skill declarations (Skill::Declare, roles, argument declarations, ball intent), the
///        entry point with the toolchain, parameter tables and keys (ParamTable, ParamKey).
constexpr bool HasMinor(std::uint32_t plugin_minor, std::uint32_t since) {
  return plugin_minor >= since;
}

/// The five kinds of plugin PBS knows.
enum class PluginKind : std::uint8_t { kBaseMap, kFormula, kCondition, kSkill, kBackend };
inline constexpr int kPluginKindCount = 5;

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

/// One declared parameter as the host keeps it: the code is the source of truth, JSON only
/// overrides the default.
struct ParamDecl {
  std::string name;  ///< snake_case with a unit suffix where one applies: `radius_m`
  ParamType type = ParamType::kNumber;
  double default_value = 0;
  double min = 0;
  double max = 0;
  std::string unit;         ///< "m", "rad", "s", "1" for dimensionless
  std::string description;  ///< one line
};

/// One declared parameter as a plugin writes it: a literal, so that a ParamTable can check it
/// and find it by name when the plugin is compiled. Converts to a ParamDecl.
struct ParamSpec {
  std::string_view name;
  ParamType type = ParamType::kNumber;
  double default_value = 0;
  double min = 0;
  double max = 0;
  std::string_view unit;
  std::string_view description;

  operator ParamDecl() const {  // NOLINT: a spec is a declaration, implicitly
    return {std::string(name),       type, default_value, min, max, std::string(unit),
            std::string(description)};
  }
};

/// Shorthand for declaring a number parameter.
constexpr ParamSpec Number(std::string_view name, double def, double min, double max,
                           std::string_view unit, std::string_view description) {
  return {name, ParamType::kNumber, def, min, max, unit, description};
}
constexpr ParamSpec Integer(std::string_view name, double def, double min, double max,
                            std::string_view unit, std::string_view description) {
  return {name, ParamType::kInteger, def, min, max, unit, description};
}
constexpr ParamSpec Boolean(std::string_view name, bool def, std::string_view description) {
  return {name, ParamType::kBoolean, def ? 1.0 : 0.0, 0, 1, "1", description};
}

/// Where a declared parameter's value is, found by its name when the plugin is compiled
/// (ParamTable::Key): a plugin reads `params[kRadius]`, never a position it must keep in step
/// with its declarations by hand.
class ParamKey {
 public:
  constexpr std::size_t index() const { return index_; }
  constexpr ParamType type() const { return type_; }

 private:
  template <std::size_t N>
  friend class ParamTable;
  constexpr ParamKey(std::size_t index, ParamType type) : index_(index), type_(type) {}
  std::size_t index_;
  ParamType type_;
};

/// A plugin's parameter declarations, checked when the plugin is compiled: names unique and
/// non-empty, min <= max, the default finite and inside [min, max] (a broken table does not
/// compile). Parameters() returns Decls(); each value is read through the Key() of its name.
///
/// @code
///   constexpr pbs::sdk::ParamTable kParams{
///       pbs::sdk::Number("radius_m", 2.0, 0.5, 8.0, "m", "distance of the warmest ring"),
///       pbs::sdk::Boolean("invert", false, "cold ring instead of a warm one")};
///   constexpr pbs::sdk::ParamKey kRadius = kParams.Key("radius_m");  // a typo does not compile
///   ...
///   std::vector<pbs::sdk::ParamDecl> Parameters() const override { return kParams.Decls(); }
///   double StampRadius(const pbs::sdk::Params& p) const override { return p[kRadius] + 1; }
/// @endcode
template <std::size_t N>
class ParamTable {
 public:
  template <class... Specs>
  constexpr explicit ParamTable(const Specs&... specs) : specs_{specs...} {
    for (std::size_t i = 0; i < N; ++i) {
      const ParamSpec& s = specs_[i];
      if (s.name.empty()) throw std::logic_error("a parameter without a name");
      for (std::size_t j = 0; j < i; ++j)
        if (specs_[j].name == s.name) throw std::logic_error("two parameters with one name");
      // NaN compares false with everything: each test is written so that NaN fails it.
      if (!(s.min <= s.max)) throw std::logic_error("a parameter's min is above its max");
      if (!(s.default_value >= s.min && s.default_value <= s.max))
        throw std::logic_error("a parameter's default is outside [min, max] (or not a number)");
    }
  }

  /// The key of the parameter called `name`; a name this table does not declare is a compile
  /// error ("no parameter of that name in this table").
  consteval ParamKey Key(std::string_view name) const {
    for (std::size_t i = 0; i < N; ++i)
      if (specs_[i].name == name) return ParamKey(i, specs_[i].type);
    throw std::logic_error("no parameter of that name in this table");
  }

  /// The declarations, in table order (what Plugin::Parameters() returns).
  std::vector<ParamDecl> Decls() const { return std::vector<ParamDecl>(specs_, specs_ + N); }
  constexpr std::span<const ParamSpec> specs() const { return {specs_, N}; }
  static constexpr std::size_t size() { return N; }

 private:
  ParamSpec specs_[N];
};
template <class... Specs>
ParamTable(const Specs&...) -> ParamTable<sizeof...(Specs)>;

/// The resolved values of a plugin's parameters, in declaration order (code default, then the
/// manifest's override, then the strategy config's). A plugin reads them by key
/// (`params[kRadius]`) or, where speed does not matter, by name (Get).
class Params {
 public:
  Params() = default;
  Params(std::vector<ParamDecl> decls, std::vector<double> values)
      : decls_(std::move(decls)), values_(std::move(values)) {}

  /// The value of the parameter `key` names (keys come from the table Parameters() returned).
  double operator[](ParamKey key) const { return values_[key.index()]; }
  std::size_t size() const { return values_.size(); }
  const std::vector<ParamDecl>& decls() const { return decls_; }
  const std::vector<double>& values() const { return values_; }

  /// Value of the parameter called `name`; throws std::out_of_range naming it when undeclared.
  double Get(std::string_view name) const {
    for (std::size_t i = 0; i < decls_.size(); ++i)
      if (decls_[i].name == name) return values_[i];
    throw std::out_of_range("no parameter '" + std::string(name) + "'");
  }
  /// Replaces the value of declaration `index` (the host and live tuning; no range check here).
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
  /// The parameters this plugin reads, with defaults, ranges and units (a ParamTable's Decls()).
  virtual std::vector<ParamDecl> Parameters() const { return {}; }
};

/// What built a plugin (or the host): compared at load, since C++ objects cross the boundary.
/// Plain data; `description` is for messages only.
struct Toolchain {
  enum : std::uint32_t { kOtherCompiler = 0, kGcc = 1, kClang = 2 };
  enum : std::uint32_t { kOtherLibrary = 0, kLibstdcxx = 1, kLibcxx = 2 };
  std::uint32_t compiler;        ///< kGcc, kClang or kOtherCompiler
  std::uint32_t compiler_major;  ///< __GNUC__ or __clang_major__
  std::uint32_t library;         ///< the C++ standard library: kLibstdcxx, kLibcxx, other
  std::uint32_t library_abi;     ///< _GLIBCXX_USE_CXX11_ABI, or libc++'s _LIBCPP_ABI_VERSION
  std::uint32_t cplusplus;       ///< __cplusplus: the language standard
  const char* description;       ///< the compiler's own version text (__VERSION__)
};

/// The toolchain compiling this translation unit (a plugin's entry, or the host).
constexpr Toolchain ThisToolchain() {
  Toolchain t{Toolchain::kOtherCompiler, 0, Toolchain::kOtherLibrary, 0, __cplusplus, __VERSION__};
#if defined(__clang__)
  t.compiler = Toolchain::kClang;
  t.compiler_major = __clang_major__;
#elif defined(__GNUC__)
  t.compiler = Toolchain::kGcc;
  t.compiler_major = __GNUC__;
#endif
#if defined(_LIBCPP_VERSION)
  t.library = Toolchain::kLibcxx;
  t.library_abi = _LIBCPP_ABI_VERSION;
#elif defined(__GLIBCXX__)
  t.library = Toolchain::kLibstdcxx;
  t.library_abi = _GLIBCXX_USE_CXX11_ABI;
#endif
  return t;
}

/// What a plugin library's entry point returns. Plain data so the host can check it before it
/// touches any C++ object from the library. The first two fields are the same in every version
/// (so any host can say which ABI a library was built for); the rest is this major's layout.
struct PluginEntry {
  std::uint32_t abi_major;
  std::uint32_t abi_minor;
  Toolchain toolchain;
  const char* implementation;  ///< the name given to PBS_REGISTER_PLUGIN
  PluginKind kind;
  Plugin* (*create)();
  void (*destroy)(Plugin*);
};

}  // namespace pbs::sdk

/// The symbol every plugin library exports: a function returning a PluginEntry whose first two
/// fields are the ABI major and minor. That much never changes; the major says the rest.
#define PBS_PLUGIN_ENTRY_SYMBOL "pbs_plugin_entry_v1"

/// Registers `Class` (a Plugin with `static constexpr PluginKind kKind`) as the plugin of this
/// library under `name`: exports the entry point the host looks for. One per library.
#define PBS_REGISTER_PLUGIN(Class, name)                                           \
  extern "C" __attribute__((visibility("default"))) const ::pbs::sdk::PluginEntry* \
  pbs_plugin_entry_v1() {                                                          \
    static const ::pbs::sdk::PluginEntry entry{                                    \
        ::pbs::sdk::kAbiMajor,                                                     \
        ::pbs::sdk::kAbiMinor,                                                     \
        ::pbs::sdk::ThisToolchain(),                                               \
        name,                                                                      \
        Class::kKind,                                                              \
        []() -> ::pbs::sdk::Plugin* { return new Class(); },                       \
        [](::pbs::sdk::Plugin* p) { delete static_cast<Class*>(p); }};             \
    return &entry;                                                                 \
  }
