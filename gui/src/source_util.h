// Small pieces every Source shares (not part of the GUI's API).
#pragma once

#include <string>

#include "pbs/core/json.h"

namespace pbs {
class Strategy;
class TreeWeightEditor;
}  // namespace pbs

namespace pbs::gui {

struct Frame;
struct ViewRequest;
class Source;

/// The RefBox command a decision record says was last taken ("" when it has none).
std::string LastRefboxCommand(const Json& decision);

/// The plugin faults of `strategy` into the frame (Frame::plugin_faults, last_plugin_fault).
void FillPluginFaults(Frame& frame, const Strategy& strategy);

/// Reloads the tree files when they changed on disk (the strategy's trees and the tuning
/// editor's text). Returns "" or the refusal of a file (the old tree is kept).
std::string CheckTreeFiles(Strategy& strategy, TreeWeightEditor* editor);

/// The Heat Maps tab's part of a frame (call only when `view.want_map`): the selected robot's map
/// (its own, or in `view.map_state`; `has_decision` false: none yet) and the tuning editor's
/// view of the shown state. Never throws: a refusal goes into frame.map_error / tuning.error.
void FillHeatMap(Frame& frame, const ViewRequest& view, bool has_decision, Strategy& strategy,
                 Source& source);

}  // namespace pbs::gui
