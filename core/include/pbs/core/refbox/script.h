// The RefBox emulator's scripts: what a person types to referee a test match, one step a line.
//
//   # comments run to the end of the line
//   STOP
//   KICKOFF ours            team commands name a team: ours, theirs, or an address
//   SUBSTITUTION theirs 3   SUBSTITUTION and IS_ALIVE also name a robot (1..99)
//   wait 1.5                pause, in seconds
//   START
//   raw {"command": "START", "targetTeam": ""}    sends the text as it is (tests of bad input)
//
// Command names are the protocol's (any letter case); "ours" and "theirs" are resolved to
// addresses by the emulator (`pbs refbox --team/--opponent`). Not for the protocol itself
// (refbox/protocol.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pbs/sdk/world.h"

namespace pbs::refbox {

/// One step of a script.
struct ScriptStep {
  enum class Kind { kCommand, kWait, kRaw } kind = Kind::kCommand;
  sdk::RefboxCommand command = sdk::RefboxCommand::kStop;
  /// "" for both-team commands, "ours", "theirs", or an address as written.
  std::string team;
  std::optional<int> robot_id;
  double wait_s = 0;
  std::string raw;  ///< the text of a raw step
  int line = 0;
};

/// Parses one line (without its newline); nullopt for blank and comment lines. Throws pbs::Error
/// "FILE:LINE: unknown command 'KIKOFF' (did you mean 'KICKOFF'?)" and the like.
std::optional<ScriptStep> ParseScriptLine(const std::string& line, const std::string& file,
                                          int line_number);

/// Parses a whole script; the first bad line throws (see ParseScriptLine).
std::vector<ScriptStep> ParseScript(const std::string& text, const std::string& file);

}  // namespace pbs::refbox
