#include "pbs/gui/field_widget.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

#include "pbs/core/map_export.h"
#include "pbs/core/skill_registry.h"
#include "pbs/gui/json_view.h"

namespace pbs::gui {
namespace {

const QColor kGrass(34, 110, 52);
const QColor kOurs(40, 110, 230);
const QColor kTheirs(215, 45, 45);
const QColor kBall(255, 140, 0);
const QColor kMarker[2] = {QColor(255, 105, 180), QColor(140, 90, 40)};

void Arrow(QPainter& p, QPointF a, QPointF b, const QColor& c, double width) {
  p.setPen(QPen(c, width, Qt::SolidLine, Qt::RoundCap));
  p.drawLine(a, b);
  const QPointF d = b - a;
  const double len = std::hypot(d.x(), d.y());
  if (len < 1) return;
  const QPointF u = d / len, n(-u.y(), u.x());
  const double h = std::max(6.0, width * 3);
  QPolygonF head;
  head << b << b - u * h + n * h * 0.5 << b - u * h - n * h * 0.5;
  p.setBrush(c);
  p.setPen(Qt::NoPen);
  p.drawPolygon(head);
}

QColor Rgb(std::uint32_t rgb) {
  return QColor(static_cast<int>((rgb >> 16) & 0xff), static_cast<int>((rgb >> 8) & 0xff),
                static_cast<int>(rgb & 0xff));
}

}  // namespace

void FieldWidget::DrawMark(QPainter& p, const sdk::SkillMark& m, const RobotView& r,
                           std::optional<sdk::Vec2> ball) const {
  const auto& a = r.args;
  if (m.when_arg >= 0 && (a[static_cast<std::size_t>(m.when_arg)] != 0) != m.when_set) return;
  auto at = [&](int where) -> std::optional<QPointF> {
    if (where == sdk::kMarkAtRobot) return ToWidget(r.position);
    if (where == sdk::kMarkAtBall) return ball ? std::optional(ToWidget(*ball)) : std::nullopt;
    const auto x = static_cast<std::size_t>(where);
    return ToWidget({a[x], a[x + 1]});
  };
  const std::optional<QPointF> from = at(m.from), to = at(m.to);
  if (!from || !to) return;
  const QColor colour = Rgb(m.rgb);
  switch (m.shape) {
    case sdk::SkillMark::Shape::kArrow:
      Arrow(p, *from, *to, colour, m.width_px);
      break;
    case sdk::SkillMark::Shape::kDottedLine:
      p.setPen(QPen(colour, m.width_px, Qt::DotLine));
      p.drawLine(*from, *to);
      break;
    case sdk::SkillMark::Shape::kCross:
      p.setPen(QPen(colour, m.width_px));
      p.drawLine(*from + QPointF(-9, -9), *from + QPointF(9, 9));
      p.drawLine(*from + QPointF(-9, 9), *from + QPointF(9, -9));
      break;
    case sdk::SkillMark::Shape::kRing: {
      const double radius = m.radius_m * Scale();
      p.setPen(QPen(colour, m.width_px));
      p.setBrush(Qt::NoBrush);
      p.drawEllipse(*from, radius, radius);
      break;
    }
  }
}

QColor HeatColor(float value) {
  const auto rgb = HeatColour(value);
  return QColor(rgb[0], rgb[1], rgb[2]);
}

FieldWidget::FieldWidget(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  setMouseTracking(false);
}

void FieldWidget::SetFrame(std::shared_ptr<const Frame> frame) {
  frame_ = std::move(frame);
  if (frame_) {
    const sdk::Field& f = frame_->field;
    if (f.length_m != field_.length_m || f.width_m != field_.width_m ||
        f.border_m != field_.border_m)
      lines_ = QImage();  // another field: its lines are drawn again
    field_ = f;
  }
  if (show_heat_) RebuildHeatImage();
  update();
}

void FieldWidget::SetSelectedRobot(int id) {
  selected_ = id;
  update();
}

void FieldWidget::SetShowHeatMap(bool show) {
  show_heat_ = show;
  if (show) RebuildHeatImage();
  update();
}

void FieldWidget::SetMarkersEnabled(bool enabled) {
  markers_enabled_ = enabled;
  setCursor(enabled ? Qt::CrossCursor : Qt::ArrowCursor);
}

std::optional<sdk::Vec2> FieldWidget::marker(int index) const {
  return index == 0 || index == 1 ? markers_[index] : std::nullopt;
}

void FieldWidget::SetMarker(int index, std::optional<sdk::Vec2> where) {
  if (index != 0 && index != 1) return;
  markers_[index] = where;
  update();
}

int FieldWidget::heightForWidth(int w) const {
  const double aw = field_.length_m + 2 * field_.border_m;
  const double ah = field_.width_m + 2 * field_.border_m;
  return static_cast<int>(w * ah / aw);
}

double FieldWidget::Scale() const {
  const double aw = field_.length_m + 2 * field_.border_m;
  const double ah = field_.width_m + 2 * field_.border_m;
  return std::min(width() / aw, height() / ah);
}

QPointF FieldWidget::ToWidget(sdk::Vec2 p) const {
  const double s = Scale();
  return {width() / 2.0 + p.x * s, height() / 2.0 - p.y * s};
}

sdk::Vec2 FieldWidget::ToField(QPointF p) const {
  const double s = Scale();
  return {(p.x() - width() / 2.0) / s, (height() / 2.0 - p.y()) / s};
}

void FieldWidget::RebuildHeatImage() {
  if (!frame_ || !frame_->has_map) {
    heat_image_ = QImage();
    return;
  }
  if (frame_->serial == heat_serial_ && !heat_image_.isNull()) return;
  heat_serial_ = frame_->serial;
  const sdk::GridSpec& g = frame_->map.grid;
  if (g.rows <= 0 || g.cols <= 0 ||
      frame_->map.values.size() != static_cast<std::size_t>(g.rows) * g.cols) {
    heat_image_ = QImage();
    return;
  }
  heat_image_ = QImage(g.cols, g.rows, QImage::Format_RGB32);
  for (int r = 0; r < g.rows; ++r) {
    // Row 0 is y = origin_y (the bottom of the field as drawn): it goes to the last image line.
    auto* line = reinterpret_cast<QRgb*>(heat_image_.scanLine(g.rows - 1 - r));
    const float* v = frame_->map.values.data() + static_cast<std::size_t>(r) * g.cols;
    for (int c = 0; c < g.cols; ++c) line[c] = HeatColor(v[c]).rgb();
  }
}

void FieldWidget::DrawLines(QPainter& lp, const QColor& colour) const {
  const double s = Scale();
  const sdk::Field& f = field_;
  const double hl = f.half_length(), hw = f.half_width();
  QPen line(colour, std::max(1.0, f.line_width_m * s));
  lp.setPen(line);
  lp.setBrush(Qt::NoBrush);
  auto rect_m = [&](double x0, double y0, double x1, double y1) {
    return QRectF(ToWidget({x0, y1}), ToWidget({x1, y0}));
  };
  lp.drawRect(rect_m(-hl, -hw, hl, hw));
  lp.drawLine(ToWidget({0, -hw}), ToWidget({0, hw}));
  const double cr = f.centre_circle_radius_m * s;
  lp.drawEllipse(ToWidget({0, 0}), cr, cr);
  for (double side : {-1.0, 1.0}) {
    const double gx = side * hl;
    lp.drawRect(
        rect_m(std::min(gx, gx - side * f.penalty_area_length_m), -f.penalty_area_width_m / 2,
               std::max(gx, gx - side * f.penalty_area_length_m), f.penalty_area_width_m / 2));
    lp.drawRect(rect_m(std::min(gx, gx - side * f.goal_area_length_m), -f.goal_area_width_m / 2,
                       std::max(gx, gx - side * f.goal_area_length_m), f.goal_area_width_m / 2));
    lp.drawEllipse(ToWidget({gx - side * f.penalty_mark_distance_m, 0}), 2.5, 2.5);
    // The goal: ours (negative x) blue, theirs red.
    QPen goal(side < 0 ? kOurs : kTheirs, std::max(2.0, 0.08 * s));
    lp.setPen(goal);
    lp.drawRect(rect_m(std::min(gx, gx + side * f.goal_depth_m), -f.goal_width_m / 2,
                       std::max(gx, gx + side * f.goal_depth_m), f.goal_width_m / 2));
    lp.setPen(line);
  }
}

void FieldWidget::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().window());
  const double s = Scale();
  const sdk::Field& f = field_;
  const double hl = f.half_length(), hw = f.half_width();
  const QPointF arena_tl = ToWidget({-hl - f.border_m, hw + f.border_m});
  const QRectF arena(arena_tl,
                     QSizeF((f.length_m + 2 * f.border_m) * s, (f.width_m + 2 * f.border_m) * s));
  if (show_heat_ && !heat_image_.isNull()) {
    const sdk::GridSpec& g = frame_->map.grid;
    const QPointF tl = ToWidget({g.origin_x, g.origin_y + g.rows * g.cell_m});
    p.drawImage(QRectF(tl, QSizeF(g.cols * g.cell_m * s, g.rows * g.cell_m * s)), heat_image_);
  } else {
    p.fillRect(arena, kGrass);
  }

  // The lines (MSL geometry) are the same picture every frame: drawn once per size.
  const QColor line_colour(255, 255, 255, show_heat_ ? 150 : 230);
  if (lines_.size() != size() || lines_colour_ != line_colour) {
    lines_ = QImage(size(), QImage::Format_ARGB32_Premultiplied);
    lines_.fill(Qt::transparent);
    lines_colour_ = line_colour;
    QPainter lp(&lines_);
    lp.setRenderHint(QPainter::Antialiasing);
    DrawLines(lp, line_colour);
  }
  p.drawImage(0, 0, lines_);
  if (!frame_ || !frame_->decision.is_object()) return;
  const Json& d = frame_->decision;
  const DecisionView view(d);

  // The heat-map target of the selected robot.
  if (show_heat_ && frame_->has_map && frame_->map.has_target) {
    const QPointF t = ToWidget(frame_->map.target);
    p.setPen(QPen(Qt::white, 2));
    p.drawLine(t + QPointF(-8, -8), t + QPointF(8, 8));
    p.drawLine(t + QPointF(-8, 8), t + QPointF(8, -8));
    p.drawEllipse(t, 10, 10);
  }

  // All pass lines thin (alpha by probability), the best play thick, opponent influence dashed.
  for (const EdgeView& e : view.edges()) {
    if (e.to_goal) continue;
    const auto a = view.RobotPosition(e.from), b = view.RobotPosition(e.to);
    if (!a || !b) continue;
    p.setPen(QPen(QColor(255, 255, 255, static_cast<int>(25 + 90 * e.probability)), 1));
    p.drawLine(ToWidget(*a), ToWidget(*b));
  }
  const std::vector<sdk::Vec2> play = view.PlayPoints(f);
  for (std::size_t i = 0; i + 1 < play.size(); ++i) {
    p.setPen(QPen(QColor(255, 255, 255, 230), 3));
    p.drawLine(ToWidget(play[i]), ToWidget(play[i + 1]));
    for (const InfluenceView& inf : view.InfluencesOn(i)) {
      if (inf.opponent < 0 || inf.opponent >= static_cast<int>(view.opponents().size())) continue;
      const sdk::Vec2 o = view.opponents()[static_cast<std::size_t>(inf.opponent)];
      // To the nearest point of the pass line.
      const sdk::Vec2 ab = play[i + 1] - play[i];
      const double t = std::clamp((o - play[i]).Dot(ab) / std::max(1e-9, ab.Dot(ab)), 0.0, 1.0);
      p.setPen(QPen(QColor(255, 80, 80, 200), 1.5, Qt::DashLine));
      p.drawLine(ToWidget(o), ToWidget(play[i] + ab * t));
    }
  }

  // Skill drawings (8.2.4), as each skill's plugin declares them.
  if (frame_->skills)
    for (const RobotView& r : view.team())
      if (const LoadedSkill* skill = frame_->skills->ById(r.skill_id))
        for (const sdk::SkillMark& m : skill->decl.marks) DrawMark(p, m, r, view.ball());

  // Each robot's own ball detection at 50 % opacity.
  const double ball_r = std::max(3.0, 0.11 * s);
  for (const RobotReport& rep : frame_->reports) {
    if (!rep.ball.seen) continue;
    const sdk::Vec2 abs = rep.pose.position() + sdk::Rotate(rep.ball.relative, rep.pose.theta);
    QColor c = kBall;
    c.setAlphaF(0.5);
    p.setPen(Qt::NoPen);
    p.setBrush(c);
    p.drawEllipse(ToWidget(abs), ball_r, ball_r);
  }

  // Opponents: red circles.
  const double robot_r = std::max(6.0, 0.26 * s);
  for (const sdk::Vec2& o : view.opponents()) {
    p.setPen(QPen(Qt::black, 1));
    p.setBrush(kTheirs);
    p.drawEllipse(ToWidget(o), robot_r, robot_r);
  }
  // Ours: numbered blue hexagons with an orientation arrow.
  QFont font = p.font();
  font.setBold(true);
  font.setPixelSize(static_cast<int>(std::max(9.0, robot_r)));
  p.setFont(font);
  for (const RobotView& r : view.team()) {
    const QPointF c = ToWidget(r.position);
    QPolygonF hex;
    for (int k = 0; k < 6; ++k) {
      const double ang = -r.theta + k * M_PI / 3;
      hex << c + QPointF(std::cos(ang), std::sin(ang)) * robot_r;
    }
    p.setPen(QPen(r.id == selected_ ? QColor(255, 230, 0) : Qt::black, r.id == selected_ ? 3 : 1));
    p.setBrush(kOurs);
    p.drawPolygon(hex);
    const QPointF head = c + QPointF(std::cos(-r.theta), std::sin(-r.theta)) * robot_r * 1.8;
    Arrow(p, c, head, Qt::white, 2);
    p.setPen(Qt::white);
    p.drawText(QRectF(c - QPointF(robot_r, robot_r), QSizeF(2 * robot_r, 2 * robot_r)),
               Qt::AlignCenter, QString::number(r.id));
  }
  // The fused ball at 100 %.
  if (view.ball()) {
    p.setPen(QPen(Qt::black, 1));
    p.setBrush(kBall);
    p.drawEllipse(ToWidget(*view.ball()), ball_r, ball_r);
  }
  // Replay with re-run: where the re-run sends a robot that was sent elsewhere (an orange cross,
  // dashed from the recorded target).
  if (frame_->rerun_decision.is_object()) {
    const DecisionView fresh(frame_->rerun_decision);
    for (const RobotView& r : fresh.team()) {
      const RobotView* was = view.robot(r.id);
      if (!r.target || !was) continue;
      const sdk::Vec2 from = was->target ? *was->target : was->position;
      if (was->target && std::hypot(from.x - r.target->x, from.y - r.target->y) < 0.01) continue;
      const QPointF a = ToWidget(from), b = ToWidget(*r.target);
      p.setPen(QPen(QColor(255, 140, 0), 1.5, Qt::DashLine));
      p.drawLine(a, b);
      p.setPen(QPen(QColor(255, 140, 0), 2.5));
      p.drawLine(b + QPointF(-6, -6), b + QPointF(6, 6));
      p.drawLine(b + QPointF(-6, 6), b + QPointF(6, -6));
      p.drawText(b + QPointF(8, -8), QString::number(r.id));
    }
  }
  // Markers.
  for (int i = 0; i < 2; ++i) {
    if (!markers_[i]) continue;
    p.setPen(QPen(Qt::black, 1));
    p.setBrush(kMarker[i]);
    p.drawEllipse(ToWidget(*markers_[i]), 7, 7);
    p.setPen(Qt::white);
    p.drawText(ToWidget(*markers_[i]) + QPointF(9, -9), QString::number(i + 1));
  }
}

void FieldWidget::mousePressEvent(QMouseEvent* event) {
  if (!markers_enabled_) return QWidget::mousePressEvent(event);
  const int index = event->button() == Qt::RightButton ? 1 : 0;
  const sdk::Vec2 at = ToField(event->position());
  markers_[index] = at;
  update();
  emit markerPlaced(index, at.x, at.y);
}

}  // namespace pbs::gui
