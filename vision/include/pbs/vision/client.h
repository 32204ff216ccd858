// The base station's end of the vision service (docs/vision.md): list a robot's cameras, grab
// one frame, or stream frames at a rate. What comes back is plain data (pbs/vision/camera.h) and
// the encoded image as it travelled; DecodeImage (image_codec.h) turns it into pixels. Every
// failure is a pbs::Error or a stream's error() naming the address, the gRPC status and the
// server's reason, e.g. "127.0.0.1:23302: UNAVAILABLE: failed to connect to all addresses ...".
// Not for drawing (the Vision tab, gui/src/vision_tab.cpp) nor for retrying: a caller reconnects.
//
// @code
//   pbs::vision::Client robot("127.0.0.1:23301");
//   for (const auto& c : robot.ListCameras(1)) std::cout << c.name << "\n";
//   pbs::vision::StreamOptions o;
//   o.request = {1, "omni", {"detections"}};
//   o.rate_hz = 10;
//   auto stream = robot.Open(o);
//   pbs::vision::ReceivedFrame f;
//   while (stream->Next(f)) Show(pbs::vision::DecodeImage(f.data));
//   std::cerr << stream->error();
// @endcode
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "pbs/core/error.h"
#include "pbs/vision/camera.h"

namespace pbs::vision {

/// A call the robot refused or could not answer. `status` is gRPC's code name
/// ("UNAVAILABLE", "INVALID_ARGUMENT", "NOT_FOUND", ...); what() has the address and the reason.
class RpcError : public Error {
 public:
  RpcError(const std::string& message, std::string status)
      : Error(message), status_(std::move(status)) {}
  const std::string& status() const { return status_; }
  /// The request itself was wrong (an unknown robot, camera or overlay, a bad rate).
  bool refused() const { return status_ == "INVALID_ARGUMENT" || status_ == "NOT_FOUND"; }

 private:
  std::string status_;
};

struct StreamOptions {
  CaptureRequest request;
  double rate_hz = 10;
  std::vector<Encoding> encodings;  ///< preferred first; empty: PNG
  std::uint32_t max_frames = 0;     ///< 0: until cancelled
};

/// One frame as it arrived.
struct ReceivedFrame {
  std::uint64_t sequence = 0;
  double capture_unix_s = 0;  ///< the robot's clock
  double robot_time_s = 0;
  double received_unix_s = 0;  ///< ours, when the message was read
  double rate_hz = 0;          ///< what the server serves the stream at
  double server_time_ms = 0;   ///< capture and encoding on the robot
  Encoding encoding = Encoding::kPng;
  PixelFormat format = PixelFormat::kRgb8;
  int width = 0, height = 0;
  std::string data;  ///< the encoded file
  std::vector<Detection> detections;
  /// Detections of a kind this version does not know (a newer robot's), dropped and counted.
  int unknown_detections = 0;
};

class Client {
 public:
  /// `target` is "HOST:PORT". Connects on first use (a robot may come up later).
  explicit Client(const std::string& target);
  ~Client();
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;
  const std::string& target() const;

  /// Robot `robot_id`'s cameras. Throws RpcError naming the address and why.
  std::vector<CameraInfo> ListCameras(int robot_id, double timeout_s = 3);
  /// One frame: a stream of one. Throws RpcError naming the address and why.
  ReceivedFrame Grab(const StreamOptions& options, double timeout_s = 5);

  class Stream {
   public:
    virtual ~Stream() = default;  ///< cancels
    /// Blocks for the next frame; false once the stream ended, then error() says why ("" when
    /// the server ended it normally: max_frames sent).
    virtual bool Next(ReceivedFrame& frame) = 0;
    /// Thread-safe: ends the stream; a Next() waiting returns false.
    virtual void Cancel() = 0;
    virtual const std::string& error() const = 0;
  };
  /// Opens a stream (nothing is sent before the first Next()).
  std::unique_ptr<Stream> Open(const StreamOptions& options);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The wall clock as seconds since 1970 (UTC), what capture and receive times are in.
double UnixNow();

}  // namespace pbs::vision
