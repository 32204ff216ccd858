// The vision service's contract over real gRPC on loopback: bad requests end with a status
// naming what was wrong, a stream is served at the rate asked (capped at the camera's), each
// moment is sent once, a stopping server ends its streams, an unreachable robot is said so.
#include <atomic>
#include <chrono>
#include <thread>

#include "vision_test_util.h"

namespace pbs::test {
namespace {

vision::StreamOptions Ask(int robot, const std::string& camera,
                          std::vector<std::string> overlays = {}, double rate_hz = 10) {
  vision::StreamOptions o;
  o.request = {robot, camera, std::move(overlays)};
  o.rate_hz = rate_hz;
  return o;
}

TEST(VisionService, BadRequestsNameWhatIsWrongBeforeAnyFrame) {
  CameraRig rig;
  rig.Publish();
  const std::string at = "^127.0.0.1:[0-9]+: ";
  EXPECT_THROW_MSG(rig.client->Grab(Ask(1, "omnii")), vision::RpcError,
                   at +
                       "INVALID_ARGUMENT: robot 1 has no camera 'omnii' \\(did you mean 'omni'\\?; "
                       "it has omni, lines, front_rgb, front_depth\\)$");
  EXPECT_THROW_MSG(rig.client->Grab(Ask(1, "")), vision::RpcError,
                   at + "INVALID_ARGUMENT: robot 1: no camera named \\(it has omni, lines, "
                        "front_rgb, front_depth\\)$");
  EXPECT_THROW_MSG(rig.client->Grab(Ask(2, "omni", {"detection"})), vision::RpcError,
                   at + "INVALID_ARGUMENT: robot 2 camera 'omni' has no overlay 'detection' "
                        "\\(did you mean 'detections'\\?; it has detections, lines\\)$");
  EXPECT_THROW_MSG(rig.client->Grab(Ask(2, "front_depth", {"detections"})), vision::RpcError,
                   at + "INVALID_ARGUMENT: robot 2 camera 'front_depth' has no overlay "
                        "'detections' \\(it has none\\)$");
  EXPECT_THROW_MSG(rig.client->Grab(Ask(2, "omni", {"lines", "lines"})), vision::RpcError,
                   at + "INVALID_ARGUMENT: robot 2 camera 'omni': overlay 'lines' is asked twice$");
  EXPECT_THROW_MSG(rig.client->Grab(Ask(3, "omni", {}, 0)), vision::RpcError,
                   at + "INVALID_ARGUMENT: rate_hz: expected frames a second > 0, got 0.000000$");
  EXPECT_THROW_MSG(rig.client->Grab(Ask(9, "omni")), vision::RpcError,
                   at + "NOT_FOUND: no robot 9 here \\(this server has robots 1, 2, 3, 4, 5\\)$");
  vision::StreamOptions jpeg_depth = Ask(4, "front_depth");
  jpeg_depth.encodings = {vision::Encoding::kJpeg};
  EXPECT_THROW_MSG(rig.client->Grab(jpeg_depth), vision::RpcError,
                   at + "INVALID_ARGUMENT: robot 4 camera 'front_depth' cannot send JPEG \\(it "
                        "sends PNG\\)$");
  try {
    rig.client->Grab(Ask(9, "omni"));
  } catch (const vision::RpcError& e) {
    EXPECT_EQ(e.status(), "NOT_FOUND");
    EXPECT_TRUE(e.refused());
  }
  EXPECT_EQ(rig.cameras->captures("omni"), 0u);
}

TEST(VisionService, TheFirstEncodingTheCameraCanMakeIsUsed) {
  CameraRig rig;
  rig.Publish();
  vision::StreamOptions o = Ask(1, "omni");
  o.encodings = {vision::Encoding::kJpeg, vision::Encoding::kPng};
  vision::ReceivedFrame f = rig.client->Grab(o);
  EXPECT_EQ(f.encoding, vision::Encoding::kJpeg);
  EXPECT_EQ(vision::SniffEncoding(f.data), vision::Encoding::kJpeg);
  const vision::Image jpeg = vision::DecodeImage(f.data);
  EXPECT_EQ(jpeg.width, 480);
  o = Ask(1, "front_depth");
  o.encodings = {vision::Encoding::kJpeg, vision::Encoding::kPng};
  f = rig.client->Grab(o);
  EXPECT_EQ(f.encoding, vision::Encoding::kPng);
  EXPECT_EQ(f.format, vision::PixelFormat::kDepth16);
  // No preference: PNG.
  f = rig.client->Grab(Ask(1, "front_rgb"));
  EXPECT_EQ(f.encoding, vision::Encoding::kPng);
  EXPECT_EQ(f.width, 320);
  EXPECT_EQ(f.height, 240);
}

// A simulation publishing moments at 200 Hz while a client streams at 20 Hz: frames come in
// order, once per moment, with the served rate; a faster request is capped at 30 Hz.
TEST(VisionService, StreamsAtTheAskedRateEachMomentOnce) {
  CameraRig rig;
  std::atomic<bool> run{true};
  std::thread sim([&] {
    while (run) {
      rig.world.Step(rig.world.config().step_s);
      rig.Publish();
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  });
  auto stream = rig.client->Open(Ask(2, "front_rgb", {}, 20));
  vision::ReceivedFrame f;
  std::uint64_t last_seq = 0;
  double last_capture = 0;
  for (int i = 0; i < 8; ++i) {
    ASSERT_TRUE(stream->Next(f)) << stream->error();
    EXPECT_EQ(f.sequence, last_seq + 1);
    EXPECT_GT(f.capture_unix_s, last_capture);
    EXPECT_DOUBLE_EQ(f.rate_hz, 20);
    EXPECT_GE(f.received_unix_s, f.capture_unix_s);
    EXPECT_GT(f.server_time_ms, 0);
    last_seq = f.sequence;
    last_capture = f.capture_unix_s;
  }
  stream->Cancel();
  EXPECT_FALSE(stream->Next(f));
  auto fast = rig.client->Open(Ask(2, "lines", {}, 1000));
  ASSERT_TRUE(fast->Next(f)) << fast->error();
  EXPECT_DOUBLE_EQ(f.rate_hz, 30);
  fast.reset();
  run = false;
  sim.join();
  EXPECT_EQ(rig.cameras->captures("omni"), 0u);
}

TEST(VisionService, MaxFramesEndsTheStreamWithoutAnError) {
  CameraRig rig;
  std::atomic<bool> run{true};
  std::thread sim([&] {
    while (run) {
      rig.Publish();
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  });
  vision::StreamOptions o = Ask(5, "lines", {}, 30);
  o.max_frames = 3;
  auto stream = rig.client->Open(o);
  vision::ReceivedFrame f;
  int n = 0;
  while (stream->Next(f)) ++n;
  EXPECT_EQ(n, 3);
  EXPECT_EQ(stream->error(), "");
  run = false;
  sim.join();
}

// No new moment (a paused simulation): the stream waits rather than resending the last one.
TEST(VisionService, AStreamWaitsForANewMoment) {
  CameraRig rig;
  rig.Publish();
  auto stream = rig.client->Open(Ask(1, "lines", {}, 30));
  vision::ReceivedFrame f;
  ASSERT_TRUE(stream->Next(f));
  std::atomic<bool> got{false};
  std::thread reader([&] { got = stream->Next(f); });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_FALSE(got.load());
  EXPECT_EQ(rig.cameras->captures("lines"), 1u);
  rig.Publish();
  reader.join();
  EXPECT_TRUE(got.load());
  EXPECT_EQ(f.sequence, 2u);
}

TEST(VisionService, StoppingTheServerEndsItsStreamsWithUnavailable) {
  CameraRig rig;
  rig.Publish();
  auto stream = rig.client->Open(Ask(1, "lines", {}, 30));
  vision::ReceivedFrame f;
  ASSERT_TRUE(stream->Next(f));
  EXPECT_EQ(rig.server->open_streams(), 1);
  std::thread stopper([&] { rig.server->Stop(); });
  EXPECT_FALSE(stream->Next(f));
  stopper.join();
  EXPECT_THAT(stream->error(), ::testing::MatchesRegex(
                                   "127.0.0.1:[0-9]+: UNAVAILABLE: the vision server is stopping"));
  EXPECT_EQ(rig.server->frames_sent(), 1u);
  EXPECT_EQ(rig.server->open_streams(), 0);
}

TEST(VisionService, AnUnreachableRobotIsSaidSoAndFoundWhenItComes) {
  // A port nobody serves: the port a server had before it stopped.
  CameraRig first;
  const int port = first.server->ports()[0];
  first.server->Stop();
  vision::Client client("127.0.0.1:" + std::to_string(port));
  try {
    client.ListCameras(1, 2);
    ADD_FAILURE() << "expected an error";
  } catch (const vision::RpcError& e) {
    EXPECT_EQ(e.status(), "UNAVAILABLE");
    EXPECT_FALSE(e.refused());
    EXPECT_THAT(e.what(),
                ::testing::StartsWith("127.0.0.1:" + std::to_string(port) + ": UNAVAILABLE: "));
  }
  auto stream = client.Open(Ask(1, "omni"));
  vision::ReceivedFrame f;
  EXPECT_FALSE(stream->Next(f));
  EXPECT_THAT(stream->error(),
              ::testing::StartsWith("127.0.0.1:" + std::to_string(port) + ": UNAVAILABLE: "));
  // The robot comes up on that port: the same client reaches it.
  sim::CameraFeed feed;
  sim::SimCameras cameras(feed);
  vision::ServerOptions so;
  so.listen = {"127.0.0.1:" + std::to_string(port)};
  vision::Server again(cameras, so);
  bool listed = false;
  for (int i = 0; i < 40 && !listed; ++i) {
    try {
      listed = client.ListCameras(1, 1).size() == 4;
    } catch (const vision::RpcError&) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  EXPECT_TRUE(listed);
}

TEST(VisionService, AServerThatCannotListenSaysWhere) {
  CameraRig rig;
  vision::ServerOptions so;
  so.listen = {"127.0.0.1:" + std::to_string(rig.server->ports()[0])};
  EXPECT_THROW_MSG(vision::Server(*rig.cameras, so), Error,
                   "^vision server: cannot listen on 127.0.0.1:[0-9]+ \\(the port is in use, or "
                   "the address is not this machine's\\)$");
  so.listen = {};
  EXPECT_THROW_MSG(vision::Server(*rig.cameras, so), Error,
                   "^vision server: no address to listen on$");
}

}  // namespace
}  // namespace pbs::test
