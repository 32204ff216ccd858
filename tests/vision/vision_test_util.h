// What the vision suites share: a simulated world set up by hand, its cameras behind a real
// gRPC server on a free loopback port, a client on it, and pixel helpers.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "pbs/core/error.h"
#include "pbs/sim/camera.h"
#include "pbs/sim/perception.h"
#include "pbs/sim/sim_world.h"
#include "pbs/vision/client.h"
#include "pbs/vision/image_codec.h"
#include "pbs/vision/server.h"
#include "test_util.h"

namespace pbs::test {

constexpr double kPi = 3.14159265358979323846;

/// A world whose robots stand where the test puts them, with exact perception (no noise), its
/// team-0 cameras served on 127.0.0.1 at a free port.
struct CameraRig {
  explicit CameraRig(bool noise = false)
      : world(sim::SimConfig{}, 3), eyes(Exact(), world.config(), 3) {
    world.Reset(sim::KickoffPositions(world.config(), 0));
    // Everybody out of the way, along the side lines, unless a test places them.
    for (int t = 0; t < sim::kTeams; ++t)
      for (int id = 1; id <= sim::kRobotsPerTeam; ++id)
        world.PlaceRobot(t, id, {-9.0 + 4.0 * id, t == 0 ? 6.6 : -6.6, 0});
    world.PlaceBall({9, 5, 0});
    sim::CameraConfig cc;
    cc.noise = noise;
    cameras = std::make_unique<sim::SimCameras>(feed, cc);
    vision::ServerOptions so;
    so.listen = {"127.0.0.1:0"};
    server = std::make_unique<vision::Server>(*cameras, so);
    target = "127.0.0.1:" + std::to_string(server->ports()[0]);
    client = std::make_unique<vision::Client>(target);
  }
  static sim::PerceptionConfig Exact() {
    sim::PerceptionConfig p;
    p.noise = false;
    return p;
  }
  /// Every robot of ours looks now and the moment goes to the cameras.
  void Publish() {
    for (int id = 1; id <= sim::kRobotsPerTeam; ++id) eyes.Look(world.State(), 0, id);
    feed.Publish(world, eyes);
  }
  /// One frame of `camera` of robot `id`, decoded.
  vision::Image Grab(int id, const std::string& camera, std::vector<std::string> overlays = {},
                     vision::ReceivedFrame* frame = nullptr) {
    vision::StreamOptions o;
    o.request = {id, camera, std::move(overlays)};
    o.rate_hz = 10;
    vision::ReceivedFrame f = client->Grab(o);
    if (frame) *frame = f;
    return vision::DecodeImage(f.data);
  }

  sim::SimWorld world;
  sim::Perception eyes;
  sim::CameraFeed feed;
  std::unique_ptr<sim::SimCameras> cameras;
  std::unique_ptr<vision::Server> server;
  std::string target;
  std::unique_ptr<vision::Client> client;
};

struct Rgb {
  int r = 0, g = 0, b = 0;
};
inline Rgb At(const vision::Image& img, int x, int y) {
  const std::uint8_t* p =
      img.pixels.data() + (static_cast<std::size_t>(y) * img.width + x) * img.bytes_per_pixel();
  if (img.format == vision::PixelFormat::kGray8) return {p[0], p[0], p[0]};
  return {p[0], p[1], p[2]};
}

/// The ball's orange, as the renderer shades it (lit or not), and not the carpet or a robot.
inline bool IsBallOrange(Rgb c) {
  return c.r > 110 && c.g > 0.3 * c.r && c.g < 0.62 * c.r && c.b < 0.2 * c.r;
}

/// The centroid of the pixels `pred` takes; count 0 when none.
struct Blob {
  double x = 0, y = 0;
  int count = 0;
};
template <class Pred>
Blob Find(const vision::Image& img, Pred pred) {
  Blob b;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (pred(At(img, x, y))) {
        b.x += x + 0.5;
        b.y += y + 0.5;
        ++b.count;
      }
  if (b.count > 0) {
    b.x /= b.count;
    b.y /= b.count;
  }
  return b;
}

/// The bearing (robot frame, radians, left positive) of a point of the omni picture.
inline double OmniBearing(const vision::Image& img, double x, double y) {
  const double c = img.width / 2.0;
  return std::atan2(-(x - c), -(y - c));
}

/// The median bearing of the omni picture's pixels that `pred` takes.
template <class Pred>
double MedianBearing(const vision::Image& img, Pred pred) {
  std::vector<double> bearings;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (pred(At(img, x, y))) bearings.push_back(OmniBearing(img, x + 0.5, y + 0.5));
  if (bearings.empty()) return 1e9;
  std::nth_element(bearings.begin(), bearings.begin() + bearings.size() / 2, bearings.end());
  return bearings[bearings.size() / 2];
}

}  // namespace pbs::test
