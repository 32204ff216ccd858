// One decision tree drawn for the Strategy tab (seed 8.1.2, Figure 64): a box per node (the
// condition and its non-default parameters, a cases node's conditions in order, a leaf's name
// and skills), the branch labels on the edges, and the decision's active path in pink. The
// layout (tree_layout.h) is made once per loaded tree (a reload has a new serial) and scaled to
// fit the widget; put it in a QScrollArea (widgetResizable) to scroll below the smallest scale.
// Hovering a box shows everything about it (parameters, weights, description).
//
// Not for editing trees (the Heat Maps tab tunes weights), nor for deciding what is active:
// the tab gives the node indices from the decision record.
#pragma once

#include <QColor>
#include <QRectF>
#include <QSizeF>
#include <QString>
#include <QWidget>
#include <cstdint>
#include <memory>
#include <vector>

#include "pbs/gui/tree_layout.h"

namespace pbs::gui {

class TreeView : public QWidget {
 public:
  /// The fill of a node on the active path (the edges use it too).
  static QColor ActiveFill() { return QColor(255, 105, 180); }
  /// Below this scale the view stops shrinking and scrolls. It never grows beyond its natural
  /// size, so the two trees of the tab keep the window's text size when there is room.
  static constexpr double kMinScale = 0.55;
  static constexpr double kMaxScale = 1.0;

  explicit TreeView(QWidget* parent = nullptr);

  void SetOrientation(TreeOrientation orientation);
  TreeOrientation orientation() const { return orientation_; }
  /// Shows `tree`; lays it out again only when it is another tree (another serial) than the one
  /// shown. Null draws the no-tree message instead (why there is no tree: not loaded yet, or a
  /// source without a strategy). The active path is cleared on a new tree.
  void SetTree(std::shared_ptr<const Tree> tree);
  const std::shared_ptr<const Tree>& tree() const { return tree_; }
  /// What to say while there is no tree to draw.
  void SetNoTreeMessage(const QString& text);
  /// The nodes drawn pink (indices into Tree::nodes(), root first); repaints only on a change.
  void SetActive(std::vector<int> nodes);
  const std::vector<int>& active_nodes() const { return active_nodes_; }

  /// Where node `index`'s box is drawn now, in widget coordinates (empty without a tree).
  QRectF NodeRect(int index) const;
  /// Where the label of the branch into node `index` is drawn now.
  QRectF LabelRect(int index) const;
  /// The node whose box is at `pos` (widget coordinates), or -1.
  int NodeAt(const QPointF& pos) const;
  const NodeCaption& caption(int index) const {
    return captions_.at(static_cast<std::size_t>(index));
  }
  /// How many times a tree was laid out (once per tree shown).
  int layouts() const { return layouts_; }
  /// The scale the layout is drawn at for the current size.
  double scale() const;
  /// The layout's size at scale 1 (empty without a tree).
  QSizeF layout_size() const { return {layout_.width, layout_.height}; }

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;
  bool event(QEvent* event) override;
  void changeEvent(QEvent* event) override;

 private:
  void Relayout();
  QRectF ToWidget(const LayoutRect& r) const;
  QPointF Offset() const;

  TreeOrientation orientation_ = TreeOrientation::kTopDown;
  std::shared_ptr<const Tree> tree_;
  QString no_tree_message_;
  std::vector<NodeCaption> captions_;
  TreeLayout layout_;
  std::vector<int> active_nodes_;
  std::vector<char> active_;  // by node index
  int layouts_ = 0;
};

}  // namespace pbs::gui
