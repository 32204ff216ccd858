#include "pbs/gui/widgets.h"

#include <unistd.h>
#include <QDateTime>
#include <QHBoxLayout>
#include <QMouseEvent>
#include <QPainter>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>

#include "pbs/core/skill_registry.h"
#include "pbs/gui/json_view.h"

namespace pbs::gui {

QColor LevelColor(Level level) {
  switch (level) {
    case Level::kNormal:
      return QColor(255, 255, 255);
    case Level::kWarning:
      return QColor(255, 165, 0);
    case Level::kAlert:
      return QColor(230, 40, 40);
    case Level::kDisconnected:
      return QColor(255, 150, 200);
  }
  return Qt::gray;
}

RobotBoxWidget::RobotBoxWidget(int robot_id, QWidget* parent)
    : QWidget(parent), robot_id_(robot_id) {
  box_.robot_id = robot_id;
  box_.level = Level::kDisconnected;
  setMinimumSize(150, 120);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
  setToolTip(tr("Robot %1: click to select (or press %1)").arg(robot_id));
}

void RobotBoxWidget::SetBox(const RobotBox& box, bool selected) {
  box_ = box;
  selected_ = selected;
  update();
}

QColor RobotBoxWidget::background() const {
  return LevelColor(box_.level);
}

void RobotBoxWidget::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  const QRectF r = QRectF(rect()).adjusted(2, 2, -2, -2);
  p.setBrush(background());
  p.setPen(QPen(selected_ ? QColor(30, 90, 220) : QColor(90, 90, 90), selected_ ? 4 : 1));
  p.drawRoundedRect(r, 6, 6);
  // Title: number, skill and player state; the selected box's title is on blue.
  QFont f = font();
  const int base = std::max(9, std::min(13, height() / 12));
  f.setPixelSize(base + 2);
  f.setBold(true);
  p.setFont(f);
  const QRectF title(r.left() + 4, r.top() + 3, r.width() - 8, base + 6);
  if (selected_) p.fillRect(title, QColor(30, 90, 220));
  p.setPen(selected_ ? Qt::white : Qt::black);
  QString head = QString("%1").arg(robot_id_);
  if (!box_.skill.empty()) head += "  " + QString::fromStdString(box_.skill);
  if (!box_.player_state.empty()) head += "  " + QString::fromStdString(box_.player_state);
  p.drawText(title.adjusted(3, 0, 0, 0), Qt::AlignVCenter | Qt::AlignLeft,
             p.fontMetrics().elidedText(head, Qt::ElideRight, static_cast<int>(title.width())));
  // Every item, in as few columns as let them all fit (the seed shows all of Table 3), each
  // on its own level's colour.
  const double top = title.bottom() + 3;
  const double avail_h = r.bottom() - top - 2;
  const int n = static_cast<int>(box_.items.size());
  int cols = 2, line_h = 16;
  for (cols = 2; cols < 5; ++cols) {
    const int rows = (n + cols - 1) / cols;
    line_h = rows > 0 ? static_cast<int>(avail_h / rows) : 16;
    if (line_h >= 12 || (r.width() - 8) / (cols + 1) < 64) break;
  }
  line_h = std::min(line_h, base + 5);
  f.setPixelSize(std::max(8, std::min(base, line_h - 3)));
  f.setBold(false);
  p.setFont(f);
  const double col_w = (r.width() - 8) / cols;
  int row = 0, col = 0;
  for (const BoxItem& item : box_.items) {
    const QRectF cell(r.left() + 4 + col * col_w, top + row * line_h, col_w - 2, line_h - 1);
    if (cell.bottom() > r.bottom()) break;
    if (item.level != Level::kNormal) {
      p.fillRect(cell, LevelColor(item.level).lighter(item.level == Level::kAlert ? 100 : 115));
    }
    p.setPen(Qt::black);
    const QString text =
        QString::fromStdString(item.icon) + " " + QString::fromStdString(item.text);
    p.drawText(cell.adjusted(2, 0, 0, 0), Qt::AlignVCenter | Qt::AlignLeft,
               p.fontMetrics().elidedText(text, Qt::ElideRight, static_cast<int>(cell.width())));
    if (++col == cols) col = 0, ++row;
  }
}

void RobotBoxWidget::mousePressEvent(QMouseEvent*) {
  emit clicked(robot_id_);
}

RobotBoxes::RobotBoxes(QWidget* parent) : QWidget(parent) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(4);
  for (int id = 1; id <= 5; ++id) {
    auto* b = new RobotBoxWidget(id, this);
    boxes_[static_cast<std::size_t>(id - 1)] = b;
    layout->addWidget(b);
    connect(b, &RobotBoxWidget::clicked, this, &RobotBoxes::robotClicked);
  }
}

RobotBoxWidget* RobotBoxes::box(int robot_id) const {
  return robot_id >= 1 && robot_id <= 5 ? boxes_[static_cast<std::size_t>(robot_id - 1)] : nullptr;
}

std::vector<RobotBox> RobotBoxes::Update(const Frame& frame, int selected,
                                         const std::string& commit) {
  const DecisionView view(frame.decision);
  const std::string expected = commit.empty() ? MajorityCommit(frame.reports) : commit;
  std::vector<RobotBox> out;
  for (int id = 1; id <= 5; ++id) {
    const RobotReport* report = nullptr;
    for (const RobotReport& r : frame.reports)
      if (r.robot_id == id) report = &r;
    const link::RobotLinkStats* stats = nullptr;
    for (const link::RobotLinkStats& s : frame.link)
      if (s.robot_id == id) stats = &s;
    RobotBox b = MakeRobotBox(id, report, stats, expected);
    if (const RobotView* r = view.robot(id)) {
      b.skill = r->skill;
      b.player_state = r->goalkeeper ? "goalkeeper" : r->player_state;
    }
    if (const auto& m = frame.manual[static_cast<std::size_t>(id - 1)]) {
      // The robot runs the manual command, not the strategy's: name the skill it runs.
      b.skill = (frame.skills ? frame.skills->NameOf(m->skill_id)
                              : "skill " + std::to_string(m->skill_id)) +
                " (manual)";
    }
    boxes_[static_cast<std::size_t>(id - 1)]->SetBox(b, id == selected);
    out.push_back(std::move(b));
  }
  return out;
}

namespace {

QLabel* Field(QWidget* parent, QHBoxLayout* layout, int stretch = 0) {
  auto* l = new QLabel(parent);
  l->setTextFormat(Qt::PlainText);
  layout->addWidget(l, stretch);
  return l;
}

/// This process's CPU seconds and resident memory (Linux /proc).
void ProcessFigures(double* cpu_s, double* rss_mb) {
  *cpu_s = static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
  *rss_mb = 0;
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  if (statm >> pages >> resident)
    *rss_mb =
        static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1048576.0;
}

}  // namespace

StatusLine::StatusLine(QWidget* parent) : QWidget(parent) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 0, 4, 0);
  layout->setSpacing(16);
  loop_ = Field(this, layout);
  machine_ = Field(this, layout);
  log_ = Field(this, layout);
  message_ = Field(this, layout, 1);
  refbox_ = Field(this, layout);
  network_ = Field(this, layout);
  faults_ = Field(this, layout);
  faults_->setObjectName("status-plugin-faults");
  faults_->setStyleSheet("color: rgb(200, 0, 0)");
  faults_->hide();
  clock_ = Field(this, layout);
}

void StatusLine::ShowMessage(const QString& message) {
  message_->setText(message);
}

void StatusLine::Update(const Frame& f) {
  loop_->setText(QString("tick %1 us  loop %2 us%3")
                     .arg(f.tick_us, 0, 'f', 0)
                     .arg(f.loop_us, 0, 'f', 0)
                     .arg(f.source == "sim" ? QString("  %1x").arg(f.real_time_factor, 0, 'f', 1)
                                            : QString()));
  double cpu_s = 0, rss_mb = 0;
  ProcessFigures(&cpu_s, &rss_mb);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  if (last_cpu_s_ >= 0 && wall_s - last_wall_s_ >= 0.5) {
    cpu_pct_ = 100 * (cpu_s - last_cpu_s_) / (wall_s - last_wall_s_);
    last_cpu_s_ = cpu_s, last_wall_s_ = wall_s;
  } else if (last_cpu_s_ < 0) {
    last_cpu_s_ = cpu_s, last_wall_s_ = wall_s;
  }
  machine_->setText(QString("CPU %1 %  mem %2 MB").arg(cpu_pct_, 0, 'f', 0).arg(rss_mb, 0, 'f', 0));
  refbox_->setText(QString("RefBox %1%2")
                       .arg(QString::fromStdString(f.refbox_state))
                       .arg(f.refbox_last_command.empty()
                                ? QString()
                                : " " + QString::fromStdString(f.refbox_last_command)));
  int up = 0;
  double rate = 0;
  for (const link::RobotLinkStats& s : f.link) {
    if (s.state == link::LinkState::kConnected) ++up;
    rate += s.rate_hz;
  }
  network_->setText(
      QString("network %1/%2 robots  %3 pkt/s").arg(up).arg(f.link.size()).arg(rate, 0, 'f', 0));
  log_->setText(f.log_path.empty() ? QString("log off")
                                   : "log " + QString::fromStdString(f.log_path));
  if (!f.log_error.empty())
    log_->setText("LOG STOPPED (the match goes on): " + QString::fromStdString(f.log_error));
  log_->setStyleSheet(f.log_error.empty() ? "" : "color: #c00000; font-weight: bold;");
  clock_->setText(QDateTime::currentDateTime().toString("yyyy-MM-dd HH:mm:ss"));
  if (!f.tree_reload_error.empty())
    message_->setText("tree refused: " + QString::fromStdString(f.tree_reload_error));
  // A plugin that failed: how often, and the newest fault (a replay: the recorded tick's).
  QString faults;
  if (f.plugin_faults > 0) {
    faults = QString("plugin faults %1: %2")
                 .arg(f.plugin_faults)
                 .arg(QString::fromStdString(f.last_plugin_fault));
  } else if (f.decision.is_object() && f.decision.contains("faults") &&
             f.decision["faults"].is_array() && !f.decision["faults"].empty()) {
    const Json& first = f.decision["faults"][0];
    faults = QString("plugin faults in this tick: plugin '%1' %2: %3")
                 .arg(QString::fromStdString(first.value("plugin", std::string("?"))))
                 .arg(QString::fromStdString(first.value("call", std::string("?"))))
                 .arg(QString::fromStdString(first.value("what", std::string())));
  }
  faults_->setText(faults);
  faults_->setToolTip(faults);
  faults_->setVisible(!faults.isEmpty());
}

QString StatusLine::text() const {
  QStringList parts{loop_->text(),    machine_->text(), log_->text(),
                    message_->text(), refbox_->text(),  network_->text()};
  if (!faults_->text().isEmpty()) parts << faults_->text();
  parts << clock_->text();
  return parts.join("  |  ");
}

}  // namespace pbs::gui
