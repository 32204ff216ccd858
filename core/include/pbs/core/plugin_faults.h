// Containing what plugins do wrong while the strategy runs: the other half of the SDK's
// "noexcept-or-contained" contract (pbs/sdk/plugin.h, docs/plugins.md "Faults").
//
// Every call the tick makes into a plugin goes through Contain(): whatever the call throws (a
// std::exception, or anything else) is caught there and becomes a PluginFault naming the plugin
// and the call; a result outside its documented range is reported the same way (Report). The
// caller then takes the call's documented fallback (a formula's edge scores 0, a condition does
// not hold, a base map contributes nothing, a robot keeps its previous command or Stops) and the
// tick goes on. PluginFaults keeps this tick's faults (for the decision record) and the counts
// since the start (for the station's status and the GUI).
// Not for load-time problems (the plugin host refuses those, naming the file) and not for
// crashes: a plugin that dereferences null takes the process with it.
//
// @code
//   PluginFaults faults;
//   faults.BeginTick(time_s);
//   double p = 0;
//   if (Contain(&faults, "pass_probability", "Probability",
//               [&] { p = f->Probability(q, ps, nullptr); }))
//     if (!(p >= 0 && p <= 1)) faults.Report("pass_probability", "Probability", OutOfRange(p, 0,
//     1));
// @endcode
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "pbs/core/error.h"
#include "pbs/core/json.h"

namespace pbs {

/// One kind of fault in one tick: a plugin, one of its calls, what went wrong, how often.
struct PluginFault {
  std::string plugin;       ///< the manifest's name (what configs and trees call it)
  std::string call;         ///< the SDK function: "Probability", "Evaluate", "Placements", ...
  std::string what;         ///< "threw std::runtime_error: boom", "returned nan, outside [0, 1]"
  std::uint64_t count = 1;  ///< calls that failed so in the tick (the first one's `what`)
  double time_s = 0;        ///< the tick's time
};

/// A plugin call failed where nobody contains it (a component used without a PluginFaults).
class PluginError : public Error {
 public:
  using Error::Error;
};

/// "threw std::runtime_error: MESSAGE", "threw a non-standard exception (int)": the exception
/// in flight, for a message. Call only inside a catch block.
std::string DescribeCurrentException();

/// "returned nan, outside [0, 1]" and the like: a result outside its documented range.
std::string OutOfRange(double value, double min, double max);

class PluginFaults {
 public:
  /// Starts a tick: its list empties, the counts since the start stay.
  void BeginTick(double time_s);
  /// A fault of `plugin` in `call`: merged with the tick's fault of the same plugin and call.
  void Report(std::string_view plugin, std::string_view call, std::string what);

  /// This tick's faults, one per plugin and call, in the order they first happened.
  const std::vector<PluginFault>& tick() const { return tick_; }
  /// Failed calls since the start (or Reset), in all and by plugin.
  std::uint64_t total() const { return total_; }
  const std::map<std::string, std::uint64_t>& by_plugin() const { return by_plugin_; }
  /// The newest fault ("" plugin before the first).
  const PluginFault& last() const { return last_; }
  void Reset();

 private:
  std::vector<PluginFault> tick_;
  std::map<std::string, std::uint64_t> by_plugin_;
  std::uint64_t total_ = 0;
  double time_s_ = 0;
  PluginFault last_;
};

/// A tick's faults as the decision record keeps them: [{"plugin", "call", "what", "count"}].
Json FaultsToJson(const std::vector<PluginFault>& faults);
/// One line for people: "formula 'x' Probability: threw std::runtime_error: boom (x3)".
std::string FormatFault(const PluginFault& fault);

/// Reports a fault of `plugin` in `call` into `faults`; with no `faults` throws PluginError
/// "plugin 'NAME': CALL WHAT", since nothing would contain it.
void ReportFault(PluginFaults* faults, std::string_view plugin, std::string_view call,
                 std::string what);

/// Runs `call_plugin`, a call into plugin `plugin`; anything it throws becomes a fault of that
/// plugin and call (ReportFault). True when it returned normally: the caller then checks the
/// result's range, and on false takes the call's fallback.
template <class F>
bool Contain(PluginFaults* faults, std::string_view plugin, std::string_view call,
             F&& call_plugin) {
  try {
    call_plugin();
    return true;
  } catch (...) {
    ReportFault(faults, plugin, call, DescribeCurrentException());
    return false;
  }
}

}  // namespace pbs
