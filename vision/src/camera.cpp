#include "pbs/vision/camera.h"

#include <algorithm>
#include <cstring>

#include "pbs/core/error.h"

namespace pbs::vision {

const char* ToString(PixelFormat format) {
  switch (format) {
    case PixelFormat::kRgb8:
      return "RGB8";
    case PixelFormat::kGray8:
      return "GRAY8";
    case PixelFormat::kDepth16:
      return "DEPTH16";
  }
  return "?";
}

const char* ToString(Encoding encoding) {
  return encoding == Encoding::kPng ? "PNG" : "JPEG";
}

const char* ToString(DetectionKind kind) {
  switch (kind) {
    case DetectionKind::kBall:
      return "ball";
    case DetectionKind::kTeammate:
      return "teammate";
    case DetectionKind::kOpponent:
      return "opponent";
    case DetectionKind::kLine:
      return "line";
    case DetectionKind::kObstacle:
      return "obstacle";
  }
  return "?";
}

std::vector<Encoding> EncodingsFor(PixelFormat format) {
  if (format == PixelFormat::kDepth16) return {Encoding::kPng};
  return {Encoding::kPng, Encoding::kJpeg};
}

Image Image::Blank(int w, int h, PixelFormat f) {
  Image image;
  image.width = w;
  image.height = h;
  image.format = f;
  image.pixels.assign(
      static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * image.bytes_per_pixel(), 0);
  return image;
}

std::uint16_t Image::depth(int x, int y) const {
  std::uint16_t v = 0;
  std::memcpy(&v, pixels.data() + (static_cast<std::size_t>(y) * width + x) * 2, 2);
  return v;
}

const CameraInfo* FindCamera(const std::vector<CameraInfo>& cameras, const std::string& name) {
  for (const CameraInfo& c : cameras)
    if (c.name == name) return &c;
  return nullptr;
}

namespace {

std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

}  // namespace

std::string CheckRequest(const std::vector<CameraInfo>& cameras, const CaptureRequest& request) {
  const std::string robot = "robot " + std::to_string(request.robot_id);
  const CameraInfo* camera = FindCamera(cameras, request.camera);
  if (!camera) {
    std::vector<std::string> names;
    for (const CameraInfo& c : cameras) names.push_back(c.name);
    if (request.camera.empty())
      return robot + ": no camera named (it has " + JoinNames(names) + ")";
    const std::string near = NearMiss(request.camera, names);
    return robot + " has no camera '" + request.camera + "'" +
           (near.empty() ? std::string(" (") : " (did you mean '" + near + "'?; ") + "it has " +
           JoinNames(names) + ")";
  }
  std::vector<std::string> overlays;
  for (const OverlayInfo& o : camera->overlays) overlays.push_back(o.name);
  for (std::size_t i = 0; i < request.overlays.size(); ++i) {
    const std::string& o = request.overlays[i];
    if (std::find(overlays.begin(), overlays.end(), o) != overlays.end()) {
      if (std::find(request.overlays.begin(), request.overlays.begin() + static_cast<long>(i), o) !=
          request.overlays.begin() + static_cast<long>(i))
        return robot + " camera '" + camera->name + "': overlay '" + o + "' is asked twice";
      continue;
    }
    const std::string near = NearMiss(o, overlays);
    return robot + " camera '" + camera->name + "' has no overlay '" + o + "'" +
           (near.empty() ? std::string(" (") : " (did you mean '" + near + "'?; ") + "it has " +
           JoinNames(overlays) + ")";
  }
  return "";
}

}  // namespace pbs::vision
