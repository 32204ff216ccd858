// Anchor of the statically linked built-in plugins (pbs::plugins): the plugin sources themselves
// are added by plugins/*/CMakeLists.txt. Linking this object library into a test executable keeps
// every built-in's PBS_REGISTER_PLUGIN registration (object files are never dropped by the linker).
#include "pbs/sdk/plugin.h"

namespace pbs::sdk {
/// How many plugins were linked statically; referenced by tests to check the registry.
std::size_t StaticPluginCount() {
  return StaticPluginEntries().size();
}
}  // namespace pbs::sdk
