#include "pbs/gui/tree_view.h"

#include <QEvent>
#include <QFontMetricsF>
#include <QHelpEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolTip>
#include <algorithm>
#include <cmath>

#include "pbs/core/trees.h"

namespace pbs::gui {
namespace {

constexpr double kPadX = 7, kPadY = 4;  // inside a box, around its text
const QColor kBoxFill(246, 247, 250);
const QColor kLeafFill(228, 238, 252);
const QColor kBorder(96, 104, 120);
const QColor kActiveBorder(190, 0, 100);
const QColor kEdge(150, 156, 168);
const QColor kText(25, 28, 34);
const QColor kLabelText(40, 60, 110);

QFont TitleFont(const QFont& base) {
  QFont f = base;
  f.setBold(true);
  return f;
}

QFont LabelFont(const QFont& base) {
  QFont f = base;
  f.setItalic(true);
  return f;
}

QString Q(const std::string& s) {
  return QString::fromStdString(s);
}

}  // namespace

TreeView::TreeView(QWidget* parent) : QWidget(parent) {
  setAttribute(Qt::WA_OpaquePaintEvent);
}

void TreeView::SetOrientation(TreeOrientation orientation) {
  if (orientation == orientation_) return;
  orientation_ = orientation;
  Relayout();
}

void TreeView::SetTree(std::shared_ptr<const Tree> tree) {
  if (tree == tree_) return;
  if (tree && tree_ && tree->serial() == tree_->serial()) {
    tree_ = std::move(tree);
    return;
  }
  tree_ = std::move(tree);
  active_nodes_.clear();
  Relayout();
}

void TreeView::SetNoTreeMessage(const QString& text) {
  no_tree_message_ = text;
  if (!tree_) update();
}

void TreeView::SetActive(std::vector<int> nodes) {
  if (!tree_) nodes.clear();
  const int n = tree_ ? static_cast<int>(tree_->nodes().size()) : 0;
  nodes.erase(std::remove_if(nodes.begin(), nodes.end(), [n](int i) { return i < 0 || i >= n; }),
              nodes.end());
  if (nodes == active_nodes_) return;
  active_nodes_ = std::move(nodes);
  active_.assign(static_cast<std::size_t>(n), 0);
  for (const int i : active_nodes_) active_[static_cast<std::size_t>(i)] = 1;
  update();
}

void TreeView::changeEvent(QEvent* event) {
  if (event->type() == QEvent::FontChange) Relayout();
  QWidget::changeEvent(event);
}

void TreeView::Relayout() {
  captions_.clear();
  layout_ = TreeLayout{};
  active_.assign(tree_ ? tree_->nodes().size() : 0, 0);
  for (const int i : active_nodes_) active_[static_cast<std::size_t>(i)] = 1;
  if (tree_ && !tree_->nodes().empty()) {
    const QFontMetricsF title(TitleFont(font())), body(font()), label(LabelFont(font()));
    std::vector<LayoutNodeInput> in(tree_->nodes().size());
    for (std::size_t i = 0; i < in.size(); ++i) {
      const TreeNode& node = tree_->nodes()[i];
      captions_.push_back(CaptionOf(*tree_, static_cast<int>(i)));
      const NodeCaption& c = captions_.back();
      double w = title.horizontalAdvance(Q(c.title));
      for (const std::string& line : c.lines) w = std::max(w, body.horizontalAdvance(Q(line)));
      in[i].children = node.children;
      in[i].box_width = std::ceil(w + 2 * kPadX);
      in[i].box_height = std::ceil(title.height() +
                                   body.height() * static_cast<double>(c.lines.size()) + 2 * kPadY);
      if (!node.label.empty()) {
        in[i].label_width = std::ceil(label.horizontalAdvance(Q(node.label)) + 6);
        in[i].label_height = std::ceil(label.height());
      }
    }
    LayoutOptions options;
    options.orientation = orientation_;
    options.layer_gap = orientation_ == TreeOrientation::kTopDown ? 16 : 18;
    options.sibling_gap = orientation_ == TreeOrientation::kTopDown ? 10 : 6;
    layout_ = LayOutTree(in, options);
    ++layouts_;
  }
  updateGeometry();
  update();
}

double TreeView::scale() const {
  if (layout_.width <= 0 || layout_.height <= 0) return 1;
  const double fit = std::min(width() / layout_.width, height() / layout_.height);
  return std::clamp(fit, kMinScale, kMaxScale);
}

QPointF TreeView::Offset() const {
  const double s = scale();
  // Centred across, from the top: the eye starts at the root.
  return {std::max(0.0, (width() - layout_.width * s) / 2),
          std::max(0.0, (height() - layout_.height * s) / 2)};
}

QRectF TreeView::ToWidget(const LayoutRect& r) const {
  const double s = scale();
  const QPointF o = Offset();
  return {o.x() + r.x * s, o.y() + r.y * s, r.width * s, r.height * s};
}

QRectF TreeView::NodeRect(int index) const {
  if (index < 0 || static_cast<std::size_t>(index) >= layout_.nodes.size()) return {};
  return ToWidget(layout_.nodes[static_cast<std::size_t>(index)].box);
}

QRectF TreeView::LabelRect(int index) const {
  if (index < 0 || static_cast<std::size_t>(index) >= layout_.nodes.size()) return {};
  return ToWidget(layout_.nodes[static_cast<std::size_t>(index)].label);
}

int TreeView::NodeAt(const QPointF& pos) const {
  for (std::size_t i = 0; i < layout_.nodes.size(); ++i)
    if (NodeRect(static_cast<int>(i)).contains(pos)) return static_cast<int>(i);
  return -1;
}

QSize TreeView::sizeHint() const {
  return QSize(static_cast<int>(std::ceil(layout_.width)),
               static_cast<int>(std::ceil(layout_.height)));
}

QSize TreeView::minimumSizeHint() const {
  return QSize(static_cast<int>(std::ceil(layout_.width * kMinScale)),
               static_cast<int>(std::ceil(layout_.height * kMinScale)));
}

bool TreeView::event(QEvent* event) {
  if (event->type() == QEvent::ToolTip) {
    auto* help = static_cast<QHelpEvent*>(event);
    const int node = NodeAt(help->pos());
    if (node >= 0)
      QToolTip::showText(help->globalPos(), Q(captions_[static_cast<std::size_t>(node)].tooltip),
                         this);
    else
      QToolTip::hideText();
    return true;
  }
  return QWidget::event(event);
}

void TreeView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().base());
  p.setRenderHint(QPainter::Antialiasing);
  if (!tree_ || layout_.nodes.empty()) {
    p.setPen(palette().color(QPalette::Disabled, QPalette::Text));
    p.drawText(rect(), Qt::AlignCenter, no_tree_message_);
    return;
  }
  const double s = scale();
  p.translate(Offset());
  p.scale(s, s);
  auto active = [this](std::size_t i) { return i < active_.size() && active_[i]; };
  auto pt = [](const LayoutPoint& q) { return QPointF(q.x, q.y); };

  // Edges: the inactive ones first so the pink path lies on top.
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t i = 1; i < layout_.nodes.size(); ++i) {
      const bool on = active(i);
      if (on != (pass == 1)) continue;
      const LayoutNode& n = layout_.nodes[i];
      p.setPen(QPen(on ? ActiveFill() : kEdge, on ? 3.5 : 1.3));
      QPainterPath path(pt(n.edge_from));
      path.lineTo(pt(n.edge_bend));
      path.lineTo(pt(n.edge_to));
      p.drawPath(path);
    }

  // Branch labels, on a patch of the background so the edge passes under them.
  const QFont title = TitleFont(font()), label = LabelFont(font());
  p.setFont(label);
  for (std::size_t i = 1; i < layout_.nodes.size(); ++i) {
    const LayoutNode& n = layout_.nodes[i];
    const QRectF r(n.label.x, n.label.y, n.label.width, n.label.height);
    p.fillRect(r, palette().base());
    QFont f = label;
    f.setBold(active(i));
    p.setFont(f);
    p.setPen(active(i) ? kActiveBorder : kLabelText);
    p.drawText(r, Qt::AlignCenter, Q(tree_->nodes()[i].label));
  }

  // Boxes.
  const QFontMetricsF tm(title), bm(font());
  for (std::size_t i = 0; i < layout_.nodes.size(); ++i) {
    const LayoutNode& n = layout_.nodes[i];
    const QRectF r(n.box.x, n.box.y, n.box.width, n.box.height);
    const bool leaf = tree_->nodes()[i].type == TreeNode::Type::kLeaf;
    p.setPen(QPen(active(i) ? kActiveBorder : kBorder, active(i) ? 2 : 1));
    p.setBrush(active(i) ? ActiveFill() : (leaf ? kLeafFill : kBoxFill));
    p.drawRoundedRect(r.adjusted(0.5, 0.5, -0.5, -0.5), 4, 4);
    const NodeCaption& c = captions_[i];
    p.setPen(kText);
    p.setFont(title);
    double y = r.y() + kPadY;
    p.drawText(QRectF(r.x(), y, r.width(), tm.height()), Qt::AlignCenter, Q(c.title));
    y += tm.height();
    p.setFont(font());
    for (const std::string& line : c.lines) {
      p.drawText(QRectF(r.x(), y, r.width(), bm.height()), Qt::AlignCenter, Q(line));
      y += bm.height();
    }
  }
}

}  // namespace pbs::gui
