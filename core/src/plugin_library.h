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

/// "" when `path` is an ELF shared library for this machine whose headers and loadable segments
/// lie inside the file, else why not ("truncated: 4096 bytes, its segment 2 ends at 12288
/// bytes"). The loader maps segments without checking them against the file's size, and a
/// truncated library then dies with SIGBUS inside dlopen(): this runs first.
std::string CheckElfFile(const std::string& path);

/// Checks `path` (CheckElfFile), opens it and calls its entry point; throws pbs::Error
/// "plugin 'NAME' (PATH): REASON".
OpenLibrary OpenPluginLibrary(const std::string& plugin, const std::string& path);

}  // namespace pbs::detail
