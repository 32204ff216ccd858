// TEMPORARY scaffold, replaced by the real tab before this lands.
#include <QLabel>
#include <QVBoxLayout>

#include "pbs/gui/tabs.h"

namespace pbs::gui {
namespace {
class HeatMapTab final : public Tab {
 public:
  explicit HeatMapTab(Controller& c) : Tab(c) {
    (new QVBoxLayout(this))->addWidget(new QLabel("HeatMap", this));
  }
  void ShowFrame(const std::shared_ptr<const Frame>&) override {}
};
}  // namespace
Tab* MakeHeatMapTab(Controller& controller) {
  return new HeatMapTab(controller);
}
}  // namespace pbs::gui
