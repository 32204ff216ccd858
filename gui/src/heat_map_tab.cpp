// F3, Heat Maps (seed 8.1.3, Figure 65): the selected robot's final map coloured by eq 8.1 at
// the grid's full resolution with its target marked, or the map it would have in any player
// state (checkbox + dropdown); one trackbar per base-map weight of the shown state, changing the
// strategy's tree live; Save writes the weights to the user's copy of the tree (never the shipped
// file: TreeWeightEditor::save_path), Save As to a file the user picks. Every TreeWeightEditor
// call runs on the runner's worker (as a posted action), because the strategy uses the tree
// there; what the tab shows of the editor comes back in the Frame (Frame::Tuning). Below the
// weights, one trackbar per parameter of a chosen base map (the opponents' cone's angle, a
// stamp's radius): the engine precomputes the change on its own thread and swaps it in at a
// later tick (HeatMapEngine::SetParamsInBackground), so the tick never waits for it; the tab
// shows them as a config's "plugins" entry, and "Save parameters" writes that entry into the
// strategy's config when it is the user's own, else into the user's layer over the shipped one
// (DefaultParamsSavePath).
#include <QCheckBox>
#include <QComboBox>
#include <QElapsedTimer>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLinearGradient>
#include <QMouseEvent>
#include <QPainter>
#include <QPushButton>
#include <QScrollArea>
#include <QSlider>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <utility>

#include "pbs/core/error.h"
#include "pbs/core/heat_map.h"
#include "pbs/core/param_save.h"
#include "pbs/core/strategy.h"
#include "pbs/core/tree_edit.h"
#include "pbs/gui/field_widget.h"
#include "pbs/gui/tabs.h"

namespace pbs::gui {
namespace {

// How long a trackbar the user just moved keeps its own value against frames that were made
// before the edit reached the worker (otherwise it would jump back for a moment).
constexpr qint64 kHoldMs = 600;

QString Weight(double w) {
  return QString::number(w, 'f', std::abs(w * 100 - std::round(w * 100)) > 1e-9 ? 3 : 2);
}

// Eq 8.1 as a bar, -1 (blue) to +1 (red).
class HeatLegend final : public QWidget {
 public:
  explicit HeatLegend(QWidget* parent) : QWidget(parent) {
    setMinimumHeight(44);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter p(this);
    const int text_h = fontMetrics().height();
    const QRect bar(6, 2, width() - 12, height() - text_h - 6);
    QLinearGradient g(bar.topLeft(), bar.topRight());
    for (int i = 0; i <= 8; ++i) g.setColorAt(i / 8.0, HeatColor(-1.0f + i / 4.0f));
    p.fillRect(bar, g);
    p.setPen(palette().windowText().color());
    p.drawRect(bar.adjusted(0, 0, -1, -1));
    const int y = bar.bottom() + 2;
    const QRect labels(bar.left(), y, bar.width(), text_h + 2);
    p.drawText(labels, Qt::AlignLeft | Qt::AlignTop, tr("-1 avoid"));
    p.drawText(labels, Qt::AlignHCenter | Qt::AlignTop, tr("0"));
    p.drawText(labels, Qt::AlignRight | Qt::AlignTop, tr("+1 go"));
  }
};

// What actions running on the worker tell the tab (results of saves and refused edits).
struct Mailbox {
  struct Note {
    bool ok = true;
    bool save = false;
    std::string text;
  };
  /// A map's values in use, collected on the worker for "Save parameters" (the file is written
  /// on the window's thread, so the ticks never wait for a disk).
  struct ParamsToSave {
    std::string map, config_file;
    std::vector<SavedParam> values;
  };
  std::mutex mu;
  std::vector<Note> notes;
  std::vector<ParamsToSave> params_to_save;
  bool save_params_again = false;  // a change was still being precomputed: save after it
  void Add(Note n) {
    std::lock_guard lock(mu);
    notes.push_back(std::move(n));
  }
  void Add(ParamsToSave p) {
    std::lock_guard lock(mu);
    params_to_save.push_back(std::move(p));
  }
  void SaveParamsAgain() {
    std::lock_guard lock(mu);
    save_params_again = true;
  }
  std::vector<ParamsToSave> TakeParams(bool* again) {
    std::lock_guard lock(mu);
    std::vector<ParamsToSave> out;
    out.swap(params_to_save);
    *again = std::exchange(save_params_again, false);
    return out;
  }
  std::vector<Note> Take() {
    std::lock_guard lock(mu);
    std::vector<Note> out;
    out.swap(notes);
    return out;
  }
};

class HeatMapTab final : public Tab {
 public:
  explicit HeatMapTab(Controller& c) : Tab(c), mail_(std::make_shared<Mailbox>()) {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);

    auto* left = new QVBoxLayout;
    notice_ = new QLabel(this);
    notice_->setObjectName("heat-notice");
    notice_->setWordWrap(true);
    QFont bold = notice_->font();
    bold.setBold(true);
    bold.setPointSizeF(bold.pointSizeF() * 1.15);
    notice_->setFont(bold);
    left->addWidget(notice_);
    field_ = new FieldWidget(this);
    field_->setObjectName("heat-field");
    field_->SetShowHeatMap(true);
    field_->setMouseTracking(true);  // the value under the cursor
    field_->installEventFilter(this);
    left->addWidget(field_, 1);
    layout->addLayout(left, 1);

    auto* panel = new QWidget(this);
    panel->setMinimumWidth(300);
    panel->setMaximumWidth(380);
    auto* side = new QVBoxLayout(panel);
    side->setContentsMargins(4, 0, 4, 0);

    auto* legend_box = new QGroupBox(tr("Eq 8.1"), panel);
    auto* lb = new QVBoxLayout(legend_box);
    lb->setContentsMargins(4, 2, 4, 2);
    lb->addWidget(new HeatLegend(legend_box));
    hover_ = new QLabel(tr("point at the map for its value"), legend_box);
    hover_->setObjectName("heat-hover");
    lb->addWidget(hover_);
    side->addWidget(legend_box);

    other_ = new QCheckBox(tr("Show another player state:"), panel);
    other_->setObjectName("heat-other-state");
    side->addWidget(other_);
    states_ = new QComboBox(panel);
    states_->setObjectName("heat-state");
    states_->setEnabled(false);
    states_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    states_->setMinimumContentsLength(20);
    side->addWidget(states_);
    connect(other_, &QCheckBox::toggled, this, [this](bool on) {
      states_->setEnabled(on);
      ViewChanged();
    });
    connect(states_, &QComboBox::currentTextChanged, this, [this] {
      if (other_->isChecked()) ViewChanged();
    });

    weights_box_ = new QGroupBox(tr("Weights"), panel);
    auto* wb = new QVBoxLayout(weights_box_);
    wb->setContentsMargins(2, 2, 2, 2);
    auto* scroll = new QScrollArea(weights_box_);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto* inner = new QWidget(scroll);
    grid_ = new QGridLayout(inner);
    grid_->setContentsMargins(2, 2, 2, 2);
    grid_->setVerticalSpacing(5);
    grid_->setColumnStretch(1, 1);
    scroll->setWidget(inner);
    wb->addWidget(scroll);
    side->addWidget(weights_box_, 1);

    params_box_ = new QGroupBox(tr("Map parameters (live)"), panel);
    auto* pb = new QVBoxLayout(params_box_);
    pb->setContentsMargins(2, 2, 2, 2);
    param_maps_ = new QComboBox(params_box_);
    param_maps_->setObjectName("heat-param-map");
    param_maps_->setToolTip(tr("The base map whose parameters the trackbars below change"));
    pb->addWidget(param_maps_);
    param_grid_ = new QGridLayout;
    param_grid_->setContentsMargins(2, 2, 2, 2);
    param_grid_->setColumnStretch(1, 1);
    pb->addLayout(param_grid_);
    param_config_ = new QLabel(params_box_);
    param_config_->setObjectName("heat-param-config");
    param_config_->setWordWrap(true);
    param_config_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    param_config_->setToolTip(
        tr("To keep these values: this entry in a config given to --config "
           "(docs/formats.md), which Save parameters writes"));
    QFont mono = param_config_->font();
    mono.setFamily("monospace");
    mono.setPointSizeF(mono.pointSizeF() * 0.85);
    param_config_->setFont(mono);
    pb->addWidget(param_config_);
    param_save_ = new QPushButton(tr("Save parameters"), params_box_);
    param_save_->setObjectName("heat-param-save");
    connect(param_save_, &QPushButton::clicked, this, [this] {
      param_save_wanted_ = true;
      if (frame_) UpdateParams(*frame_);
    });
    pb->addWidget(param_save_, 0, Qt::AlignLeft);
    side->addWidget(params_box_);
    connect(param_maps_, &QComboBox::currentTextChanged, this, [this] {
      if (frame_) UpdateParams(*frame_);
    });

    auto* save_row = new QHBoxLayout;
    save_ = new QPushButton(tr("Save"), panel);
    save_->setObjectName("heat-save");
    connect(save_, &QPushButton::clicked, this, [this] { Save(""); });
    save_row->addWidget(save_);
    save_as_ = new QPushButton(tr("Save As…"), panel);
    save_as_->setObjectName("heat-save-as");
    connect(save_as_, &QPushButton::clicked, this, [this] { AskSaveAs(); });
    save_row->addWidget(save_as_);
    modified_ = new QLabel(panel);
    modified_->setObjectName("heat-modified");
    save_row->addWidget(modified_, 1);
    side->addLayout(save_row);
    result_ = new QLabel(panel);
    result_->setObjectName("heat-result");
    result_->setWordWrap(true);
    result_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    side->addWidget(result_);
    file_ = new QLabel(panel);
    file_->setObjectName("heat-file");
    file_->setWordWrap(true);
    QFont small = file_->font();
    small.setPointSizeF(small.pointSizeF() * 0.85);
    file_->setFont(small);
    side->addWidget(file_);
    layout->addWidget(panel);

    connect(&controller_, &Controller::selectionChanged, this,
            [this](int id) { field_->SetSelectedRobot(id); });
    field_->SetSelectedRobot(controller_.selected_robot());
  }

  void AdjustView(ViewRequest& view) const override {
    view.want_map = true;
    view.map_state = other_->isChecked() ? states_->currentText().toStdString() : "";
  }

  void ShowFrame(const std::shared_ptr<const Frame>& frame) override {
    frame_ = frame;
    ++shown_serial_;
    const Frame& f = *frame;
    field_->SetSelectedRobot(controller_.selected_robot());
    field_->SetFrame(frame);
    const bool saved_now = TakeNotes();
    WriteParams();
    ShowNotice(f);
    const Frame::Tuning& t = f.tuning;
    UpdateStates(t.player_states);
    UpdateWeights(t);
    UpdateParams(f);
    // The file changed on disk while edits were unsaved: the editor dropped them.
    if (last_dirty_ && t.available && !t.dirty && !saved_now && saves_pending_ == 0)
      SetResult(false, tr("The tree file changed on disk: reloaded it, unsaved edits dropped."));
    if (t.available) last_dirty_ = t.dirty;
    // A file refused on disk (broken JSON, a misspelt key) is not "as in the file": the strategy
    // still runs the tree it had.
    const bool refused = !f.tree_reload_error.empty();
    modified_->setText(!t.available ? QString()
                       : refused ? tr("● the file on disk is refused: running the last good tree")
                       : t.dirty ? tr("● modified, not saved")
                                 : tr("as in the file"));
    modified_->setStyleSheet(refused   ? "color: #c00000; font-weight: bold;"
                             : t.dirty ? "color: #d06000; font-weight: bold;"
                                       : "color: gray;");
    save_->setEnabled(t.available);
    save_as_->setEnabled(t.available);
    save_path_ = QString::fromStdString(t.save_path);
    // Where Save writes, short (a long label would make the window taller); the tooltip says
    // which file the strategy reads.
    QString file = !t.available          ? QString::fromStdString(t.error)
                   : t.save_path.empty() ? tr("Save: no user folder, use Save As")
                                         : tr("Save writes %1").arg(save_path_);
    file_->setToolTip(!t.available ? QString()
                      : t.save_path == t.path
                          ? tr("The strategy reads this file; Save writes it back.")
                          : tr("The strategy reads %1 (never written by Save).")
                                .arg(QString::fromStdString(t.path)));
    if (!f.tree_reload_error.empty())
      file = tr("The edited file is refused (the old tree is kept): %1")
                 .arg(QString::fromStdString(f.tree_reload_error));
    file_->setText(file);
    file_->setStyleSheet(f.tree_reload_error.empty() && t.available ? "" : "color: #c00000;");
    UpdateHover();
  }

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (watched == field_) {
      if (event->type() == QEvent::MouseMove) {
        mouse_ = static_cast<QMouseEvent*>(event)->position();
        has_mouse_ = true;
        UpdateHover();
      } else if (event->type() == QEvent::Leave) {
        has_mouse_ = false;
        UpdateHover();
      }
    }
    return Tab::eventFilter(watched, event);
  }

 private:
  // A name, a trackbar and its value on one line of a grid.
  struct SliderRow {
    QLabel* name = nullptr;
    QSlider* slider = nullptr;
    QLabel* value = nullptr;
    qint64 held_until_ms = 0;  ///< the user's value wins over older frames until then
    void Place(QGridLayout* grid, int line) const {
      grid->addWidget(name, line, 0);
      grid->addWidget(slider, line, 1);
      grid->addWidget(value, line, 2);
      // Children added to a visible widget show only once the event loop runs; a frame shown
      // before that (or a screenshot) must have them.
      name->show();
      slider->show();
      value->show();
    }
    void Destroy() const {
      delete name;
      delete slider;
      delete value;
    }
  };
  struct Row : SliderRow {
    std::string map;
  };
  // One parameter of the chosen map: a trackbar over [min, max] (whole steps, or 1000 of them).
  struct ParamRow : SliderRow {
    Frame::MapParameter spec;
    double current = 0;  ///< the engine's value, or the user's since it moved the trackbar
    // The trackbar's whole range, or none (an empty one: the trackbar is disabled).
    int Low() const { return spec.whole ? ToInt(std::ceil(spec.min)) : 0; }
    int High() const {
      return spec.whole ? std::max(Low(), ToInt(std::floor(spec.max))) : kParamSteps;
    }
    bool Movable() const { return spec.whole ? Low() < High() : spec.max > spec.min; }
    // A step's value: whole, or rounded to a decimal one place finer than a step (so that a
    // config gets 6.0004, not 6.000400000000001), the ends exactly min and max.
    double ValueOf(int v) const {
      if (spec.whole) return std::clamp(v, Low(), High());
      if (v <= 0) return spec.min;
      if (v >= kParamSteps) return spec.max;
      const double step = (spec.max - spec.min) / kParamSteps;
      const double scale = std::pow(10.0, std::clamp(std::ceil(-std::log10(step)) + 1, 0.0, 12.0));
      const double x = std::round((spec.min + step * v) * scale) / scale;
      return std::clamp(x, spec.min, spec.max);
    }
    int PositionOf(double x) const {
      if (spec.whole) return std::clamp(ToInt(std::round(x)), Low(), High());
      if (!(spec.max > spec.min)) return 0;
      return std::clamp(ToInt(std::round((x - spec.min) / (spec.max - spec.min) * kParamSteps)), 0,
                        kParamSteps);
    }
    static int ToInt(double x) { return static_cast<int>(std::clamp(x, -1e9, 1e9)); }
  };
  static constexpr int kParamSteps = 1000;

  // Tells the runner what to compute now (the window only asks on tab or robot changes), and
  // wakes a paused runner so the new map shows without a tick.
  void ViewChanged() {
    ViewRequest v = controller_.runner().view();
    AdjustView(v);
    controller_.runner().SetView(v);
    controller_.Post([](Source&) {});
  }

  void ShowNotice(const Frame& f) {
    const int id = controller_.selected_robot();
    QString text;
    bool problem = false;
    if (f.has_map) {
      const QString state = QString::fromStdString(f.map.player_state);
      text = other_->isChecked() ? tr("Robot %1 as if in player state %2").arg(id).arg(state)
                                 : tr("Robot %1, player state %2").arg(id).arg(state);
      if (!f.map.has_target) text += tr(" (no target)");
    } else if (!f.map_error.empty()) {
      text = QString::fromStdString(f.map_error);
      problem = true;
    } else if (!f.decision.is_object()) {
      text = tr("No tick yet: no heat map.");
      problem = true;
    } else {
      text = tr("Robot %1 has no heat map now (the goalkeeper, or not on the field, stopped or "
                "parked).")
                 .arg(id);
      problem = true;
    }
    notice_->setText(text);
    notice_->setStyleSheet(problem ? "color: #c00000;" : "");
  }

  void UpdateStates(const std::vector<std::string>& states) {
    if (states == states_shown_) return;
    states_shown_ = states;
    const QString current = states_->currentText();
    const QSignalBlocker block(states_);
    states_->clear();
    for (const std::string& s : states) states_->addItem(QString::fromStdString(s));
    const int i = states_->findText(current);
    if (i >= 0) {
      states_->setCurrentIndex(i);
    } else if (other_->isChecked() && !current.isEmpty()) {
      // The chosen state is gone from the reloaded tree: show the first one instead.
      SetResult(false, tr("Player state %1 is no longer in the tree.").arg(current));
      ViewChanged();
    }
  }

  void RebuildRows(const std::vector<std::string>& maps) {
    for (const Row& r : rows_) r.Destroy();
    rows_.clear();
    QWidget* inner = grid_->parentWidget();
    int line = 0;
    for (const std::string& map : maps) {
      Row r;
      r.map = map;
      r.name = new QLabel(QString::fromStdString(map), inner);
      r.slider = new QSlider(Qt::Horizontal, inner);
      r.slider->setObjectName(QString::fromStdString("heat-weight-" + map));
      r.slider->setRange(0, 100);
      r.slider->setSingleStep(1);
      r.slider->setPageStep(10);
      r.value = new QLabel(inner);
      r.value->setObjectName(QString::fromStdString("heat-weight-value-" + map));
      r.value->setMinimumWidth(r.value->fontMetrics().horizontalAdvance("0.000") + 4);
      r.value->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
      r.Place(grid_, line);
      const std::size_t index = rows_.size();
      connect(r.slider, &QSlider::valueChanged, this, [this, index](int v) { Edited(index, v); });
      rows_.push_back(r);
      ++line;
    }
    for (int i = 0; i <= line; ++i) grid_->setRowStretch(i, i == line ? 1 : 0);  // rows on top
    maps_shown_ = maps;
  }

  void UpdateWeights(const Frame::Tuning& t) {
    if (t.base_maps != maps_shown_) RebuildRows(t.base_maps);
    const bool known = std::find(t.player_states.begin(), t.player_states.end(), t.shown_state) !=
                       t.player_states.end();
    shown_state_ = known ? t.shown_state : "";
    weights_box_->setTitle(known ? tr("Weights of %1").arg(QString::fromStdString(t.shown_state))
                           : t.shown_state.empty()
                               ? tr("Weights (no player state to show)")
                               : tr("Weights (%1 is not a player state of the tree)")
                                     .arg(QString::fromStdString(t.shown_state)));
    std::map<std::string, double> weights(t.shown_weights.begin(), t.shown_weights.end());
    const qint64 now = clock_.isValid() ? clock_.elapsed() : 0;
    for (Row& r : rows_) {
      r.slider->setEnabled(known);
      if (!known) {
        r.value->setText("-");
        continue;
      }
      const auto it = weights.find(r.map);
      const double w = it == weights.end() ? 0.0 : it->second;
      const int v = static_cast<int>(std::lround(w * 100));
      if (v == r.slider->value()) r.held_until_ms = 0;  // the tree has the user's value now
      if (r.slider->isSliderDown() || now < r.held_until_ms) continue;
      const QSignalBlocker block(r.slider);
      r.slider->setValue(v);
      r.value->setText(Weight(w));
      // A map the leaf does not name weighs 0: greyed, so the named ones stand out.
      r.name->setStyleSheet(it == weights.end() ? "color: gray;" : "");
    }
  }

  // A trackbar moved (by the user): the edit goes to the worker; the next tick uses it.
  void Edited(std::size_t index, int v) {
    if (index >= rows_.size() || shown_state_.empty()) return;
    Row& r = rows_[index];
    if (!clock_.isValid()) clock_.start();
    r.held_until_ms = clock_.elapsed() + kHoldMs;
    const double w = v / 100.0;
    r.value->setText(Weight(w));
    controller_.Post([mail = mail_, state = shown_state_, map = r.map, w](Source& s) {
      try {
        TreeWeightEditor* editor = s.weights();
        if (!editor) throw Error("this source has no player tree to tune");
        editor->SetWeight(state, map, w);
      } catch (const std::exception& e) {
        mail->Add({false, false, std::string("weight refused: ") + e.what()});
        throw;  // the runner shows it in the status bar
      }
    });
  }

  // Save As: a file dialog (not the platform's, so that it behaves the same everywhere, tests
  // included) opened beside the file Save would write.
  void AskSaveAs() {
    auto* dialog = new QFileDialog(this, tr("Save the tree as"), QFileInfo(save_path_).path(),
                                   tr("Trees (*.json)"));
    dialog->setObjectName("heat-save-as-dialog");
    dialog->setAcceptMode(QFileDialog::AcceptSave);
    dialog->setDefaultSuffix("json");
    dialog->setOption(QFileDialog::DontUseNativeDialog);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    if (!save_path_.isEmpty()) dialog->selectFile(QFileInfo(save_path_).fileName());
    connect(dialog, &QFileDialog::fileSelected, this,
            [this](const QString& path) { Save(path.toStdString()); });
    dialog->open();
  }

  // Save ("" target: to the editor's save_path) or Save As.
  void Save(const std::string& target) {
    ++saves_pending_;
    controller_.Post([mail = mail_, target](Source& s) {
      try {
        TreeWeightEditor* editor = s.weights();
        if (!editor) throw Error("this source has no player tree to tune");
        const TreeSaveResult r = target.empty() ? editor->Save() : editor->SaveAs(target);
        std::string text = "saved the weights to " + r.path;
        if (!r.backup.empty()) text += " (the old file kept as " + r.backup + ")";
        if (r.path != editor->path())
          text += r.config.empty()
                      ? "; to play them, name it as trees.player in a config given to --config"
                      : "; to play them: --config " + r.config;
        mail->Add({true, true, text});
      } catch (const std::exception& e) {
        mail->Add({false, true, std::string("save failed: ") + e.what()});
      }
    });
  }

  static QString ParamText(const Frame::MapParameter& p, double v) {
    return p.whole ? QString::number(std::llround(v)) : QString::number(v, 'g', 4);
  }
  // As a config must have it: the shortest text that reads back as the same number.
  static QString ConfigNumber(double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return QString::fromLatin1(buf, static_cast<int>(r.ptr - buf));
  }

  // The chosen map's trackbars: rebuilt when the map or its parameters change, else moved to the
  // engine's values (except one the user holds); refusals and the config entry below them.
  void UpdateParams(const Frame& f) {
    std::vector<std::string> maps;
    for (const Frame::MapParams& m : f.map_params) maps.push_back(m.map);
    if (maps != param_maps_shown_) {
      const QString current = param_maps_->currentText();
      const QSignalBlocker block(param_maps_);
      param_maps_->clear();
      for (const std::string& m : maps) param_maps_->addItem(QString::fromStdString(m));
      const int i = param_maps_->findText(current);
      param_maps_->setCurrentIndex(i >= 0 ? i : 0);
      param_maps_shown_ = maps;
    }
    params_box_->setVisible(!maps.empty());
    const std::string map = param_maps_->currentText().toStdString();
    const Frame::MapParams* shown = nullptr;
    for (const Frame::MapParams& m : f.map_params)
      if (m.map == map) shown = &m;
    std::vector<std::string> names;
    if (shown)
      for (const Frame::MapParameter& p : shown->parameters) names.push_back(p.name);
    if (map != param_map_ || names != param_names_) RebuildParamRows(map, shown);
    if (!shown) return;
    const qint64 now = clock_.isValid() ? clock_.elapsed() : 0;
    for (std::size_t k = 0; k < param_rows_.size(); ++k) {
      ParamRow& r = param_rows_[k];
      const double v = shown->parameters[k].value;
      if (r.PositionOf(v) == r.slider->value()) r.held_until_ms = 0;  // in use now
      if (r.slider->isSliderDown() || now < r.held_until_ms) continue;
      r.current = v;
      const QSignalBlocker block(r.slider);
      r.slider->setValue(r.PositionOf(v));
      r.value->setText(ParamText(r.spec, v));
    }
    // What a config needs to start with these values.
    QString entry;
    for (const ParamRow& r : param_rows_)
      entry += QString("%1\"%2\": %3")
                   .arg(entry.isEmpty() ? "" : ", ")
                   .arg(QString::fromStdString(r.spec.name))
                   .arg(r.spec.boolean ? QString(r.current != 0 ? "true" : "false")
                                       : ConfigNumber(r.current));
    UpdateParamSave(f);
    param_config_->setText(QString("{\"plugins\": {\"%1\": {%2}}}%3")
                               .arg(QString::fromStdString(map), entry,
                                    f.map_params_pending ? tr("  (precomputing…)") : QString()));
    // Each refusal once, by the count since the start (frames may be skipped or shown again).
    if (f.map_param_error_count > param_errors_seen_) {
      const auto fresh = std::min<std::uint64_t>(f.map_param_error_count - param_errors_seen_,
                                                 f.map_param_errors.size());
      for (std::size_t i = f.map_param_errors.size() - fresh; i < f.map_param_errors.size(); ++i)
        SetResult(false,
                  tr("parameter refused: %1").arg(QString::fromStdString(f.map_param_errors[i])));
      for (ParamRow& r : param_rows_) r.held_until_ms = 0;  // back to the values in use
    }
    param_errors_seen_ = f.map_param_error_count;
    // A paused runner makes no frame by itself: ask for one until the change is in use.
    if (f.map_params_pending && !param_poll_) {
      param_poll_ = true;
      QTimer::singleShot(50, this, [this] {
        param_poll_ = false;
        controller_.Post([](Source&) {});
      });
    }
  }

  void RebuildParamRows(const std::string& map, const Frame::MapParams* shown) {
    for (const ParamRow& r : param_rows_) r.Destroy();
    param_rows_.clear();
    param_map_ = map;
    param_names_.clear();
    if (!shown) return;
    int line = 0;
    for (const Frame::MapParameter& p : shown->parameters) {
      ParamRow r;
      r.spec = p;
      r.current = p.value;
      param_names_.push_back(p.name);
      r.name = new QLabel(QString::fromStdString(p.name), params_box_);
      r.name->setToolTip(QString::fromStdString(
          p.description + (p.unit.empty() || p.unit == "1" ? "" : " (" + p.unit + ")")));
      r.slider = new QSlider(Qt::Horizontal, params_box_);
      r.slider->setObjectName(QString::fromStdString("heat-param-" + map + "-" + p.name));
      r.slider->setRange(r.Low(), r.High());
      r.slider->setEnabled(r.Movable());  // a range of one value has nothing to move
      r.value = new QLabel(params_box_);
      r.value->setObjectName(QString::fromStdString("heat-param-value-" + map + "-" + p.name));
      r.value->setMinimumWidth(r.value->fontMetrics().horizontalAdvance("0.0000") + 4);
      r.value->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
      r.Place(param_grid_, line);
      const std::size_t index = param_rows_.size();
      connect(r.slider, &QSlider::valueChanged, this,
              [this, index](int v) { ParamEdited(index, v); });
      param_rows_.push_back(r);
      ++line;
    }
  }

  // A parameter trackbar moved: the map's values as the trackbars show them go to the engine,
  // which precomputes them off the tick's thread.
  void ParamEdited(std::size_t index, int v) {
    if (index >= param_rows_.size()) return;
    ParamRow& r = param_rows_[index];
    if (!clock_.isValid()) clock_.start();
    r.held_until_ms = clock_.elapsed() + kHoldMs;
    r.current = r.ValueOf(v);
    r.value->setText(ParamText(r.spec, r.current));
    // The others as they are, not as their trackbars round them.
    std::vector<double> values;
    for (const ParamRow& row : param_rows_) values.push_back(row.current);
    controller_.Post([mail = mail_, map = param_map_, values](Source& s) {
      try {
        Strategy* strategy = s.strategy();
        if (!strategy) throw Error("this source has no strategy to tune");
        HeatMapEngine& engine = strategy->heat_maps();
        const int i = engine.IndexOf(map);
        if (i < 0) throw Error("the strategy has no base map '" + map + "'");
        sdk::Params params = engine.params(i);
        if (params.size() != values.size())
          throw Error("base map '" + map + "' has other parameters now");
        for (std::size_t k = 0; k < values.size(); ++k) params.Set(k, values[k]);
        engine.SetParamsInBackground(i, std::move(params));
      } catch (const std::exception& e) {
        mail->Add({false, false, std::string("parameter refused: ") + e.what()});
        throw;  // the runner shows it in the status bar
      }
    });
  }

  // The Save parameters button: where it writes (worked out once per config, as it reads the
  // disk), and a save asked for during a precomputation posted once that has ended, so that it
  // saves the values in use.
  void UpdateParamSave(const Frame& f) {
    if (params_config_file_ != f.strategy_config_file) {
      params_config_file_ = f.strategy_config_file;
      QString tip;
      try {
        const std::string target = DefaultParamsSavePath(f.strategy_config_file);
        tip = tr("Writes this map's values in use into %1 (a file there before is kept as %1.bak)")
                  .arg(QString::fromStdString(target));
        param_save_->setEnabled(true);
      } catch (const std::exception& e) {  // no user folder
        tip = QString::fromStdString(std::string("cannot save: ") + e.what());
        param_save_->setEnabled(false);
      }
      param_save_->setToolTip(tip);
    }
    if (param_save_wanted_ && !f.map_params_pending) {
      param_save_wanted_ = false;
      SaveParams();
    }
  }

  // "Save parameters": the worker collects the chosen map's values in use (a change that has
  // finished is swapped in first); WriteParams writes them.
  void SaveParams() {
    controller_.Post([mail = mail_, map = param_map_](Source& s) {
      try {
        Strategy* strategy = s.strategy();
        if (!strategy) throw Error("this source has no strategy to tune");
        HeatMapEngine& engine = strategy->heat_maps();
        engine.SwapInParams();
        if (engine.params_pending()) {  // an edit posted just before the click: after it
          mail->SaveParamsAgain();
          return;
        }
        const int i = engine.IndexOf(map);
        if (i < 0) throw Error("the strategy has no base map '" + map + "'");
        const sdk::Params& params = engine.params(i);
        Mailbox::ParamsToSave p{map, strategy->config().file, {}};
        for (std::size_t k = 0; k < params.size(); ++k) {
          const sdk::ParamDecl& d = params.decls()[k];
          p.values.push_back({d.name, params.values()[k],
                              d.type == sdk::ParamType::kBoolean   ? SavedParam::Kind::kBoolean
                              : d.type == sdk::ParamType::kInteger ? SavedParam::Kind::kInteger
                                                                   : SavedParam::Kind::kNumber});
        }
        mail->Add(std::move(p));
      } catch (const std::exception& e) {
        mail->Add({false, false, std::string("saving the parameters failed: ") + e.what()});
      }
    });
  }

  // Writes what SaveParams collected, on this thread.
  void WriteParams() {
    bool again = false;
    const std::vector<Mailbox::ParamsToSave> todo = mail_->TakeParams(&again);
    if (again) param_save_wanted_ = true;  // UpdateParams posts it once nothing is pending
    for (const Mailbox::ParamsToSave& p : todo) {
      try {
        const ParamsSaveResult r =
            SaveMapParams(DefaultParamsSavePath(p.config_file), p.map, p.values);
        std::string text = "saved the parameters of " + p.map + " to " + r.path;
        if (!r.backup.empty()) text += " (the old file kept as " + r.backup + ")";
        if (r.path != p.config_file) text += "; to play them: --config " + r.path;
        SetResult(true, QString::fromStdString(text));
      } catch (const std::exception& e) {
        SetResult(false,
                  QString::fromStdString(std::string("saving the parameters failed: ") + e.what()));
      }
    }
  }

  // Shows what the worker's actions said; true when a save succeeded among them.
  bool TakeNotes() {
    bool saved = false;
    for (const Mailbox::Note& n : mail_->Take()) {
      if (n.save) {
        saves_pending_ = std::max(0, saves_pending_ - 1);
        saved = saved || n.ok;
        controller_.Say(QString::fromStdString(n.text));
      }
      if (!n.ok)  // a refused edit: the trackbars show the tree's values again at once
        for (Row& r : rows_) r.held_until_ms = 0;
      SetResult(n.ok, QString::fromStdString(n.text));
    }
    return saved;
  }

  // Results of this frame are shown together (a refusal and what followed from it).
  void SetResult(bool ok, const QString& text) {
    if (result_serial_ != shown_serial_) {
      result_serial_ = shown_serial_;
      result_ok_ = true;
      result_->clear();
    }
    result_ok_ = result_ok_ && ok;
    result_->setText(result_->text().isEmpty() ? text : result_->text() + "\n" + text);
    result_->setStyleSheet(result_ok_ ? "color: #007000;" : "color: #c00000;");
  }

  void UpdateHover() {
    const Frame* f = frame_.get();
    if (!has_mouse_ || !f || !f->has_map) {
      hover_->setText(has_mouse_ ? tr("no map here") : tr("point at the map for its value"));
      return;
    }
    const sdk::Vec2 p = field_->ToField(mouse_);
    const sdk::GridSpec& g = f->map.grid;
    const int c = static_cast<int>(std::floor((p.x - g.origin_x) / g.cell_m));
    const int r = static_cast<int>(std::floor((p.y - g.origin_y) / g.cell_m));
    if (c < 0 || r < 0 || c >= g.cols || r >= g.rows ||
        f->map.values.size() != static_cast<std::size_t>(g.rows) * g.cols) {
      hover_->setText(tr("x %1 m, y %2 m: off the grid").arg(p.x, 0, 'f', 2).arg(p.y, 0, 'f', 2));
      return;
    }
    const float v = f->map.values[static_cast<std::size_t>(r) * g.cols + c];
    hover_->setText(tr("x %1 m, y %2 m: %3")
                        .arg(p.x, 0, 'f', 2)
                        .arg(p.y, 0, 'f', 2)
                        .arg(static_cast<double>(v), 0, 'f', 3));
  }

  std::shared_ptr<Mailbox> mail_;
  std::shared_ptr<const Frame> frame_;
  FieldWidget* field_ = nullptr;
  QPushButton* save_as_ = nullptr;
  QString save_path_;
  QLabel* notice_ = nullptr;
  QLabel* hover_ = nullptr;
  QCheckBox* other_ = nullptr;
  QComboBox* states_ = nullptr;
  QGroupBox* weights_box_ = nullptr;
  QGridLayout* grid_ = nullptr;
  QPushButton* save_ = nullptr;
  QLabel* modified_ = nullptr;
  QLabel* result_ = nullptr;
  QLabel* file_ = nullptr;
  std::vector<Row> rows_;
  QGroupBox* params_box_ = nullptr;
  QComboBox* param_maps_ = nullptr;
  QGridLayout* param_grid_ = nullptr;
  QLabel* param_config_ = nullptr;
  QPushButton* param_save_ = nullptr;
  bool param_save_wanted_ = false;  // clicked; saved once no change is being precomputed
  std::optional<std::string> params_config_file_;  // the config UpdateParamSave last saw
  std::vector<ParamRow> param_rows_;
  std::vector<std::string> param_maps_shown_, param_names_;
  std::string param_map_;
  std::uint64_t param_errors_seen_ = 0;
  bool param_poll_ = false;
  std::vector<std::string> states_shown_, maps_shown_;
  std::string shown_state_;
  QElapsedTimer clock_;
  QPointF mouse_;
  bool has_mouse_ = false;
  bool last_dirty_ = false;
  int saves_pending_ = 0;
  std::uint64_t shown_serial_ = 0, result_serial_ = 0;
  bool result_ok_ = true;
};

}  // namespace

Tab* MakeHeatMapTab(Controller& controller) {
  return new HeatMapTab(controller);
}

}  // namespace pbs::gui
