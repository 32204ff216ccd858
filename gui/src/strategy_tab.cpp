// F2, Strategy (seed 8.1.2, Figure 64): the game tree and the selected robot's player tree as
// loaded, the path each took in the newest decision in pink, the game leaf's skills, and every
// robot's player state and skill. The robot is chosen with 1-5 (the window), by clicking its
// box below the field, or its row here. A tree file edited on disk is reloaded by the source
// (Strategy::ReloadTreesIfChanged) and drawn again here as soon as its serial changes.
//
// Where the trees come from: one Runner action, on the worker, takes the addresses of the
// strategy's two TreeSources (they live as long as the source, which outlives the window).
// After that the GUI thread reads TreeSource::tree() itself each frame: it is thread-safe and
// hands out an immutable Tree, so drawing never waits for a tick and a reload is seen on the
// next frame.
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QScrollArea>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>
#include <mutex>

#include "pbs/core/trees.h"
#include "pbs/gui/json_view.h"
#include "pbs/gui/tabs.h"
#include "pbs/gui/tree_view.h"

namespace pbs::gui {
namespace {

QString Q(const std::string& s) {
  return QString::fromStdString(s);
}

// The strategy's tree sources, filled in by an action on the runner's worker.
struct TreeSources {
  std::mutex mutex;
  bool answered = false;
  TreeSource* game = nullptr;
  TreeSource* player = nullptr;
};

QString Joined(const std::vector<std::string>& parts, const char* sep) {
  QStringList list;
  for (const std::string& p : parts) list << Q(p);
  return list.join(QString::fromUtf8(sep));
}

class StrategyTab final : public Tab {
 public:
  explicit StrategyTab(Controller& c) : Tab(c), sources_(std::make_shared<TreeSources>()) {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);

    auto* trees = new QSplitter(Qt::Vertical, this);
    trees->setChildrenCollapsible(false);
    splitter_ = trees;
    game_title_ = new QLabel(this);
    game_ = new TreeView;
    game_->setObjectName("game-tree");
    player_title_ = new QLabel(this);
    player_ = new TreeView;
    player_->setObjectName("player-tree");
    for (auto [title, view] : {std::pair{game_title_, game_}, std::pair{player_title_, player_}}) {
      auto* pane = new QWidget(trees);
      auto* v = new QVBoxLayout(pane);
      v->setContentsMargins(0, 0, 0, 0);
      v->setSpacing(2);
      title->setTextFormat(Qt::RichText);
      title->setWordWrap(true);
      v->addWidget(title);
      auto* scroll = new QScrollArea(pane);
      scroll->setWidgetResizable(true);
      scroll->setWidget(view);
      (view == game_ ? game_scroll_ : player_scroll_) = scroll;
      v->addWidget(scroll, 1);
      view->SetNoTreeMessage(tr("waiting for the strategy's trees"));
      view->SetOrientation(TreeOrientation::kTopDown);
      trees->addWidget(pane);
    }
    layout->addWidget(trees, 1);

    auto* panel = new QWidget(this);
    panel->setFixedWidth(270);
    auto* side = new QVBoxLayout(panel);
    side->setContentsMargins(4, 0, 0, 0);
    auto* leaf_head = new QLabel(tr("<b>Game leaf</b>"), panel);
    side->addWidget(leaf_head);
    leaf_ = new QLabel(panel);
    leaf_->setObjectName("game-leaf");
    leaf_->setWordWrap(true);
    leaf_->setTextFormat(Qt::RichText);
    leaf_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    side->addWidget(leaf_);
    side->addSpacing(6);
    side->addWidget(new QLabel(tr("<b>Robots</b> (click a row to select)"), panel));
    table_ = new QTableWidget(0, 3, panel);
    table_->setObjectName("robot-states");
    table_->setHorizontalHeaderLabels({tr("Robot"), tr("Player state"), tr("Skill")});
    table_->verticalHeader()->hide();
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSelectionMode(QAbstractItemView::NoSelection);
    table_->setFocusPolicy(Qt::NoFocus);
    table_->setWordWrap(false);
    table_->setTextElideMode(Qt::ElideLeft);  // a state's last parts say the most
    table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
    table_->horizontalHeader()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
    table_->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
    side->addWidget(table_);
    error_ = new QLabel(panel);
    error_->setObjectName("tree-error");
    error_->setWordWrap(true);
    error_->setTextFormat(Qt::PlainText);
    error_->setStyleSheet("color: #b00020;");
    side->addWidget(error_);
    side->addStretch(1);
    layout->addWidget(panel);

    // Until the user drags the splitter, the two trees share the height as they need it.
    connect(splitter_, &QSplitter::splitterMoved, this, [this] { user_split_ = true; });
    connect(table_, &QTableWidget::cellClicked, this, [this](int row, int) {
      if (row >= 0 && row < static_cast<int>(row_ids_.size()))
        controller_.SelectRobot(row_ids_[static_cast<std::size_t>(row)]);
    });
    connect(&controller_, &Controller::selectionChanged, this, [this] {
      if (isVisible() && controller_.frame()) ShowFrame(controller_.frame());
    });

    // The sources are fixed for the strategy's lifetime: ask once, on the worker.
    std::shared_ptr<TreeSources> sources = sources_;
    controller_.Post([sources](Source& s) {
      Strategy* strategy = s.strategy();
      const std::lock_guard lock(sources->mutex);
      sources->answered = true;
      if (strategy) {
        sources->game = &strategy->game_tree();
        sources->player = &strategy->player_tree();
      }
    });
  }

  void ShowFrame(const std::shared_ptr<const Frame>& frame) override {
    UpdateTrees();
    const DecisionView d(frame->decision);
    const int selected = controller_.selected_robot();

    // The game tree.
    const QString game_file = game_->tree() ? Q(game_->tree()->file()) : QString();
    if (game_->tree())
      game_->SetActive(ActivePathNodes(*game_->tree(), d.game_leaf(), d.game_path()));
    SetText(game_title_, tr("<b>Game tree</b> &nbsp; leaf: <b>%1</b>")
                             .arg(d.game_leaf().empty() ? tr("(no decision yet)")
                                                        : Q(d.game_leaf()).toHtmlEscaped()));
    game_title_->setToolTip(game_file);

    // The selected robot's player tree.
    const RobotView* robot = d.robot(selected);
    QString head = tr("<b>Player tree</b> &nbsp; robot %1: ").arg(selected);
    std::vector<int> path;
    if (!robot) {
      head += tr("<i>not in the decision (not on the field)</i>");
    } else if (robot->goalkeeper) {
      head += tr("<i>the goalkeeper has no player state, so no path is drawn</i> (skill %1)")
                  .arg(Q(robot->skill).toHtmlEscaped());
    } else if (robot->player_state.empty()) {
      head += tr("<i>no player state in this decision</i> (skill %1)")
                  .arg(Q(robot->skill).toHtmlEscaped());
    } else {
      head += tr("<b>%1</b> (skill %2)")
                  .arg(Q(robot->player_state).toHtmlEscaped(), Q(robot->skill).toHtmlEscaped());
      if (player_->tree())
        path = ActivePathNodes(*player_->tree(), robot->player_state, robot->player_path);
    }
    player_->SetActive(std::move(path));
    SetText(player_title_, head);
    player_title_->setToolTip(player_->tree() ? Q(player_->tree()->file()) : QString());

    // The side panel.
    SetText(leaf_, d.game_leaf().empty() ? tr("no decision yet")
                                         : tr("%1<br>skills: %2")
                                               .arg(Q(d.game_leaf()).toHtmlEscaped(),
                                                    Joined(d.game_skills(), ", ").toHtmlEscaped()));
    ShowRobots(d, selected);
    AutoSplit();
    SetText(
        error_,
        frame->tree_reload_error.empty()
            ? QString()
            : tr("Tree file refused (the old tree stays):\n%1").arg(Q(frame->tree_reload_error)));
  }

 protected:
  void resizeEvent(QResizeEvent* event) override {
    Tab::resizeEvent(event);
    AutoSplit();
  }

 private:
  // Shares the splitter's height between the trees so the smaller of their scales is largest.
  void AutoSplit() {
    if (user_split_ || !game_->tree() || !player_->tree()) return;
    const QList<int> sizes = splitter_->sizes();
    if (sizes.size() != 2) return;
    const int total = sizes[0] + sizes[1];
    auto chrome = [](QLabel* title, QScrollArea* scroll) {
      return title->heightForWidth(std::max(100, title->width())) + 2 + 2 * scroll->frameWidth();
    };
    const int chrome_g = chrome(game_title_, game_scroll_);
    const int chrome_p = chrome(player_title_, player_scroll_);
    const double width = game_scroll_->width() - 2 * game_scroll_->frameWidth();
    const QSizeF g = game_->layout_size(), p = player_->layout_size();
    const double h = StackedSplit(width, total - chrome_g - chrome_p, g.width(), g.height(),
                                  p.width(), p.height(), TreeView::kMaxScale);
    const int first = chrome_g + static_cast<int>(h);
    if (std::abs(first - sizes[0]) > 2) splitter_->setSizes({first, total - first});
  }

  static void SetText(QLabel* label, const QString& text) {
    if (label->text() != text) label->setText(text);
  }

  // Takes the trees the sources hold now; a view lays a tree out again only for a new serial.
  void UpdateTrees() {
    TreeSource* game = nullptr;
    TreeSource* player = nullptr;
    {
      const std::lock_guard lock(sources_->mutex);
      if (sources_->answered && !sources_->game) {
        game_->SetNoTreeMessage(tr("this source has no strategy: no trees to draw"));
        player_->SetNoTreeMessage(tr("this source has no strategy: no trees to draw"));
      }
      game = sources_->game;
      player = sources_->player;
    }
    if (game) game_->SetTree(game->tree());
    if (player) player_->SetTree(player->tree());
  }

  void ShowRobots(const DecisionView& d, int selected) {
    const int rows = static_cast<int>(d.team().size());
    if (table_->rowCount() != rows) table_->setRowCount(rows);
    row_ids_.clear();
    for (int r = 0; r < rows; ++r) {
      const RobotView& robot = d.team()[static_cast<std::size_t>(r)];
      row_ids_.push_back(robot.id);
      const QString state = robot.goalkeeper ? tr("(goalkeeper)") : Q(robot.player_state);
      const QString cells[3] = {QString::number(robot.id), state, Q(robot.skill)};
      for (int col = 0; col < 3; ++col) {
        QTableWidgetItem* item = table_->item(r, col);
        if (!item) {
          item = new QTableWidgetItem;
          table_->setItem(r, col, item);
        }
        if (item->text() != cells[col]) item->setText(cells[col]);
        if (col == 1) item->setToolTip(Q(robot.player_state));
        QFont f = item->font();
        if (f.bold() != (robot.id == selected)) {
          f.setBold(robot.id == selected);
          item->setFont(f);
        }
        item->setBackground(robot.id == selected ? QColor(214, 228, 255) : QColor(Qt::white));
      }
    }
  }

  std::shared_ptr<TreeSources> sources_;
  QSplitter* splitter_ = nullptr;
  QScrollArea* game_scroll_ = nullptr;
  QScrollArea* player_scroll_ = nullptr;
  bool user_split_ = false;
  QLabel* game_title_ = nullptr;
  QLabel* player_title_ = nullptr;
  TreeView* game_ = nullptr;
  TreeView* player_ = nullptr;
  QLabel* leaf_ = nullptr;
  QTableWidget* table_ = nullptr;
  QLabel* error_ = nullptr;
  std::vector<int> row_ids_;
};

}  // namespace

Tab* MakeStrategyTab(Controller& controller) {
  return new StrategyTab(controller);
}

}  // namespace pbs::gui
