// What the deliberately faulty test plugins do wrong, chosen by their integer parameter `mode`
// (so one library shows every fault, and a strategy config picks it).
#pragma once

#include <stdexcept>
#include <string>

namespace pbs::test_plugins {

enum Mode : int {
  kFine = 0,
  kThrowsStd = 1,    ///< throws std::runtime_error
  kThrowsOther = 2,  ///< throws something that is not a std::exception
  kReturnsNan = 3,   ///< a result of NaN
  kReturnsFive = 4,  ///< a result of 5 (a probability / rule above 1)
  kReturnsMinusOne = 5,
  kReturnsInf = 6,
};

/// The non-standard exception: not derived from std::exception, hidden in the plugin.
struct Tantrum {
  int code = 7;
};

[[noreturn]] inline void Throw(int mode, const std::string& what) {
  if (mode == kThrowsStd) throw std::runtime_error(what);
  throw Tantrum{};
}

}  // namespace pbs::test_plugins
