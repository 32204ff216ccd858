#include "plugin_library.h"

#define BOOST_DLL_USE_STD_FS 1
#include <boost/dll/shared_library.hpp>

#include <dlfcn.h>

#include <filesystem>

#include "pbs/core/error.h"

namespace pbs::detail {

OpenLibrary OpenPluginLibrary(const std::string& plugin, const std::string& path) {
  const std::string who = "plugin '" + plugin + "' (" + path + ")";
  if (!std::filesystem::exists(path)) throw Error(who + ": library file not found");
  auto lib = std::make_shared<boost::dll::shared_library>();
  boost::dll::fs::error_code ec;
  lib->load(path, ec, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  if (ec || !lib->is_loaded()) {
    // Boost.DLL clears dlerror(); ask the loader once more for the reason a person can act on.
    std::string why = ec.message();
    if (void* h = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL)) {
      dlclose(h);
    } else if (const char* e = dlerror()) {
      why = e;
    }
    throw Error(who + ": cannot load library: " + why);
  }
  if (!lib->has(PBS_PLUGIN_ENTRY_SYMBOL)) {
    throw Error(who + ": no entry point '" PBS_PLUGIN_ENTRY_SYMBOL
                      "' (was the plugin registered with PBS_REGISTER_PLUGIN?)");
  }
  auto& fn = lib->get<const sdk::PluginEntry*()>(PBS_PLUGIN_ENTRY_SYMBOL);
  const sdk::PluginEntry* entry = fn();
  if (!entry) throw Error(who + ": entry point returned nothing");
  return {std::shared_ptr<void>(lib, lib.get()), entry};
}

}  // namespace pbs::detail
