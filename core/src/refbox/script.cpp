#include "pbs/core/refbox/script.h"

#include <cctype>
#include <cstdlib>
#include <sstream>

#include "pbs/core/error.h"
#include "pbs/core/link/transport.h"
#include "pbs/core/refbox/protocol.h"
#include "pbs/core/world_json.h"

namespace pbs::refbox {

namespace {

std::string Upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

bool IsAddress(const std::string& s) {
  // A dotted quad, optionally with a ":N" connection suffix (as the RefBox writes targetTeam).
  const std::string quad = s.substr(0, s.find(':'));
  return link::ParseIpv4(quad).has_value() && SameTeam(s, quad);
}

}  // namespace

std::optional<ScriptStep> ParseScriptLine(const std::string& raw_line, const std::string& file,
                                          int line_number) {
  const std::string where = file + ":" + std::to_string(line_number) + ": ";
  auto fail = [&](const std::string& message) -> std::optional<ScriptStep> {
    throw Error(where + message);
  };
  std::string line = raw_line;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::istringstream words_in(line);
  std::string first;
  words_in >> first;
  if (first.empty() || first[0] == '#') return std::nullopt;

  ScriptStep step;
  step.line = line_number;
  if (first == "raw") {
    const std::size_t at = line.find("raw") + 3;
    step.kind = ScriptStep::Kind::kRaw;
    step.raw = line.substr(at);
    const std::size_t start = step.raw.find_first_not_of(" \t");
    if (start == std::string::npos) return fail("raw needs the text to send");
    step.raw = step.raw.substr(start);
    return step;
  }
  const std::size_t comment = line.find('#');
  if (comment != std::string::npos) line.resize(comment);
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);

  if (words[0] == "wait") {
    step.kind = ScriptStep::Kind::kWait;
    if (words.size() != 2) return fail("wait expects one number of seconds, e.g. 'wait 1.5'");
    char* end = nullptr;
    const double s = std::strtod(words[1].c_str(), &end);
    if (end == words[1].c_str() || *end != '\0' || !(s >= 0) || s > 86400)
      return fail("wait expects seconds (0..86400), got '" + words[1] + "'");
    step.wait_s = s;
    return step;
  }
  const std::string name = Upper(words[0]);
  const auto command = RefboxCommandFromString(name);
  if (!command) {
    std::vector<std::string> candidates = CommandNames();
    candidates.push_back("wait");
    candidates.push_back("raw");
    return fail("unknown command '" + words[0] + "'" + DidYouMean(name, candidates));
  }
  step.command = *command;
  const bool team = IsTeamCommand(*command);
  const bool robot =
      *command == sdk::RefboxCommand::kSubstitution || *command == sdk::RefboxCommand::kIsAlive;
  if (!team) {
    if (words.size() > 1)
      return fail(std::string(ToString(*command)) +
                  " is for both teams and takes no argument, got '" + words[1] + "'");
    return step;
  }
  if (words.size() < 2)
    return fail(std::string(ToString(*command)) + " needs a team: ours, theirs or an address");
  const std::string& t = words[1];
  if (t != "ours" && t != "theirs" && !IsAddress(t))
    return fail("unknown team '" + t + "' for " + ToString(*command) +
                DidYouMean(t, {"ours", "theirs"}) +
                "; expected ours, theirs or an address like 224.16.32.49");
  step.team = t;
  if (robot) {
    if (words.size() < 3)
      return fail(std::string(ToString(*command)) + " needs a robot id (1..99) after the team");
    char* end = nullptr;
    const long id = std::strtol(words[2].c_str(), &end, 10);
    if (end == words[2].c_str() || *end != '\0' || id < 1 || id > 99)
      return fail("robot id must be an integer 1..99, got '" + words[2] + "'");
    step.robot_id = static_cast<int>(id);
    if (words.size() > 3) return fail("unexpected '" + words[3] + "' after the robot id");
  } else if (words.size() > 2) {
    return fail("unexpected '" + words[2] + "' after the team of " + ToString(*command));
  }
  return step;
}

std::vector<ScriptStep> ParseScript(const std::string& text, const std::string& file) {
  std::vector<ScriptStep> steps;
  std::istringstream in(text);
  int n = 0;
  for (std::string line; std::getline(in, line);)
    if (auto step = ParseScriptLine(line, file, ++n)) steps.push_back(std::move(*step));
  return steps;
}

}  // namespace pbs::refbox
