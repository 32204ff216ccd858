// The JSON forms of the world model: field geometry, RefBox command names and the situation
// format of SPEC.md (the input of `pbs eval`). Reading is strict (unknown keys, wrong types,
// values off the field are errors naming the file and JSON pointer).
#pragma once

#include <optional>
#include <string>

#include "pbs/core/json.h"
#include "pbs/sdk/geometry.h"
#include "pbs/sdk/world.h"

namespace pbs {

/// Protocol spelling of a command: "START", "KICKOFF", "GAMEOVER", ...
const char* ToString(sdk::RefboxCommand command);
/// Parses a protocol command name (also "GAME_OVER"); nullopt when unknown.
std::optional<sdk::RefboxCommand> RefboxCommandFromString(const std::string& name);
/// True for the commands that carry a team (KICKOFF, FREEKICK, GOAL, ...).
bool IsTeamCommand(sdk::RefboxCommand command);
/// "ours", "theirs" or "both".
const char* ToString(sdk::TeamSide side);

/// Reads field geometry; absent keys keep the MSL defaults.
sdk::Field FieldFromJson(const JsonObject& o);
Json FieldToJson(const sdk::Field& field);

/// Reads a situation (SPEC.md): team, opponents, ball, optional refbox and time. Robot 1 is the
/// goalkeeper unless a robot says "goalkeeper": true.
sdk::World WorldFromSituation(const Json& json, const std::string& file,
                              const sdk::Field& field = {});
/// Writes a world in the situation format (reads back to the same world).
Json SituationToJson(const sdk::World& world);

}  // namespace pbs
