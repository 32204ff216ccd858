// TEMPORARY scaffold, replaced by the real tab before this lands.
#include <QLabel>
#include <QVBoxLayout>

#include "pbs/gui/tabs.h"

namespace pbs::gui {
namespace {
class SkillsTab final : public Tab {
 public:
  explicit SkillsTab(Controller& c) : Tab(c) {
    (new QVBoxLayout(this))->addWidget(new QLabel("Skills", this));
  }
  void ShowFrame(const std::shared_ptr<const Frame>&) override {}
};
}  // namespace
Tab* MakeSkillsTab(Controller& controller) {
  return new SkillsTab(controller);
}
}  // namespace pbs::gui
