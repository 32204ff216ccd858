// Small pieces every Source shares (not part of the GUI's API).
#pragma once

#include <string>

#include "pbs/core/json.h"

namespace pbs {
class Strategy;
class TreeWeightEditor;
}  // namespace pbs

namespace pbs::gui {

/// The RefBox command a decision record says was last taken ("" when it has none).
std::string LastRefboxCommand(const Json& decision);

/// Reloads the tree files when they changed on disk (the strategy's trees and the tuning
/// editor's text). Returns "" or the refusal of a file (the old tree is kept).
std::string CheckTreeFiles(Strategy& strategy, TreeWeightEditor* editor);

}  // namespace pbs::gui
