#include "pbs/core/plugin_faults.h"

#include <cxxabi.h>

#include <cmath>
#include <cstdlib>
#include <exception>
#include <memory>
#include <typeinfo>

#include "pbs/core/json.h"

namespace pbs {
namespace {

std::string Demangled(const std::type_info* type) {
  if (!type) return "unknown type";
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> name(
      abi::__cxa_demangle(type->name(), nullptr, nullptr, &status), std::free);
  return status == 0 && name ? std::string(name.get()) : std::string(type->name());
}

// A fault's text stays one line of reasonable length, whatever a plugin puts in what().
std::string OneLine(std::string text) {
  constexpr std::size_t kMax = 300;
  for (char& c : text)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  if (text.size() > kMax) text = text.substr(0, kMax) + "...";
  return text;
}

}  // namespace

std::string DescribeCurrentException() {
  // The dynamic type first: a plugin's own exception class is named even when it is not a
  // std::exception (its type_info is the ABI's, whatever the plugin's symbol visibility).
  const std::string type = Demangled(abi::__cxa_current_exception_type());
  try {
    throw;
  } catch (const std::exception& e) {
    return "threw " + type + ": " + OneLine(e.what());
  } catch (...) {
    return "threw a non-standard exception (" + type + ")";
  }
}

std::string OutOfRange(double value, double min, double max) {
  return "returned " + FormatNumber(value) + ", outside [" + FormatNumber(min) + ", " +
         FormatNumber(max) + "]";
}

Json FaultsToJson(const std::vector<PluginFault>& faults) {
  Json out = Json::array();
  for (const PluginFault& f : faults)
    out.push_back({{"plugin", f.plugin}, {"call", f.call}, {"what", f.what}, {"count", f.count}});
  return out;
}

std::string FormatFault(const PluginFault& f) {
  std::string s = "plugin '" + f.plugin + "' " + f.call + ": " + f.what;
  if (f.count > 1) s += " (x" + std::to_string(f.count) + ")";
  return s;
}

void PluginFaults::BeginTick(double time_s) {
  tick_.clear();
  time_s_ = time_s;
}

void PluginFaults::Report(std::string_view plugin, std::string_view call, std::string what) {
  ++total_;
  ++by_plugin_[std::string(plugin)];
  for (PluginFault& f : tick_)
    if (f.plugin == plugin && f.call == call) {
      ++f.count;
      return;
    }
  tick_.push_back({std::string(plugin), std::string(call), std::move(what), 1, time_s_});
  last_ = tick_.back();
}

void PluginFaults::Reset() {
  *this = PluginFaults{};
}

void ReportFault(PluginFaults* faults, std::string_view plugin, std::string_view call,
                 std::string what) {
  if (faults) return faults->Report(plugin, call, std::move(what));
  throw PluginError("plugin '" + std::string(plugin) + "': " + std::string(call) + "() " + what);
}

}  // namespace pbs
