#include "source_util.h"

#include <exception>

#include "pbs/core/strategy.h"
#include "pbs/core/tree_edit.h"

namespace pbs::gui {

std::string LastRefboxCommand(const Json& decision) {
  if (!decision.is_object()) return "";
  const auto r = decision.find("refbox");
  if (r == decision.end() || !r->is_object()) return "";
  const auto c = r->find("command");
  return c != r->end() && c->is_string() ? c->get<std::string>() : "";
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

}  // namespace pbs::gui
