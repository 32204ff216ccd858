// Libraries that break the plugin contract in one way each, chosen by PBS_TEST_BREAK at build
// time (tests/plugins/CMakeLists.txt): the host must refuse every one at load, naming the file
// and the reason, and never crash. The entry point is written by hand here, not with
// PBS_REGISTER_PLUGIN, so that it can lie.
#include <cmath>
#include <limits>
#include <stdexcept>

#include "pbs/sdk/base_map.h"

namespace {

using namespace pbs::sdk;

enum Break {
  kBreakAbiMajor,         // built for ABI 99.3
  kBreakAbiMinorNewer,    // built for a minor this host does not have yet
  kBreakOldAbi,           // built for ABI 1.0
  kBreakCompiler,         // built by another compiler
  kBreakLibraryAbi,       // built against the other libstdc++ ABI
  kBreakNullCreate,       // no create function
  kBreakNullDestroy,      // no destroy function
  kBreakNullName,         // no implementation name
  kBreakEmptyName,        // an empty implementation name
  kBreakBadKind,          // a kind that is none of the five
  kBreakCreateNull,       // create() returns null
  kBreakCreateThrows,     // the constructor throws std::runtime_error
  kBreakCreateThrowsInt,  // the constructor throws an int
  kBreakParamsThrow,      // Parameters() throws
  kBreakNanDefault,       // a parameter whose default is NaN
  kBreakMinAboveMax,      // a parameter whose min is above its max
  kBreakDefaultOutside,   // a parameter whose default is outside [min, max]
  kBreakDuplicateName,    // two parameters with one name
  kBreakIntegerFraction,  // an integer parameter with the default 1.5
  kBreakEntryThrows,      // the entry point itself throws
};
constexpr Break kBreak = PBS_TEST_BREAK;

class Map final : public BaseMap {
 public:
  Map() {
    if (kBreak == kBreakCreateThrows) throw std::runtime_error("out of stamps");
    if (kBreak == kBreakCreateThrowsInt) throw 42;
  }
  std::vector<ParamDecl> Parameters() const override {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    switch (kBreak) {
      case kBreakParamsThrow:
        throw std::logic_error("declarations not ready");
      case kBreakNanDefault:
        return {Number("radius_m", nan, 0, 10, "m", "radius")};
      case kBreakMinAboveMax:
        return {Number("radius_m", 2, 10, 0, "m", "radius")};
      case kBreakDefaultOutside:
        return {Number("radius_m", 12, 0, 10, "m", "radius")};
      case kBreakDuplicateName:
        return {Number("radius_m", 2, 0, 10, "m", "radius"),
                Number("radius_m", 3, 0, 10, "m", "radius again")};
      case kBreakIntegerFraction:
        return {Integer("rings", 1.5, 0, 10, "1", "rings")};
      default:
        return {Number("radius_m", 2, 0, 10, "m", "radius")};
    }
  }
  MapScope Scope() const override { return MapScope::kRobot; }
  MapKind Kind() const override { return MapKind::kInfluence; }
};

Plugin* Create() {
  if (kBreak == kBreakCreateNull) return nullptr;
  return new Map();
}
void Destroy(Plugin* p) {
  delete static_cast<Map*>(p);
}

}  // namespace

extern "C" __attribute__((visibility("default"))) const PluginEntry* pbs_plugin_entry_v1() {
  static PluginEntry entry = [] {
    PluginEntry e{kAbiMajor, kAbiMinor, ThisToolchain(), "broken", PluginKind::kBaseMap,
                  &Create,   &Destroy};
    switch (kBreak) {
      case kBreakAbiMajor:
        e.abi_major = 99, e.abi_minor = 3;
        break;
      case kBreakAbiMinorNewer:
        e.abi_minor = kAbiMinor + 1;
        break;
      case kBreakOldAbi:
        e.abi_major = 1, e.abi_minor = 0;
        break;
      case kBreakCompiler:
        e.toolchain.compiler = Toolchain::kClang, e.toolchain.compiler_major = 99;
        e.toolchain.description = "Clang 99.0.0";
        break;
      case kBreakLibraryAbi:
        e.toolchain.library_abi = e.toolchain.library_abi ? 0 : 1;
        break;
      case kBreakNullCreate:
        e.create = nullptr;
        break;
      case kBreakNullDestroy:
        e.destroy = nullptr;
        break;
      case kBreakNullName:
        e.implementation = nullptr;
        break;
      case kBreakEmptyName:
        e.implementation = "";
        break;
      case kBreakBadKind:
        e.kind = static_cast<PluginKind>(17);
        break;
      default:
        break;
    }
    return e;
  }();
  if (kBreak == kBreakEntryThrows) throw std::runtime_error("no entry today");
  return &entry;
}
