// F7, the Vision tab (seed 8.1.5, Figure 67): what every robot's cameras see, streamed over the
// vision service (gRPC, docs/vision.md). Five selectors, one per robot, choose a camera and its
// overlays (the omni camera with or without the detections, its white lines, the front camera's
// colour or depth image); all five streams show side by side with their frame rate and latency,
// and a click on one fills the tab with it. A stream that fails says why and reconnects about
// once a second. Each stream runs on a thread of its own while the tab is visible: hidden, it
// asks for nothing, so the robots (or the simulator) render nothing.
//
// Where the robots serve comes from the frames (Frame::vision): the embedded match's cameras on
// a free loopback port, a station's from the network config's vision_port. Without gRPC at build
// time the tab only says so. Not for decoding rules or the wire (pbs::vision).
#pragma once

#include <QImage>
#include <QString>
#include <QStringList>
#include <memory>

#include "pbs/gui/main_window.h"

namespace pbs::gui {

class VisionTab : public Tab {
  Q_OBJECT
 public:
  explicit VisionTab(Controller& controller, QWidget* parent = nullptr);
  ~VisionTab() override;

  void ShowFrame(const std::shared_ptr<const Frame>& frame) override;
  void WaitForContent(int timeout_ms) override;

  /// What one robot's view shows now.
  struct View {
    QString endpoint;  ///< "HOST:PORT", "" when the robot has none
    QString camera;    ///< what is streamed ("" off, or not chosen yet)
    QStringList overlays;
    QStringList cameras;  ///< what the robot listed
    bool streaming = false;
    bool failed = false;
    QString status;    ///< the line under the picture: rate and latency, or why it failed
    QString error;     ///< the failure's reason ("" when streaming)
    int attempts = 0;  ///< failures in a row
    std::uint64_t frames = 0;
    double fps = 0, latency_ms = 0;
    QImage image;  ///< the newest picture, as shown (depth in false colour)
  };
  View view(int robot_id) const;
  /// What robot `robot_id` streams: `camera` with `overlays`; "" turns it off.
  void Choose(int robot_id, const QString& camera, const QStringList& overlays = {});
  /// The frame rate every stream asks for.
  void SetRate(double hz);
  double rate() const;
  /// The robot whose view fills the tab (0: all five side by side).
  int filled() const;
  void SetFilled(int robot_id);
  /// The tab's message line (where the cameras are, or why there are none).
  QString note() const;
  /// Polls the streams now (the tab's timer does it while visible).
  void Poll();

 protected:
  void showEvent(QShowEvent* event) override;
  void hideEvent(QHideEvent* event) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pbs::gui
