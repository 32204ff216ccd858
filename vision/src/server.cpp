#include "pbs/vision/server.h"

#include <grpcpp/grpcpp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>

#include "pbs/core/error.h"
#include "pbs/vision/v1/vision.grpc.pb.h"
#include "proto_convert.h"

namespace pbs::vision {
namespace {

using Clock = std::chrono::steady_clock;

// How often a waiting stream looks whether its client went away or the server stops.
constexpr double kPollS = 0.05;

std::string RobotList(const std::vector<int>& robots) {
  std::string out;
  for (int id : robots) out += (out.empty() ? "" : ", ") + std::to_string(id);
  return out.empty() ? "none" : out;
}

void SetTimestamp(double unix_s, google::protobuf::Timestamp* t) {
  const double whole = std::floor(unix_s);
  t->set_seconds(static_cast<std::int64_t>(whole));
  t->set_nanos(std::clamp(static_cast<int>((unix_s - whole) * 1e9), 0, 999999999));
}

class Service final : public pb::Vision::Service {
 public:
  Service(CameraProvider& provider, EncodeOptions encode) : provider_(provider), encode_(encode) {}

  grpc::Status ListCameras(grpc::ServerContext*, const pb::ListCamerasRequest* request,
                           pb::ListCamerasReply* reply) override {
    const int robot = static_cast<int>(request->robot_id());
    if (grpc::Status s = CheckRobot(robot); !s.ok()) return s;
    reply->set_robot_id(request->robot_id());
    for (const CameraInfo& c : provider_.Cameras(robot)) ToProto(c, reply->add_cameras());
    return grpc::Status::OK;
  }

  grpc::Status StreamFrames(grpc::ServerContext* context, const pb::StreamRequest* request,
                            grpc::ServerWriter<pb::Frame>* writer) override {
    CaptureRequest capture;
    capture.robot_id = static_cast<int>(request->robot_id());
    capture.camera = request->camera();
    capture.overlays.assign(request->overlays().begin(), request->overlays().end());
    if (grpc::Status s = CheckRobot(capture.robot_id); !s.ok()) return s;
    const std::vector<CameraInfo> cameras = provider_.Cameras(capture.robot_id);
    if (const std::string why = CheckRequest(cameras, capture); !why.empty())
      return {grpc::StatusCode::INVALID_ARGUMENT, why};
    const CameraInfo& camera = *FindCamera(cameras, capture.camera);
    const double asked = request->rate_hz();
    if (!(asked > 0) || !std::isfinite(asked))
      return {grpc::StatusCode::INVALID_ARGUMENT,
              "rate_hz: expected frames a second > 0, got " + std::to_string(asked)};
    Encoding encoding;
    if (grpc::Status s = ChooseEncoding(camera, *request, &encoding); !s.ok()) return s;
    const double rate_hz = std::min(asked, camera.max_rate_hz);
    const auto period =
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate_hz));

    open_.fetch_add(1);
    std::uint64_t after = 0, sequence = 0;
    Clock::time_point due = Clock::now();
    grpc::Status status = grpc::Status::OK;
    while (true) {
      if (stopping_.load()) {
        status = {grpc::StatusCode::UNAVAILABLE, "the vision server is stopping"};
        break;
      }
      if (context->IsCancelled()) {
        status = grpc::Status::CANCELLED;
        break;
      }
      const Clock::time_point now = Clock::now();
      if (now < due) {
        std::unique_lock<std::mutex> lock(mu_);
        wake_.wait_until(lock, std::min(due, now + std::chrono::milliseconds(50)),
                         [this] { return stopping_.load(); });
        continue;
      }
      Capture c;
      const Clock::time_point start = Clock::now();
      if (!provider_.Capture(capture, after, kPollS, c)) continue;  // no newer moment yet
      pb::Frame frame;
      try {
        frame.mutable_image()->set_data(EncodeImage(c.image, encoding, encode_));
      } catch (const Error& e) {
        status = {grpc::StatusCode::INTERNAL, e.what()};
        break;
      }
      const double server_ms =
          std::chrono::duration<double, std::milli>(Clock::now() - start).count();
      after = c.moment;
      frame.set_sequence(++sequence);
      SetTimestamp(c.capture_unix_s, frame.mutable_capture_time());
      frame.set_robot_time_s(c.robot_time_s);
      pb::Image* image = frame.mutable_image();
      image->set_encoding(ToProto(encoding));
      image->set_pixel_format(ToProto(c.image.format));
      image->set_width(static_cast<std::uint32_t>(c.image.width));
      image->set_height(static_cast<std::uint32_t>(c.image.height));
      for (const Detection& d : c.detections) ToProto(d, frame.add_detections());
      frame.set_rate_hz(rate_hz);
      frame.set_server_time_ms(server_ms);
      if (!writer->Write(frame)) {
        status = grpc::Status::CANCELLED;  // the client went away
        break;
      }
      frames_.fetch_add(1);
      if (request->max_frames() > 0 && sequence >= request->max_frames()) break;
      // The next frame one period after this one was due; a late frame does not make the
      // next ones come in a burst.
      due = std::max(due + period, Clock::now() - period / 2);
    }
    open_.fetch_sub(1);
    return status;
  }

  void Stop() {
    stopping_.store(true);
    std::lock_guard<std::mutex> lock(mu_);
    wake_.notify_all();
  }

  std::uint64_t frames() const { return frames_.load(); }
  int open() const { return open_.load(); }

 private:
  grpc::Status CheckRobot(int robot) const {
    const std::vector<int> robots = provider_.Robots();
    if (std::find(robots.begin(), robots.end(), robot) == robots.end())
      return {grpc::StatusCode::NOT_FOUND, "no robot " + std::to_string(robot) +
                                               " here (this server has robots " +
                                               RobotList(robots) + ")"};
    return grpc::Status::OK;
  }

  static grpc::Status ChooseEncoding(const CameraInfo& camera, const pb::StreamRequest& request,
                                     Encoding* out) {
    const std::vector<Encoding> can =
        camera.encodings.empty() ? EncodingsFor(camera.format) : camera.encodings;
    if (request.encodings().empty()) {
      *out = Encoding::kPng;
      return grpc::Status::OK;
    }
    std::string asked;
    for (int e : request.encodings()) {
      Encoding enc;
      const bool known = FromProto(static_cast<pb::Encoding>(e), &enc);
      asked += (asked.empty() ? "" : ", ") +
               (known ? std::string(ToString(enc)) : "unknown encoding " + std::to_string(e));
      if (known && std::find(can.begin(), can.end(), enc) != can.end()) {
        *out = enc;
        return grpc::Status::OK;
      }
    }
    std::string has;
    for (Encoding e : can) has += (has.empty() ? "" : ", ") + std::string(ToString(e));
    return {grpc::StatusCode::INVALID_ARGUMENT, "robot " + std::to_string(request.robot_id()) +
                                                    " camera '" + camera.name + "' cannot send " +
                                                    asked + " (it sends " + has + ")"};
  }

  CameraProvider& provider_;
  EncodeOptions encode_;
  std::atomic<bool> stopping_{false};
  std::atomic<std::uint64_t> frames_{0};
  std::atomic<int> open_{0};
  std::mutex mu_;
  std::condition_variable wake_;
};

}  // namespace

struct Server::Impl {
  Impl(CameraProvider& provider, const ServerOptions& o) : service(provider, o.encode) {
    QuietGrpcLogs();
    if (o.listen.empty()) throw Error("vision server: no address to listen on");
    grpc::ServerBuilder builder;
    ports.assign(o.listen.size(), 0);
    for (std::size_t i = 0; i < o.listen.size(); ++i)
      builder.AddListeningPort(o.listen[i], grpc::InsecureServerCredentials(), &ports[i]);
    builder.RegisterService(&service);
    // gRPC shares a port with another server by default (SO_REUSEPORT): a second simulator on
    // the same ports would get half of the calls. One server a port, or an error.
    builder.AddChannelArgument(GRPC_ARG_ALLOW_REUSEPORT, 0);
    // Camera pictures are larger than gRPC's 4 MB default allows for a big camera.
    builder.SetMaxSendMessageSize(64 << 20);
    server = builder.BuildAndStart();
    for (std::size_t i = 0; i < o.listen.size(); ++i)
      if (!server || ports[i] == 0)
        throw Error("vision server: cannot listen on " + o.listen[i] +
                    " (the port is in use, or the address is not this machine's)");
  }
  ~Impl() { Stop(); }
  void Stop() {
    if (!server) return;
    service.Stop();
    // The streams notice within kPollS; a client that stopped reading is cut off after 2 s.
    server->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(2));
    server->Wait();
    server.reset();
  }
  Service service;
  std::vector<int> ports;
  std::unique_ptr<grpc::Server> server;
};

Server::Server(CameraProvider& provider, const ServerOptions& options)
    : impl_(std::make_unique<Impl>(provider, options)) {}
Server::~Server() = default;
const std::vector<int>& Server::ports() const {
  return impl_->ports;
}
void Server::Stop() {
  impl_->Stop();
}
std::uint64_t Server::frames_sent() const {
  return impl_->service.frames();
}
int Server::open_streams() const {
  return impl_->service.open();
}

}  // namespace pbs::vision
