#include "source_util.h"

#include <algorithm>
#include <exception>

#include "pbs/core/heat_map.h"
#include "pbs/core/strategy.h"
#include "pbs/core/tree_edit.h"
#include "pbs/gui/source.h"

namespace pbs::gui {

std::string LastRefboxCommand(const Json& decision) {
  if (!decision.is_object()) return "";
  const auto r = decision.find("refbox");
  if (r == decision.end() || !r->is_object()) return "";
  const auto c = r->find("command");
  return c != r->end() && c->is_string() ? c->get<std::string>() : "";
}

void FillPluginFaults(Frame& f, const Strategy& strategy) {
  const PluginFaults& faults = strategy.faults();
  f.plugin_faults = faults.total();
  f.last_plugin_fault = faults.total() > 0 ? FormatFault(faults.last()) : std::string();
}

std::string CheckTreeFiles(Strategy& strategy, TreeWeightEditor* editor) {
  std::string error;
  if (editor) {
    try {
      editor->ReloadIfChanged();  // re-reads the file and reloads the player tree from it
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  const std::string trees = strategy.ReloadTreesIfChanged();
  if (!trees.empty()) error += (error.empty() ? "" : "; ") + trees;
  return error;
}

void FillHeatMap(Frame& f, const ViewRequest& view, bool has_decision, Strategy& strategy,
                 Source& source) {
  f.map_robot = view.selected_robot;
  // A finished parameter change first, so that this frame's map and values agree (and a paused
  // window shows it without a tick).
  strategy.heat_maps().SwapInParams();
  if (has_decision) {
    try {
      f.has_map = strategy.MapOf(view.selected_robot, view.map_state, f.map);
    } catch (const std::exception& e) {  // a state the (reloaded) tree no longer has
      f.has_map = false;
      f.map_error = e.what();
    }
  }
  HeatMapEngine& engine = strategy.heat_maps();
  for (int i = 0; i < engine.map_count(); ++i) {
    const sdk::Params& params = engine.params(i);
    if (params.size() == 0) continue;
    const std::vector<double>& asked = engine.requested_params(i);
    Frame::MapParams& m = f.map_params.emplace_back();
    m.map = engine.name(i);
    for (std::size_t k = 0; k < params.size(); ++k) {
      const sdk::ParamDecl& d = params.decls()[k];
      m.parameters.push_back({d.name, d.unit, d.description, d.type != sdk::ParamType::kNumber,
                              d.type == sdk::ParamType::kBoolean, d.min, d.max,
                              k < asked.size() ? asked[k] : params.values()[k]});
    }
  }
  f.map_params_pending = engine.params_pending();
  f.strategy_config_file = strategy.config().file;
  f.map_param_error_count = engine.param_error_count();
  f.map_param_errors = engine.recent_param_errors();
  Frame::Tuning& t = f.tuning;
  try {
    TreeWeightEditor* editor = source.weights();
    if (!editor) {
      t.error = "this source has no player tree to tune";
      return;
    }
    t.path = editor->path();
    t.save_path = editor->save_path();
    t.player_states = editor->States();
    t.base_maps = editor->BaseMaps();
    t.dirty = editor->dirty();
    t.shown_state = !view.map_state.empty() ? view.map_state : f.has_map ? f.map.player_state : "";
    const auto& states = t.player_states;
    if (std::find(states.begin(), states.end(), t.shown_state) != states.end())
      t.shown_weights = editor->Weights(t.shown_state);
    t.available = true;
  } catch (const std::exception& e) {  // the tree file cannot be read for tuning
    t = Frame::Tuning{};
    t.error = e.what();
  }
}

}  // namespace pbs::gui
