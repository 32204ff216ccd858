// Errors a person can act on. Everything that fails in core throws pbs::Error with a message
// that names the file, the JSON pointer and what was expected; the outermost layer (the `pbs`
// command, the GUI) turns it into one line and a non-zero exit. Not for programming errors.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace pbs {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A bad command line: the `pbs` command prints it and exits with status 2.
class UsageError : public Error {
 public:
  using Error::Error;
};

/// The candidate nearest to `word` by edit distance when it is a plausible typo, else "".
std::string NearMiss(std::string_view word, const std::vector<std::string>& candidates);

/// " (did you mean 'x'?)" for a near miss, else "".
std::string DidYouMean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace pbs
