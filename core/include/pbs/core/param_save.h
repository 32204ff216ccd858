// Saving a base map's parameters, as the GUI's Heat Maps tab left them, into a strategy config:
// the map's entry of "plugins" (docs/formats.md), everything else in the file kept. Like the
// tree's Save (pbs/core/tree_edit.h), it never writes the shipped data: a strategy started from
// the shipped config saves to the user's own layer over it, UserConfigFolder()/config/NAME.
//
// @code
//   const std::string target = pbs::DefaultParamsSavePath(strategy.config().file);
//   pbs::SaveMapParams(target, "opponents_cone",
//                     {{"radius_m", 4.2}, {"directions", 360, pbs::SavedParam::Kind::kInteger}});
//   // pbs-gui --config TARGET (or pbs sim, pbs station) starts with those values
// @endcode
#pragma once

#include <string>
#include <vector>

namespace pbs {

/// One parameter's value as a config has it.
struct SavedParam {
  enum class Kind { kNumber, kInteger, kBoolean };
  std::string name;
  double value = 0;
  Kind kind = Kind::kNumber;  ///< an integer is written without a fraction, a boolean as true/false
};

/// What a save wrote.
struct ParamsSaveResult {
  std::string path;    ///< the config file written
  std::string backup;  ///< PATH.bak holding the file it replaced; "" when it was made new
};

/// Where the parameters of a strategy whose top config layer is `config_file` are saved: that
/// file when it is the user's own; for a shipped config, or "" (the built-in defaults), the
/// user's layer over the shipped config, UserConfigFolder()/config/<its file name, or
/// strategy.json>. Throws pbs::Error when there is no user folder.
std::string DefaultParamsSavePath(const std::string& config_file);

/// Sets "plugins"/`map`/NAME to each value in the config file `target`, keeping every other key
/// (their order too; written with a 2-space indent) and the map's other parameters. An absent
/// file (and its folder) is made with that entry only: a layer over the shipped config. A
/// symbolic link is followed (the file it names is written). The file it replaces is kept as
/// TARGET.bak, which is replaced only once the file is written; both are written through a
/// temporary file and a rename. Throws pbs::Error, nothing written, naming the file and what was
/// wrong: a shipped file (there or not), a file that is not JSON (line and column), a top level
/// or /plugins or /plugins/MAP that is not an object, a value that is not finite (their JSON
/// pointers), a file that cannot be written.
ParamsSaveResult SaveMapParams(const std::string& target, const std::string& map,
                               const std::vector<SavedParam>& values);

}  // namespace pbs
