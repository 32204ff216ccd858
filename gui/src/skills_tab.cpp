// F4, Skills (seed 8.1.4, Figure 66; Table 8): the field with the two markers (left click the
// pink first, right click the brown second; each robot keeps its own) beside the tab's three
// panels (skills_panels.h): the manual skills and their keys, people driving robots with the
// Control skill, and one skill's PID gains over the robot's debug channel. The tab lays them
// out and passes frames, keys, markers and the selected robot on.
//
// Keys: q Stop, w Move, e Attack, r Kick, a Receive, s Cover, d Defend, f Control (Table 8), and
// g back to the strategy. While Drive is on (from every tab): arrows move the driven robot (up is
// up on the field as drawn), comma / period turn it left / right, space is a weak kick (pass),
// Enter a strong kick (shot). Gamepads: /dev/input/js* in number order drive opponents 1, 2, ...
// (PBS_JOYSTICK_DIR looks elsewhere).
#include <QHBoxLayout>
#include <QScrollArea>
#include <QScrollBar>
#include <QVBoxLayout>

#include "pbs/gui/field_widget.h"
#include "pbs/gui/skills_panels.h"
#include "pbs/gui/tabs.h"

namespace pbs::gui {
namespace {

class SkillsTab final : public Tab {
 public:
  explicit SkillsTab(Controller& c) : Tab(c) {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    field_ = new FieldWidget(this);
    field_->setObjectName("skills-field");
    field_->SetMarkersEnabled(true);
    field_->setToolTip(tr(
        "Left click: marker 1 (pink). Right click: marker 2 (brown). Each robot keeps its own."));
    layout->addWidget(field_, 1);

    auto* panel = new QWidget(this);
    auto* columns = new QHBoxLayout(panel);
    columns->setContentsMargins(4, 0, 4, 0);
    auto* left = new QVBoxLayout;
    auto* right = new QVBoxLayout;
    columns->addLayout(left);
    columns->addLayout(right);
    manual_ = new ManualSkillsPanel(c, panel);
    drive_ = new DrivePanel(c, panel);
    pid_ = new PidPanel(
        c, [this](QAbstractSpinBox* box) { manual_->TakeSkillKeys(box); }, panel);
    left->addWidget(manual_);
    left->addWidget(drive_);
    left->addStretch(1);
    right->addWidget(pid_);
    right->addStretch(1);
    auto* scroll = new QScrollArea(this);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setWidget(panel);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setFocusPolicy(Qt::NoFocus);
    // As wide as the panel wants (the field takes the rest); it scrolls vertically on short
    // screens.
    scroll->setFixedWidth(panel->sizeHint().width() +
                          scroll->verticalScrollBar()->sizeHint().width());
    layout->addWidget(scroll);

    // The panels' lines for people all show in the manual panel's message and the status bar.
    drive_->say = [this](const QString& text) { manual_->Say(text); };
    pid_->say = [this](const QString& text) { manual_->Say(text); };
    drive_->on_driven_changed = [this](const std::set<int>& ids) {
      manual_->SetDrivenOpponents(ids);
    };
    manual_->on_press = [this](int id) { drive_->StopDrivingOurRobot(id); };
    manual_->on_markers_cleared = [this](int) {
      for (int m = 0; m < 2; ++m) field_->SetMarker(m, std::nullopt);
    };
    connect(field_, &FieldWidget::markerPlaced, this, [this](int index, double x, double y) {
      manual_->SetMarker(controller_.selected_robot(), index, sdk::Vec2{x, y});
    });
    connect(&c, &Controller::selectionChanged, this, [this](int id) {
      field_->SetSelectedRobot(id);
      for (int i = 0; i < 2; ++i) field_->SetMarker(i, manual_->marker(id, i));
      manual_->ShowMarkers();
      pid_->Forget();  // the other robot's gains
    });
  }

  void ShowFrame(const std::shared_ptr<const Frame>& f) override {
    field_->SetFrame(WithManualSkills(f));
    manual_->ShowFrame(*f);
    pid_->ShowFrame(*f);
  }

  bool HandleKey(int key) override { return manual_->HandleKey(key); }

 private:
  FieldWidget* field_;
  ManualSkillsPanel* manual_;
  DrivePanel* drive_;
  PidPanel* pid_;
};

}  // namespace

Tab* MakeSkillsTab(Controller& controller) {
  return new SkillsTab(controller);
}

}  // namespace pbs::gui
