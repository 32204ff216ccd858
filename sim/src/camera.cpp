#include <chrono>

#include "pbs/core/error.h"
#include "pbs/sim/camera.h"

namespace pbs::sim {
namespace {

double UnixNow() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

int CameraIndex(const std::string& camera) {
  if (camera == kOmniCamera) return 0;
  if (camera == kLinesCamera) return 1;
  if (camera == kFrontRgbCamera) return 2;
  if (camera == kFrontDepthCamera) return 3;
  return -1;
}

}  // namespace

void CameraFeed::Publish(const SimWorld& world, const Perception& perception) {
  auto m = std::make_shared<CameraMoment>();
  m->wall_unix_s = UnixNow();
  m->team = team_;
  m->state = world.State();
  for (int id = 1; id <= kRobotsPerTeam; ++id)
    m->seen[static_cast<std::size_t>(id - 1)] = perception.last(team_, id);
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (!world_) world_ = std::make_shared<const SimConfig>(world.config());
    m->world = world_;
    m->serial = ++serial_;
    latest_ = std::move(m);
  }
  published_.notify_all();
}

std::shared_ptr<const CameraMoment> CameraFeed::Latest() const {
  std::lock_guard<std::mutex> lock(mu_);
  return latest_;
}

std::shared_ptr<const CameraMoment> CameraFeed::WaitNewer(std::uint64_t serial,
                                                          double timeout_s) const {
  std::unique_lock<std::mutex> lock(mu_);
  const bool fresh = published_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                                         [&] { return latest_ && latest_->serial > serial; });
  return fresh ? latest_ : nullptr;
}

SimCameras::SimCameras(CameraFeed& feed, const CameraConfig& config)
    : feed_(feed), config_(config), cameras_(CameraRenderer::Cameras(config)) {}

SimCameras::~SimCameras() = default;

std::vector<int> SimCameras::Robots() const {
  std::vector<int> ids;
  for (int id = 1; id <= kRobotsPerTeam; ++id) ids.push_back(id);
  return ids;
}

std::vector<vision::CameraInfo> SimCameras::Cameras(int robot_id) const {
  if (robot_id < 1 || robot_id > kRobotsPerTeam) return {};
  return cameras_;
}

bool SimCameras::Capture(const vision::CaptureRequest& request, std::uint64_t after,
                         double timeout_s, vision::Capture& out) {
  if (const std::string why = vision::CheckRequest(Cameras(request.robot_id), request);
      !why.empty())
    throw Error("cameras: " + why);
  const std::shared_ptr<const CameraMoment> m = feed_.WaitNewer(after, timeout_s);
  if (!m) return false;
  // The renderer's tables (the field's lines at 1 cm, every pixel's ray) are made on the first
  // capture: a match nobody watches never pays for them.
  std::call_once(made_, [&] { renderer_ = std::make_unique<CameraRenderer>(*m->world, config_); });
  renderer_->Render(*m, request, out);
  captures_[static_cast<std::size_t>(CameraIndex(request.camera))].fetch_add(1);
  return true;
}

std::uint64_t SimCameras::captures(const std::string& camera) const {
  const int i = CameraIndex(camera);
  return i < 0 ? 0 : captures_[static_cast<std::size_t>(i)].load();
}

}  // namespace pbs::sim
