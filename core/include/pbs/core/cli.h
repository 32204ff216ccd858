// A small command-line parser for the `pbs` subcommands: flags with and without values,
// positionals, `--help` text, and errors as one line (thrown as pbs::UsageError, exit 2).
// Numeric flags are finite and, where a range is given, inside it: a bad number never reaches
// the command.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace pbs {

class ArgParser {
 public:
  /// `command` is "pbs eval"; `summary` one line; `usage` the argument synopsis.
  ArgParser(std::string command, std::string summary, std::string usage);

  /// A flag that takes a value: `--config FILE`.
  ArgParser& Option(std::string name, std::string value_name, std::string help);
  /// A flag without a value: `--json`.
  ArgParser& Switch(std::string name, std::string help);
  /// Extra paragraphs printed after the flags.
  ArgParser& Epilog(std::string text);
  /// How many positionals are accepted.
  ArgParser& Positionals(std::size_t min, std::size_t max);

  /// Parses argv after the subcommand name. Returns false when --help was asked (and printed).
  bool Parse(const std::vector<std::string>& args);

  bool Has(const std::string& name) const { return values_.count(name) > 0; }
  std::string Value(const std::string& name, const std::string& fallback = "") const;
  /// The value of a numeric flag; a non-number, or one that is not finite (nan, inf, 1e400),
  /// is a UsageError naming the flag.
  double Number(const std::string& name, double fallback) const;
  /// The same within [min, max]: "pbs replay: --speed expects a number in [0, 1000], got '-1'".
  /// `what` names the unit or meaning when it helps ("seconds", "Hz").
  double Number(const std::string& name, double fallback, double min, double max,
                const std::string& what = "a number") const;
  long Integer(const std::string& name, long fallback) const;
  /// The same within [min, max].
  long Integer(const std::string& name, long fallback, long min, long max) const;
  const std::vector<std::string>& positionals() const { return positionals_; }

  std::string Help() const;

 private:
  struct Flag {
    std::string name, value_name, help;
    bool takes_value = false;
  };
  std::string command_, summary_, usage_, epilog_;
  std::vector<Flag> flags_;
  std::size_t min_positionals_ = 0, max_positionals_ = 0;
  std::map<std::string, std::string> values_;
  std::vector<std::string> positionals_;
};

}  // namespace pbs
