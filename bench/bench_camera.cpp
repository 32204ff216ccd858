// The simulated cameras' cost per frame (docs/benchmarks.md, "Cameras"): rendering each camera,
// encoding its picture, a whole frame through the vision service over loopback gRPC (capture,
// encode, send, receive, decode), and what the simulation's thread pays per tick to publish a
// moment when cameras are set up. The scene: the kickoff line-up with the ball in front of
// robot 3, a mid-game picture (every robot and both goals in the omni view).
#include <benchmark/benchmark.h>

#include "pbs/sim/camera.h"
#include "pbs/sim/perception.h"
#include "pbs/sim/sim_world.h"
#ifdef PBS_HAVE_VISION
#include "pbs/vision/client.h"
#include "pbs/vision/image_codec.h"
#include "pbs/vision/server.h"
#endif

namespace {

struct Scene {
  Scene() : world(pbs::sim::SimConfig{}, 5), eyes(pbs::sim::PerceptionConfig{}, world.config(), 5) {
    world.Reset(pbs::sim::KickoffPositions(world.config(), 0));
    world.PlaceBall({-1.0, 0.8, 0});
    for (int id = 1; id <= pbs::sim::kRobotsPerTeam; ++id) eyes.Look(world.State(), 0, id);
    feed.Publish(world, eyes);
  }
  pbs::sim::SimWorld world;
  pbs::sim::Perception eyes;
  pbs::sim::CameraFeed feed;
};

Scene& TheScene() {
  static Scene scene;
  return scene;
}

void Render(benchmark::State& state, const char* camera, std::vector<std::string> overlays) {
  Scene& s = TheScene();
  pbs::sim::CameraRenderer renderer(s.world.config(), pbs::sim::CameraConfig{});
  const auto moment = s.feed.Latest();
  const pbs::vision::CaptureRequest request{3, camera, std::move(overlays)};
  pbs::vision::Capture out;
  for (auto _ : state) {
    renderer.Render(*moment, request, out);
    benchmark::DoNotOptimize(out.image.pixels.data());
  }
  state.counters["pixels"] = static_cast<double>(out.image.width * out.image.height);
}

void BM_RenderOmni(benchmark::State& state) {
  Render(state, pbs::sim::kOmniCamera, {});
}
void BM_RenderOmniWithOverlays(benchmark::State& state) {
  Render(state, pbs::sim::kOmniCamera, {"detections", "lines"});
}
void BM_RenderLines(benchmark::State& state) {
  Render(state, pbs::sim::kLinesCamera, {});
}
void BM_RenderFrontRgb(benchmark::State& state) {
  Render(state, pbs::sim::kFrontRgbCamera, {"detections"});
}
void BM_RenderFrontDepth(benchmark::State& state) {
  Render(state, pbs::sim::kFrontDepthCamera, {});
}
BENCHMARK(BM_RenderOmni)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderOmniWithOverlays)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderLines)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderFrontRgb)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderFrontDepth)->Unit(benchmark::kMillisecond);

// What the simulation's thread pays a tick with cameras set up: one moment copied.
void BM_PublishMoment(benchmark::State& state) {
  Scene& s = TheScene();
  for (auto _ : state) s.feed.Publish(s.world, s.eyes);
}
BENCHMARK(BM_PublishMoment)->Unit(benchmark::kMicrosecond);

#ifdef PBS_HAVE_VISION

void Encode(benchmark::State& state, const char* camera, pbs::vision::Encoding encoding) {
  Scene& s = TheScene();
  pbs::sim::CameraConfig config;
  pbs::sim::CameraRenderer renderer(s.world.config(), config);
  pbs::vision::Capture c;
  renderer.Render(*s.feed.Latest(), {3, camera, {}}, c);
  std::size_t bytes = 0;
  for (auto _ : state) bytes = pbs::vision::EncodeImage(c.image, encoding).size();
  state.counters["bytes"] = static_cast<double>(bytes);
}

void BM_EncodeOmniJpeg(benchmark::State& state) {
  Encode(state, pbs::sim::kOmniCamera, pbs::vision::Encoding::kJpeg);
}
void BM_EncodeOmniPng(benchmark::State& state) {
  Encode(state, pbs::sim::kOmniCamera, pbs::vision::Encoding::kPng);
}
void BM_EncodeLinesPng(benchmark::State& state) {
  Encode(state, pbs::sim::kLinesCamera, pbs::vision::Encoding::kPng);
}
void BM_EncodeFrontRgbJpeg(benchmark::State& state) {
  Encode(state, pbs::sim::kFrontRgbCamera, pbs::vision::Encoding::kJpeg);
}
void BM_EncodeFrontDepthPng(benchmark::State& state) {
  Encode(state, pbs::sim::kFrontDepthCamera, pbs::vision::Encoding::kPng);
}
BENCHMARK(BM_EncodeOmniJpeg)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EncodeOmniPng)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EncodeLinesPng)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EncodeFrontRgbJpeg)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EncodeFrontDepthPng)->Unit(benchmark::kMillisecond);

// A whole frame over loopback gRPC: a new moment each time, a one-frame stream (Grab, so the
// stream's pacing does not count), the client decoding it. Wall time, since the server works
// on its own thread (`real_time`); `server_ms` is its capture and encoding, `bytes` the file.
void Frame(benchmark::State& state, const char* camera, std::vector<std::string> overlays,
           pbs::vision::Encoding encoding) {
  Scene& s = TheScene();
  pbs::sim::SimCameras cameras(s.feed);
  pbs::vision::ServerOptions so;
  so.listen = {"127.0.0.1:0"};
  pbs::vision::Server server(cameras, so);
  pbs::vision::Client client("127.0.0.1:" + std::to_string(server.ports()[0]));
  pbs::vision::StreamOptions o;
  o.request = {3, camera, std::move(overlays)};
  o.encodings = {encoding};
  client.Grab(o);  // connected, and the renderer's tables made
  double server_ms = 0;
  std::size_t bytes = 0;
  for (auto _ : state) {
    s.feed.Publish(s.world, s.eyes);
    const pbs::vision::ReceivedFrame f = client.Grab(o);
    benchmark::DoNotOptimize(pbs::vision::DecodeImage(f.data).pixels.data());
    server_ms += f.server_time_ms;
    bytes = f.data.size();
  }
  state.counters["server_ms"] =
      server_ms / static_cast<double>(std::max<benchmark::IterationCount>(1, state.iterations()));
  state.counters["bytes"] = static_cast<double>(bytes);
}

void BM_FrameOmniDetectionsJpeg(benchmark::State& state) {
  Frame(state, pbs::sim::kOmniCamera, {"detections"}, pbs::vision::Encoding::kJpeg);
}
void BM_FrameFrontDepthPng(benchmark::State& state) {
  Frame(state, pbs::sim::kFrontDepthCamera, {}, pbs::vision::Encoding::kPng);
}
BENCHMARK(BM_FrameOmniDetectionsJpeg)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FrameFrontDepthPng)->Unit(benchmark::kMillisecond)->UseRealTime();

#endif

}  // namespace

BENCHMARK_MAIN();
