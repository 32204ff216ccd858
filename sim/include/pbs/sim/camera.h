// The simulated robots' cameras (seed 4.8, 8.1.5): for each robot of one team, an
// omnidirectional (catadioptric) camera rendered from the world around it, its white-line
// segmentation, and a front depth camera (colour and depth), ray-cast against the ball, the
// robots, the goals and the floor. The robot's own detections (its perception's last frame) can
// be drawn over the pictures. SimCameras serves them as a vision::CameraProvider, so the vision
// server (pbs/vision/server.h) streams them like a real robot's.
//
// Threads: the simulation publishes each moment into a CameraFeed (a copy of the state, a few
// microseconds; only done by whoever set up cameras), and rendering happens on the caller of
// Capture() (the vision server's stream threads), only for the streams a client asked for.
// Nothing here runs on the simulation's thread but Publish().
//
// Not for what the robots report (perception.h) nor for encoding or the wire (pbs::vision).
//
// @code
//   pbs::sim::CameraFeed feed;
//   options.cameras = &feed;                     // MatchOptions or SimSessionOptions
//   pbs::sim::SimCameras cameras(feed);          // a vision::CameraProvider
//   pbs::vision::Server server(cameras, {{"127.0.0.1:0"}});
// @endcode
#pragma once

#include <array>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "pbs/sim/perception.h"
#include "pbs/sim/sim_world.h"
#include "pbs/vision/camera.h"

namespace pbs::sim {

/// The omnidirectional camera: a camera looking up into a mirror on top of the robot. The
/// picture is square; forward is up and the robot's left is left, as seen from above. A ray at
/// angle theta from straight down lands at radius R (theta / rim)^profile from the picture's
/// centre: the mirror's profile gives the far floor more of the picture than a plain fisheye
/// would (with the defaults: 1 m at a quarter of the radius, 4 m at two thirds, the horizon at
/// 0.88). The centre shows the camera itself (the blind centre), the ground within about
/// 0.65 m of the robot's centre.
struct OmniCameraConfig {
  int size_px = 480;
  double mirror_height_m = 0.7;  ///< the mirror's viewpoint above the floor
  double rim_angle_deg = 95;     ///< from straight down to the mirror's rim (above the horizon)
  double profile = 2.5;          ///< the exponent above, >= 1
  double blind_radius = 0.14;    ///< the blind centre's radius, a fraction of the picture's
};

/// The front depth camera (a Kinect, seed 4.8.2): a pinhole camera ahead of the robot's centre,
/// pitched down, with a colour image and a depth image of the same pixels.
struct DepthCameraConfig {
  int width_px = 320, height_px = 240;
  double forward_m = 0.2;  ///< ahead of the robot's centre
  double height_m = 0.55;
  double pitch_deg = 15;  ///< down
  double horizontal_fov_deg = 58, vertical_fov_deg = 45;
  double min_depth_m = 0.4, max_depth_m = 8;  ///< outside: no reading (0)
  double depth_unit_m = 0.001;                ///< a depth pixel counts millimetres
  double depth_noise_per_m2 = 0.002;          ///< sigma = this x depth^2 (structured light)
};

struct CameraConfig {
  OmniCameraConfig omni;
  DepthCameraConfig front;
  double max_rate_hz = 30;
  bool noise = true;         ///< false: no pixel noise and exact line points (tests)
  double pixel_noise = 5;    ///< standard deviation, 8-bit levels
  double line_range_m = 6;   ///< white-line points farther than this are not reported
  int line_scan_rays = 120;  ///< radial scans of the omni picture for line points
  double line_miss_probability = 0.1;
};

/// The camera names SimCameras serves.
inline constexpr const char* kOmniCamera = "omni";
inline constexpr const char* kLinesCamera = "lines";
inline constexpr const char* kFrontRgbCamera = "front_rgb";
inline constexpr const char* kFrontDepthCamera = "front_depth";
/// The overlays: the robot's detections of ball and robots; its white-line points.
inline constexpr const char* kDetectionsOverlay = "detections";
inline constexpr const char* kLinesOverlay = "lines";

/// One moment of the world as the cameras see it.
struct CameraMoment {
  std::uint64_t serial = 0;  ///< 1, 2, 3, ... per feed
  double wall_unix_s = 0;    ///< when it was published (the capture time of its pictures)
  std::shared_ptr<const SimConfig> world;
  int team = 0;
  SimState state;
  /// What each of the team's robots' perception made of its last frame (robot id - 1).
  std::array<Detection, kRobotsPerTeam> seen{};
};

/// The moments, from the simulation's thread to the renderers. Thread-safe.
class CameraFeed {
 public:
  /// The cameras belong to `team`'s robots (0: ours).
  explicit CameraFeed(int team = 0) : team_(team) {}
  /// Call on the simulation's thread after it stepped: copies the state and the team's
  /// perception (a few microseconds) and wakes the renderers waiting for it.
  void Publish(const SimWorld& world, const Perception& perception);
  /// The newest moment (null before the first).
  std::shared_ptr<const CameraMoment> Latest() const;
  /// The newest moment if its serial is above `serial`, else waits up to `timeout_s` for one
  /// (null when none came).
  std::shared_ptr<const CameraMoment> WaitNewer(std::uint64_t serial, double timeout_s) const;
  int team() const { return team_; }

 private:
  int team_;
  mutable std::mutex mu_;
  mutable std::condition_variable published_;
  std::shared_ptr<const CameraMoment> latest_;
  std::shared_ptr<const SimConfig> world_;
  std::uint64_t serial_ = 0;
};

/// Renders one camera of one robot from one moment. Pure and thread-safe: the same moment,
/// robot and camera give the same pixels.
class CameraRenderer {
 public:
  CameraRenderer(const SimConfig& world, const CameraConfig& config);
  ~CameraRenderer();
  CameraRenderer(const CameraRenderer&) = delete;
  CameraRenderer& operator=(const CameraRenderer&) = delete;

  /// What each camera is (the same for every robot).
  static std::vector<vision::CameraInfo> Cameras(const CameraConfig& config);
  /// Renders `request.camera` of robot `request.robot_id` (1..5 of the moment's team) with
  /// `request.overlays` (checked by vision::CheckRequest; an unknown name throws pbs::Error).
  void Render(const CameraMoment& moment, const vision::CaptureRequest& request,
              vision::Capture& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The cameras of the feed's team's five robots, served from the feed's newest moment and
/// rendered on the caller's thread.
class SimCameras final : public vision::CameraProvider {
 public:
  explicit SimCameras(CameraFeed& feed, const CameraConfig& config = {});
  ~SimCameras() override;

  std::vector<int> Robots() const override;
  std::vector<vision::CameraInfo> Cameras(int robot_id) const override;
  bool Capture(const vision::CaptureRequest& request, std::uint64_t after, double timeout_s,
               vision::Capture& out) override;

  /// How many pictures of `camera` were rendered so far (thread-safe).
  std::uint64_t captures(const std::string& camera) const;

 private:
  CameraFeed& feed_;
  CameraConfig config_;
  std::vector<vision::CameraInfo> cameras_;
  std::once_flag made_;
  std::unique_ptr<CameraRenderer> renderer_;
  std::array<std::atomic<std::uint64_t>, 4> captures_{};
};

}  // namespace pbs::sim
