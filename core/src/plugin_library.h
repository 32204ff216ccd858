// Internal: the Boost.DLL half of the plugin host, kept in its own translation unit so only one
// file of core pays for Boost's headers.
#pragma once

#include <memory>
#include <string>

#include "pbs/sdk/plugin.h"

namespace pbs::detail {

/// An open plugin library and its entry point.
struct OpenLibrary {
  std::shared_ptr<void> handle;  ///< keeps the library loaded
  const sdk::PluginEntry* entry = nullptr;
};

/// Opens `path` and calls its entry point; throws pbs::Error "plugin 'NAME' (PATH): REASON".
OpenLibrary OpenPluginLibrary(const std::string& plugin, const std::string& path);

}  // namespace pbs::detail
