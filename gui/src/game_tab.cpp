// F1, Game + RefBox (seed 8.1.1, Figure 63): the match on the field, the score in the top-right
// corner, the game time, half and state, and the local RefBox: a button for every command, the
// team commands once for each team. A press goes through the Source to the RefBox protocol (the
// embedded match frames it like its referee's calls; a station's emulator sends it over TCP).
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QVBoxLayout>

#include "pbs/core/error.h"
#include "pbs/core/world_json.h"
#include "pbs/gui/field_widget.h"
#include "pbs/gui/json_view.h"
#include "pbs/gui/tabs.h"

namespace pbs::gui {
namespace {

using sdk::RefboxCommand;

// The commands about both teams, then those about one team, in the order a referee uses them.
const RefboxCommand kBoth[] = {
    RefboxCommand::kStart,
    RefboxCommand::kStop,
    RefboxCommand::kDropBall,
    RefboxCommand::kPark,
    RefboxCommand::kFirstHalf,
    RefboxCommand::kHalfTime,
    RefboxCommand::kSecondHalf,
    RefboxCommand::kFirstHalfOvertime,
    RefboxCommand::kSecondHalfOvertime,
    RefboxCommand::kEndGame,
    RefboxCommand::kGameOver,
    RefboxCommand::kReset,
    RefboxCommand::kEndPart,
    RefboxCommand::kIsAlive,
    RefboxCommand::kTestmodeOn,
    RefboxCommand::kTestmodeOff,
};
const RefboxCommand kTeam[] = {
    RefboxCommand::kKickoff,   RefboxCommand::kFreekick,     RefboxCommand::kGoalkick,
    RefboxCommand::kThrowin,   RefboxCommand::kCorner,       RefboxCommand::kPenalty,
    RefboxCommand::kGoal,      RefboxCommand::kSubgoal,      RefboxCommand::kRepair,
    RefboxCommand::kRepairEnd, RefboxCommand::kYellowCard,   RefboxCommand::kDoubleYellow,
    RefboxCommand::kRedCard,   RefboxCommand::kSubstitution,
};

class GameTab final : public Tab {
 public:
  explicit GameTab(Controller& c) : Tab(c) {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    field_ = new FieldWidget(this);
    layout->addWidget(field_, 1);

    auto* panel = new QWidget(this);
    auto* side = new QVBoxLayout(panel);
    side->setContentsMargins(4, 0, 4, 0);
    score_ = new QLabel("0 : 0", panel);
    score_->setObjectName("score");
    score_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    QFont big = score_->font();
    big.setPixelSize(34);
    big.setBold(true);
    score_->setFont(big);
    side->addWidget(score_);
    info_ = new QLabel(panel);
    info_->setAlignment(Qt::AlignRight | Qt::AlignTop);
    side->addWidget(info_);

    auto* box = new QGroupBox(tr("RefBox"), panel);
    refbox_ = box;
    auto* grid = new QGridLayout(box);
    grid->setSpacing(2);
    int row = 0;
    for (std::size_t i = 0; i < std::size(kBoth); ++i) {
      grid->addWidget(Button(kBoth[i], -1, ""), row, static_cast<int>(i % 2));
      if (i % 2 == 1) ++row;
    }
    ++row;
    auto* ours = new QLabel(tr("ours"), box);
    auto* theirs = new QLabel(tr("theirs"), box);
    ours->setStyleSheet("color: rgb(0,150,200); font-weight: bold");
    theirs->setStyleSheet("color: rgb(200,0,150); font-weight: bold");
    grid->addWidget(ours, row, 0, Qt::AlignHCenter);
    grid->addWidget(theirs, row, 1, Qt::AlignHCenter);
    ++row;
    for (RefboxCommand command : kTeam) {
      grid->addWidget(Button(command, 0, "rgb(190,235,250)"), row, 0);
      grid->addWidget(Button(command, 1, "rgb(250,200,235)"), row, 1);
      ++row;
    }
    grid->setRowStretch(row, 1);
    auto* scroll = new QScrollArea(panel);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setWidget(box);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    side->addWidget(scroll, 1);
    panel->setFixedWidth(300);
    layout->addWidget(panel);
    connect(&c, &Controller::selectionChanged, field_, &FieldWidget::SetSelectedRobot);
  }

  void ShowFrame(const std::shared_ptr<const Frame>& f) override {
    field_->SetFrame(f);
    // A log cannot be refereed: its RefBox commands are the recorded ones.
    const bool live = f->source != "replay";
    if (refbox_->isEnabled() != live) {
      refbox_->setEnabled(live);
      refbox_->setTitle(live ? tr("RefBox") : tr("RefBox (recorded: buttons off in a replay)"));
    }
    score_->setText(QString("%1 : %2").arg(f->score[0]).arg(f->score[1]));
    const DecisionView v(f->decision);
    const int t = static_cast<int>(f->game_time_s);
    QString text = QString("%1  %2:%3\n")
                       .arg(f->half == 2   ? tr("2nd half")
                            : f->half == 1 ? tr("1st half")
                                           : "")
                       .arg(t / 60, 2, 10, QChar('0'))
                       .arg(t % 60, 2, 10, QChar('0'));
    text += tr("state %1\n").arg(QString::fromStdString(v.phase()));
    text += tr("RefBox %1 %2 (%3)\n")
                .arg(QString::fromStdString(v.refbox_command()))
                .arg(QString::fromStdString(v.refbox_team()))
                .arg(QString::fromStdString(f->refbox_state));
    text += tr("game tree %1\n").arg(QString::fromStdString(v.game_leaf()));
    if (!v.play_path().empty()) {
      QStringList nodes;
      for (int id : v.play_path()) nodes << QString::number(id);
      if (v.play_ends_in_goal()) nodes << "goal";
      text += tr("play %1  p = %2").arg(nodes.join(" > ")).arg(v.play_probability(), 0, 'f', 2);
    }
    if (f->finished) text += tr("\nmatch over");
    info_->setText(text);
  }

  FieldWidget* field() const { return field_; }

 private:
  QPushButton* Button(RefboxCommand command, int team, const char* colour) {
    auto* b = new QPushButton(pbs::ToString(command), this);
    b->setObjectName(QString("refbox-%1-%2")
                         .arg(pbs::ToString(command))
                         .arg(team < 0    ? "both"
                              : team == 0 ? "ours"
                                          : "theirs"));
    b->setFocusPolicy(Qt::NoFocus);
    if (*colour) b->setStyleSheet(QString("background-color: %1").arg(colour));
    QFont f = b->font();
    f.setPixelSize(10);
    b->setFont(f);
    b->setMinimumWidth(60);
    b->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    b->setToolTip(b->text());
    connect(b, &QPushButton::clicked, this, [this, command, team] {
      controller_.Post([command, team](Source& s) {
        const std::string why = s.SendRefbox(command, team);
        if (!why.empty()) throw Error("RefBox " + std::string(pbs::ToString(command)) + ": " + why);
      });
    });
    return b;
  }

  FieldWidget* field_;
  QGroupBox* refbox_ = nullptr;
  QLabel* score_;
  QLabel* info_;
};

}  // namespace

Tab* MakeGameTab(Controller& controller) {
  return new GameTab(controller);
}

}  // namespace pbs::gui
