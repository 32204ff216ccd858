// TEMPORARY scaffold, replaced by the real tab before this lands.
#include <QLabel>
#include <QVBoxLayout>

#include "pbs/gui/tabs.h"

namespace pbs::gui {
namespace {
class StrategyTab final : public Tab {
 public:
  explicit StrategyTab(Controller& c) : Tab(c) {
    (new QVBoxLayout(this))->addWidget(new QLabel("Strategy", this));
  }
  void ShowFrame(const std::shared_ptr<const Frame>&) override {}
};
}  // namespace
Tab* MakeStrategyTab(Controller& controller) {
  return new StrategyTab(controller);
}
}  // namespace pbs::gui
