// What a robot's cameras are and what one capture holds, as plain C++: the types the vision
// service (vision/proto/pbs/vision/v1/vision.proto, docs/vision.md) carries, without gRPC. A
// CameraProvider is whatever has cameras: the simulator's renderer for each simulated robot
// (pbs/sim/camera.h); the gRPC server (pbs/vision/server.h) serves any provider, and the client
// (pbs/vision/client.h) hands back the same types. Not for encoding (image_codec.h) nor the wire.
//
// @code
//   class MyCameras : public pbs::vision::CameraProvider {
//    public:
//     std::vector<int> Robots() const override { return {1}; }
//     std::vector<pbs::vision::CameraInfo> Cameras(int robot_id) const override { ... }
//     bool Capture(const pbs::vision::CaptureRequest& r, std::uint64_t after, double timeout_s,
//                  pbs::vision::Capture& out) override { ... }
//   };
// @endcode
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace pbs::vision {

/// How a decoded image's pixels are laid out (proto PixelFormat).
enum class PixelFormat : std::uint8_t {
  kRgb8,    ///< 3 bytes a pixel: red, green, blue
  kGray8,   ///< 1 byte a pixel
  kDepth16  ///< one std::uint16_t a pixel, in CameraInfo::depth_unit_m; 0 = no reading
};
const char* ToString(PixelFormat format);

/// How an image travels (proto Encoding).
enum class Encoding : std::uint8_t { kPng, kJpeg };
const char* ToString(Encoding encoding);
/// The encodings a server can make for a pixel format: PNG always, JPEG for RGB8 and GRAY8.
std::vector<Encoding> EncodingsFor(PixelFormat format);

struct OverlayInfo {
  std::string name;  ///< what a request names, e.g. "detections"
  std::string description;
};

/// One camera of a robot (proto Camera).
struct CameraInfo {
  std::string name;  ///< unique per robot, e.g. "omni"
  std::string description;
  int width = 0, height = 0;  ///< of the frames it sends, pixels
  PixelFormat format = PixelFormat::kRgb8;
  double max_rate_hz = 30;
  std::vector<OverlayInfo> overlays;
  std::vector<Encoding> encodings;  ///< what the server makes; empty: EncodingsFor(format)
  /// kDepth16 only: metres per unit of a pixel's value and the range of a reading.
  double depth_unit_m = 0, min_depth_m = 0, max_depth_m = 0;
};

/// A decoded image. `pixels` holds width * height pixels, row by row from the top; a kDepth16
/// pixel is a std::uint16_t in this machine's byte order.
struct Image {
  int width = 0, height = 0;
  PixelFormat format = PixelFormat::kRgb8;
  std::vector<std::uint8_t> pixels;

  /// Sized and zeroed for `w` x `h` pixels of `f`.
  static Image Blank(int w, int h, PixelFormat f);
  std::size_t bytes_per_pixel() const {
    return format == PixelFormat::kRgb8 ? 3 : format == PixelFormat::kGray8 ? 1 : 2;
  }
  std::uint16_t depth(int x, int y) const;  ///< kDepth16 only
};

/// One thing a robot's vision found (proto Detection).
enum class DetectionKind : std::uint8_t { kBall, kTeammate, kOpponent, kLine, kObstacle };
const char* ToString(DetectionKind kind);

struct Detection {
  DetectionKind kind = DetectionKind::kBall;
  double confidence = 0;  ///< 0..1
  /// Where in the image: pixels, origin top-left, y down.
  double x_px = 0, y_px = 0, width_px = 0, height_px = 0;
  /// Where relative to the robot (metres, x forward, y left), when known.
  bool has_position = false;
  double x_m = 0, y_m = 0;
};

/// What a client asks a camera for.
struct CaptureRequest {
  int robot_id = 0;
  std::string camera;
  std::vector<std::string> overlays;  ///< drawn into the image
};

/// One capture, before encoding.
struct Capture {
  /// Which moment of the robot's world it shows; a later capture of a newer moment has a
  /// larger number (so a stream sends each moment once).
  std::uint64_t moment = 0;
  double capture_unix_s = 0;  ///< wall clock (UTC) of the capture
  double robot_time_s = 0;    ///< the robot's own clock (simulated time in the simulator)
  Image image;
  std::vector<Detection> detections;
};

/// Whatever has cameras. Cameras() and Capture() are called from the server's threads, several
/// at once: an implementation is thread-safe.
class CameraProvider {
 public:
  virtual ~CameraProvider() = default;
  /// The robots this provider has cameras for, ascending.
  virtual std::vector<int> Robots() const = 0;
  /// Robot `robot_id`'s cameras (one of Robots()).
  virtual std::vector<CameraInfo> Cameras(int robot_id) const = 0;
  /// Captures `request` (checked with CheckRequest) from a moment newer than `after`, waiting up
  /// to `timeout_s` for one; false when none came in that time.
  virtual bool Capture(const CaptureRequest& request, std::uint64_t after, double timeout_s,
                       vision::Capture& out) = 0;
};

/// Why `request` cannot be served by a robot with these cameras ("" when it can), naming the
/// field and the value, with the choices: "robot 2 has no camera 'omnii' (did you mean
/// 'omni'?; it has omni, lines, depth_rgb, depth)".
std::string CheckRequest(const std::vector<CameraInfo>& cameras, const CaptureRequest& request);
/// The camera called `name`, or nullptr.
const CameraInfo* FindCamera(const std::vector<CameraInfo>& cameras, const std::string& name);

}  // namespace pbs::vision
