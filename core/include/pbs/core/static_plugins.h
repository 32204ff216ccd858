// Plugins linked into an executable instead of loaded from a library: the built-ins, as the unit
// tests, the benchmarks and the simulator's backend link them. Not part of the plugin SDK: a
// plugin author writes PBS_REGISTER_PLUGIN and builds a shared library; the in-tree build
// (cmake/PbsPlugin.cmake, pbs_builtin_plugin) compiles the same sources a second time with the
// entry point renamed per plugin and generates the call to RegisterStaticPlugins() that lists
// them. PluginHost::AddStaticPlugins() reads the list.
#pragma once

#include <initializer_list>
#include <vector>

#include "pbs/sdk/plugin.h"

namespace pbs {

/// A plugin's entry point (what PBS_REGISTER_PLUGIN defines).
using PluginEntryFunction = const sdk::PluginEntry* (*)();

/// Adds entry points to the static registry (called from generated code during static
/// initialisation). Returns true, so that a namespace-scope constant can hold the call.
bool RegisterStaticPlugins(std::initializer_list<PluginEntryFunction> entries);

/// Every entry point registered so far, in registration order.
const std::vector<PluginEntryFunction>& StaticPlugins();

}  // namespace pbs
