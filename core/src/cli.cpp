#include "pbs/core/cli.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>

#include "pbs/core/error.h"
#include "pbs/core/json.h"

namespace pbs {

ArgParser::ArgParser(std::string command, std::string summary, std::string usage)
    : command_(std::move(command)), summary_(std::move(summary)), usage_(std::move(usage)) {}

ArgParser& ArgParser::Option(std::string name, std::string value_name, std::string help) {
  flags_.push_back({std::move(name), std::move(value_name), std::move(help), true});
  return *this;
}

ArgParser& ArgParser::Switch(std::string name, std::string help) {
  flags_.push_back({std::move(name), "", std::move(help), false});
  return *this;
}

ArgParser& ArgParser::Epilog(std::string text) {
  epilog_ = std::move(text);
  return *this;
}

ArgParser& ArgParser::Positionals(std::size_t min, std::size_t max) {
  min_positionals_ = min;
  max_positionals_ = max;
  return *this;
}

bool ArgParser::Parse(const std::vector<std::string>& args) {
  std::vector<std::string> names;
  for (const auto& f : flags_) names.push_back(f.name);
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string a = args[i];
    if (a == "--help" || a == "-h") {
      std::cout << Help();
      return false;
    }
    if (a.size() > 1 && a[0] == '-' && a != "-") {
      std::string value;
      bool inline_value = false;
      if (auto eq = a.find('='); eq != std::string::npos) {
        value = a.substr(eq + 1);
        a = a.substr(0, eq);
        inline_value = true;
      }
      const Flag* flag = nullptr;
      for (const auto& f : flags_)
        if (f.name == a) flag = &f;
      if (!flag)
        throw UsageError(command_ + ": unknown flag '" + a + "'" + DidYouMean(a, names) + " (see " +
                         command_ + " --help)");
      if (flag->takes_value) {
        if (!inline_value) {
          if (i + 1 >= args.size())
            throw UsageError(command_ + ": " + a + " needs a value (" + flag->value_name + ")");
          value = args[++i];
        }
        values_[a] = value;
      } else {
        if (inline_value) throw UsageError(command_ + ": " + a + " takes no value");
        values_[a].assign(1, '1');  // not = "1": GCC 12 warns falsely (-Wrestrict)
      }
    } else {
      positionals_.push_back(a);
    }
  }
  if (positionals_.size() < min_positionals_)
    throw UsageError(command_ + ": missing argument (usage: " + command_ + " " + usage_ + ")");
  if (positionals_.size() > max_positionals_)
    throw UsageError(command_ + ": unexpected argument '" + positionals_[max_positionals_] +
                     "' (usage: " + command_ + " " + usage_ + ")");
  return true;
}

std::string ArgParser::Value(const std::string& name, const std::string& fallback) const {
  auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

double ArgParser::Number(const std::string& name, double fallback) const {
  auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  char* end = nullptr;
  errno = 0;
  const double d = std::strtod(it->second.c_str(), &end);
  // strtod takes "nan", "inf" and sets ERANGE for 1e400: none is a number a flag can mean.
  if (it->second.empty() || *end != '\0' || errno != 0 || !std::isfinite(d))
    throw UsageError(command_ + ": " + name + " expects a finite number, got '" + it->second + "'");
  return d;
}

double ArgParser::Number(const std::string& name, double fallback, double min, double max,
                         const std::string& what) const {
  const double d = Number(name, fallback);
  if (Has(name) && !(d >= min && d <= max))
    throw UsageError(command_ + ": " + name + " expects " + what + " in [" + FormatNumber(min) +
                     ", " + FormatNumber(max) + "], got '" + Value(name) + "'");
  return d;
}

long ArgParser::Integer(const std::string& name, long fallback) const {
  auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(it->second.c_str(), &end, 10);
  if (it->second.empty() || *end != '\0' || errno != 0)
    throw UsageError(command_ + ": " + name + " expects an integer, got '" + it->second + "'");
  return v;
}

long ArgParser::Integer(const std::string& name, long fallback, long min, long max) const {
  const long v = Integer(name, fallback);
  if (Has(name) && (v < min || v > max))
    throw UsageError(command_ + ": " + name + " expects an integer in [" + std::to_string(min) +
                     ", " + std::to_string(max) + "], got '" + Value(name) + "'");
  return v;
}

std::string ArgParser::Help() const {
  std::string s = "usage: " + command_ + " " + usage_ + "\n\n" + summary_ + "\n";
  if (!flags_.empty()) {
    s += "\nflags:\n";
    for (const auto& f : flags_) {
      std::string left = "  " + f.name + (f.takes_value ? " " + f.value_name : "");
      if (left.size() < 26)
        left.resize(26, ' ');
      else
        left += "  ";
      s += left + f.help + "\n";
    }
    s += "  --help                  this text\n";
  }
  if (!epilog_.empty()) s += "\n" + epilog_ + "\n";
  return s;
}

}  // namespace pbs
