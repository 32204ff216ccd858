// The field drawn to scale from the field geometry (seed 8.2.1), resizable: our robots as
// numbered blue hexagons with an orientation arrow, opponents as red circles, every robot's own
// ball detection at 50 % opacity and the fused ball at 100 %, the best play's pass lines and
// the opponents' influence on them (7.2), and each robot's skill drawn as 8.2.4 says (with the
// marks its skill plugin declares, sdk::SkillMark, from the frame's skills). Optional
// layers: the selected robot's heat map in place of the green (eq 8.1), and the Skills tab's
// two markers. Draws only what a Frame holds.
#pragma once

#include <QColor>
#include <QImage>
#include <QPointF>
#include <QWidget>
#include <memory>
#include <optional>

#include "pbs/gui/source.h"

class QPainter;

namespace pbs::gui {

struct RobotView;

class FieldWidget : public QWidget {
  Q_OBJECT
 public:
  explicit FieldWidget(QWidget* parent = nullptr);

  void SetFrame(std::shared_ptr<const Frame> frame);
  void SetSelectedRobot(int id);
  /// Draw the frame's heat map (eq 8.1, one pixel per cell, scaled) instead of the green.
  void SetShowHeatMap(bool show);
  /// The Skills tab's markers (pink first, brown second); clicks place them when enabled:
  /// left button the first, right button the second.
  void SetMarkersEnabled(bool enabled);
  std::optional<sdk::Vec2> marker(int index) const;
  void SetMarker(int index, std::optional<sdk::Vec2> where);

  /// Field metres <-> widget pixels (the field keeps its aspect ratio, centred).
  QPointF ToWidget(sdk::Vec2 p) const;
  sdk::Vec2 ToField(QPointF p) const;
  /// The heat-map image of the last frame (null when none): tests read its pixels.
  const QImage& heat_map_image() const { return heat_image_; }

  QSize sizeHint() const override { return {880, 580}; }
  QSize minimumSizeHint() const override { return {330, 220}; }
  bool hasHeightForWidth() const override { return true; }
  int heightForWidth(int w) const override;

 signals:
  void markerPlaced(int index, double x_m, double y_m);

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent* event) override;

 private:
  void RebuildHeatImage();
  void DrawLines(QPainter& painter, const QColor& colour) const;
  double Scale() const;
  /// One mark of a robot's skill, from its arguments (nothing for a point it cannot place).
  void DrawMark(QPainter& p, const sdk::SkillMark& mark, const RobotView& robot,
                std::optional<sdk::Vec2> ball) const;

  std::shared_ptr<const Frame> frame_;
  sdk::Field field_;
  int selected_ = 1;
  bool show_heat_ = false;
  bool markers_enabled_ = false;
  std::optional<sdk::Vec2> markers_[2];
  QImage heat_image_;
  QImage lines_;  // the field's lines at the widget's size (transparent elsewhere)
  QColor lines_colour_;
  std::uint64_t heat_serial_ = 0;
};

/// Eq 8.1 as a Qt colour: R = 128 + 127 v, G = 0, B = 127 - 127 v, v clipped to [-1, 1].
QColor HeatColor(float value);

}  // namespace pbs::gui
