// The simulated cameras through the real vision service: frames of every camera travel over
// gRPC on loopback, are decoded, and their pixels checked against the world the test set up
// (the ball where it lies from the robot, the lines where the field has them, the depth
// nearer where an obstacle stands). Pictures are also saved under the test temp folder.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include "vision_test_util.h"

namespace pbs::test {
namespace {

void Save(const vision::ReceivedFrame& f, const std::string& name) {
  std::ofstream(std::filesystem::path(::testing::TempDir()) / (name + ".png"), std::ios::binary)
      << f.data;
}

TEST(SimCameras, ListsFourCamerasWithTheirOverlaysForEachOfFiveRobots) {
  CameraRig rig;
  for (int id = 1; id <= 5; ++id) {
    const auto cams = rig.client->ListCameras(id);
    ASSERT_EQ(cams.size(), 4u);
    EXPECT_EQ(cams[0].name, "omni");
    EXPECT_EQ(cams[0].width, 480);
    EXPECT_EQ(cams[0].format, vision::PixelFormat::kRgb8);
    ASSERT_EQ(cams[0].overlays.size(), 2u);
    EXPECT_EQ(cams[0].overlays[0].name, "detections");
    EXPECT_EQ(cams[0].overlays[1].name, "lines");
    EXPECT_EQ(cams[1].name, "lines");
    EXPECT_EQ(cams[1].format, vision::PixelFormat::kGray8);
    EXPECT_TRUE(cams[1].overlays.empty());
    EXPECT_EQ(cams[2].name, "front_rgb");
    EXPECT_EQ(cams[2].overlays.size(), 1u);
    EXPECT_EQ(cams[3].name, "front_depth");
    EXPECT_EQ(cams[3].format, vision::PixelFormat::kDepth16);
    EXPECT_DOUBLE_EQ(cams[3].depth_unit_m, 0.001);
    ASSERT_EQ(cams[3].encodings.size(), 1u);
    EXPECT_EQ(cams[3].encodings[0], vision::Encoding::kPng);
  }
  EXPECT_THROW_MSG(rig.client->ListCameras(6), Error,
                   "^127.0.0.1:[0-9]+: NOT_FOUND: no robot 6 here \\(this server has robots 1, "
                   "2, 3, 4, 5\\)$");
}

// The ball lies 45 degrees to the robot's left, 2.8 m away; then the robot turns to face +y
// and the same ball lies 45 degrees to its right.
TEST(SimCameras, OmniShowsTheBallInItsDirectionFromTheRobot) {
  CameraRig rig;
  rig.world.PlaceRobot(0, 1, {-3, 0, 0});
  rig.world.PlaceBall({-1, 2, 0});
  rig.Publish();
  vision::ReceivedFrame f;
  vision::Image img = rig.Grab(1, "omni", {}, &f);
  Save(f, "omni_ball_left");
  ASSERT_EQ(img.width, 480);
  ASSERT_EQ(img.height, 480);
  Blob ball = Find(img, IsBallOrange);
  ASSERT_GT(ball.count, 10);
  EXPECT_NEAR(OmniBearing(img, ball.x, ball.y), kPi / 4, 0.06);
  // Nearer the rim than a ball at 1 m would be, and inside the mirror.
  const double r = std::hypot(ball.x - 240, ball.y - 240);
  EXPECT_GT(r, 130);
  EXPECT_LT(r, 240);
  // The blind centre is dark and the corners (outside the mirror) black.
  EXPECT_LT(At(img, 240, 240).g, 40);
  EXPECT_EQ(At(img, 2, 2).g, 0);
  // Beside the robot the floor is the carpet's green.
  const Rgb floor = At(img, 240, 240 + 90);  // behind the robot, about 0.5 m
  EXPECT_GT(floor.g, floor.r + 40);

  rig.world.PlaceRobot(0, 1, {-3, 0, kPi / 2});
  rig.Publish();
  img = rig.Grab(1, "omni");
  ball = Find(img, IsBallOrange);
  ASSERT_GT(ball.count, 10);
  EXPECT_NEAR(OmniBearing(img, ball.x, ball.y), -kPi / 4, 0.06);
}

TEST(SimCameras, OmniShowsRobotsInTheirTeamsColours) {
  CameraRig rig;
  rig.world.PlaceRobot(0, 1, {0, -3, 0});
  rig.world.PlaceRobot(0, 2, {2, -3, 0});  // a teammate ahead
  rig.world.PlaceRobot(1, 3, {0, -1, 0});  // an opponent to the left
  rig.Publish();
  const vision::Image img = rig.Grab(1, "omni");
  const Blob cyan = Find(img, [](Rgb c) { return c.b > 110 && c.g > 90 && c.r < 50; });
  const Blob magenta = Find(img, [](Rgb c) { return c.r > 110 && c.b > 80 && c.g < 50; });
  ASSERT_GT(cyan.count, 20);
  ASSERT_GT(magenta.count, 20);
  // Most of each colour is the near robot's (the others stand far away along the side lines).
  EXPECT_NEAR(MedianBearing(img, [](Rgb c) { return c.b > 110 && c.g > 90 && c.r < 50; }), 0, 0.08);
  EXPECT_NEAR(MedianBearing(img, [](Rgb c) { return c.r > 110 && c.b > 80 && c.g < 50; }), kPi / 2,
              0.08);
}

TEST(SimCameras, TheDetectionsOverlayBoxesWhatThePerceptionSawWithItsConfidence) {
  CameraRig rig;
  rig.world.PlaceRobot(0, 1, {-3, 0, 0});
  rig.world.PlaceBall({-1, 2, 0});
  rig.world.PlaceRobot(1, 2, {-3, -3, 0});
  rig.Publish();
  vision::ReceivedFrame plain, boxed;
  const vision::Image without = rig.Grab(1, "omni", {}, &plain);
  const vision::Image with = rig.Grab(1, "omni", {"detections"}, &boxed);
  Save(boxed, "omni_detections");
  auto yellow = [](Rgb c) { return c.r > 240 && c.g > 220 && c.b < 30; };
  EXPECT_EQ(Find(without, yellow).count, 0);
  const Blob box = Find(with, yellow);
  ASSERT_GT(box.count, 30);
  EXPECT_NEAR(OmniBearing(with, box.x, box.y), kPi / 4, 0.15);
  // The frame lists what the robot's vision found, boxes included, whether drawn or not.
  int balls = 0, opponents = 0, lines = 0;
  for (const vision::Detection& d : boxed.detections) {
    if (d.kind == vision::DetectionKind::kBall) {
      ++balls;
      EXPECT_TRUE(d.has_position);
      EXPECT_NEAR(d.x_m, 2, 1e-3);
      EXPECT_NEAR(d.y_m, 2, 1e-3);
      EXPECT_GT(d.confidence, 0.5);
      EXPECT_LE(d.confidence, 1);
      EXPECT_GT(d.width_px, 3);
    }
    if (d.kind == vision::DetectionKind::kOpponent) ++opponents;
    if (d.kind == vision::DetectionKind::kLine) ++lines;
  }
  EXPECT_EQ(balls, 1);
  EXPECT_GE(opponents, 1);
  EXPECT_GT(lines, 5);
  EXPECT_EQ(plain.detections.size(), boxed.detections.size());
}

// Robot 1 on the centre spot facing the opponents' goal: the centre line runs to its left and
// right, the centre circle (2 m) round it.
TEST(SimCameras, TheLinesCameraShowsOnlyTheFieldsWhiteLines) {
  CameraRig rig;
  rig.world.PlaceRobot(0, 1, {0, 0, 0});
  rig.world.PlaceBall({1, 0.5, 0});
  rig.Publish();
  vision::ReceivedFrame f;
  const vision::Image img = rig.Grab(1, "lines", {}, &f);
  Save(f, "lines_centre_spot");
  ASSERT_EQ(img.format, vision::PixelFormat::kGray8);
  int white = 0, other = 0;
  for (std::uint8_t p : img.pixels) {
    white += p == 255;
    other += p != 255 && p != 0;
  }
  EXPECT_EQ(other, 0);
  EXPECT_GT(white, 1000);
  // Straight left and right: on the centre line at every distance past the blind centre.
  for (const double side : {1.0, -1.0}) {
    int on = 0, n = 0;
    for (int r = 45; r < 165; r += 5, ++n)
      on += At(img, 240 - static_cast<int>(side * r), 240).r == 255;
    EXPECT_GE(on, n - 1) << side;
  }
  // The centre circle: round the robot, so the first white pixel out from the blind centre
  // is as far in every direction off the centre line.
  std::vector<int> first;
  for (int k = 0; k < 36; ++k) {
    const double a = k * 2 * kPi / 36 + 0.1;
    if (std::abs(std::abs(a > kPi ? a - 2 * kPi : a) - kPi / 2) < 0.3) continue;
    for (int r = 40; r < 240; ++r)
      if (At(img, static_cast<int>(240 - r * std::sin(a)), static_cast<int>(240 - r * std::cos(a)))
              .r == 255) {
        first.push_back(r);
        break;
      }
  }
  ASSERT_GE(first.size(), 28u);
  const auto [lo, hi] = std::minmax_element(first.begin(), first.end());
  EXPECT_LE(*hi - *lo, 3);
  // Its line points are on the circle or the centre line.
  int points = 0;
  for (const vision::Detection& d : f.detections) {
    ASSERT_EQ(d.kind, vision::DetectionKind::kLine);
    const double dist = std::hypot(d.x_m, d.y_m);
    EXPECT_TRUE(std::abs(dist - 2) < 0.15 || std::abs(d.x_m) < 0.15) << d.x_m << ", " << d.y_m;
    ++points;
  }
  EXPECT_GT(points, 60);
}

TEST(SimCameras, TheFrontCameraSeesTheBallAheadAndNotBehind) {
  CameraRig rig;
  rig.world.PlaceRobot(0, 3, {0, -2, 0});
  rig.world.PlaceBall({2.5, -2, 0});  // 2.5 m straight ahead
  rig.Publish();
  vision::ReceivedFrame f;
  vision::Image img = rig.Grab(3, "front_rgb", {"detections"}, &f);
  Save(f, "front_rgb_ball_ahead");
  ASSERT_EQ(img.width, 320);
  ASSERT_EQ(img.height, 240);
  Blob ball = Find(img, IsBallOrange);
  ASSERT_GT(ball.count, 30);
  EXPECT_NEAR(ball.x, 160, 4);
  ASSERT_FALSE(f.detections.empty());
  EXPECT_EQ(f.detections[0].kind, vision::DetectionKind::kBall);
  // A little to the left: left in the picture.
  rig.world.PlaceBall({2.5, -1.4, 0});
  rig.Publish();
  img = rig.Grab(3, "front_rgb");
  ball = Find(img, IsBallOrange);
  ASSERT_GT(ball.count, 30);
  EXPECT_LT(ball.x, 120);
  // Behind the robot: not in the picture, nor in its detections.
  rig.world.PlaceBall({-2.5, -2, 0});
  rig.Publish();
  img = rig.Grab(3, "front_rgb", {}, &f);
  EXPECT_EQ(Find(img, IsBallOrange).count, 0);
  for (const vision::Detection& d : f.detections) EXPECT_NE(d.kind, vision::DetectionKind::kBall);
}

TEST(SimCameras, TheDepthImageIsNearerWhereAnObstacleStandsInFront) {
  CameraRig rig;
  rig.world.PlaceRobot(0, 2, {-3, -3, 0});
  rig.Publish();
  vision::ReceivedFrame f;
  const vision::Image open = rig.Grab(2, "front_depth", {}, &f);
  ASSERT_EQ(open.format, vision::PixelFormat::kDepth16);
  ASSERT_EQ(open.width, 320);
  // The optical axis meets the floor 0.55 / sin(15 degrees) = 2.13 m away.
  EXPECT_NEAR(open.depth(160, 120) * 1e-3, 2.13, 0.03);
  // Above the horizon there is no reading.
  EXPECT_EQ(open.depth(160, 2), 0);

  rig.world.PlaceRobot(1, 4, {-1.5, -3, 0});  // an opponent 1.5 m ahead
  rig.Publish();
  const vision::Image blocked = rig.Grab(2, "front_depth", {}, &f);
  Save(f, "front_depth_obstacle");
  // Its front face is 1.5 - 0.2 - 0.225 m ahead of the camera, the ray 15 degrees down.
  EXPECT_NEAR(blocked.depth(160, 120) * 1e-3, 1.075 / std::cos(15 * kPi / 180), 0.03);
  int nearer = 0, farther = 0;
  for (int y = 60; y < 180; ++y)
    for (int x = 120; x < 200; ++x) {
      const int a = open.depth(x, y), b = blocked.depth(x, y);
      nearer += b > 0 && (a == 0 || b < a - 50);
      farther += a > 0 && b > a + 50;
    }
  EXPECT_GT(nearer, 3000);
  EXPECT_EQ(farther, 0);
  // The colour image of the same moment shows the opponent's magenta band there.
  const vision::Image rgb = rig.Grab(2, "front_rgb");
  const Blob band = Find(rgb, [](Rgb c) { return c.r > 110 && c.b > 80 && c.g < 50; });
  ASSERT_GT(band.count, 100);
  EXPECT_NEAR(band.x, 160, 5);
}

TEST(SimCameras, RenderOnlyWhatIsAskedFor) {
  CameraRig rig;
  rig.Publish();
  rig.Publish();
  EXPECT_EQ(rig.cameras->captures("omni"), 0u);
  rig.Grab(1, "front_rgb");
  rig.Grab(4, "front_rgb");
  EXPECT_EQ(rig.cameras->captures("front_rgb"), 2u);
  EXPECT_EQ(rig.cameras->captures("omni"), 0u);
  EXPECT_EQ(rig.cameras->captures("lines"), 0u);
  EXPECT_EQ(rig.cameras->captures("front_depth"), 0u);
}

TEST(SimCameras, NoiseMakesEveryMomentDifferentAndTheSameMomentTheSame) {
  CameraRig rig(/*noise=*/true);
  rig.world.PlaceRobot(0, 1, {-3, 0, 0});
  rig.Publish();
  const vision::Image a = rig.Grab(1, "omni");
  const vision::Image b = rig.Grab(1, "omni");
  EXPECT_EQ(a.pixels, b.pixels);  // one moment, one picture
  rig.Publish();
  const vision::Image c = rig.Grab(1, "omni");
  EXPECT_NE(a.pixels, c.pixels);
  // The noise is small: the floor stays green.
  const Rgb floor = At(c, 240, 330);
  EXPECT_GT(floor.g, floor.r + 40);
}

}  // namespace
}  // namespace pbs::test
