#include "pbs/vision/client.h"

#include <grpcpp/grpcpp.h>

#include <chrono>
#include <mutex>

#include "pbs/core/error.h"
#include "pbs/vision/v1/vision.grpc.pb.h"
#include "proto_convert.h"

namespace pbs::vision {
namespace {

const char* CodeName(grpc::StatusCode code) {
  switch (code) {
    case grpc::StatusCode::OK:
      return "OK";
    case grpc::StatusCode::CANCELLED:
      return "CANCELLED";
    case grpc::StatusCode::UNKNOWN:
      return "UNKNOWN";
    case grpc::StatusCode::INVALID_ARGUMENT:
      return "INVALID_ARGUMENT";
    case grpc::StatusCode::DEADLINE_EXCEEDED:
      return "DEADLINE_EXCEEDED";
    case grpc::StatusCode::NOT_FOUND:
      return "NOT_FOUND";
    case grpc::StatusCode::ALREADY_EXISTS:
      return "ALREADY_EXISTS";
    case grpc::StatusCode::PERMISSION_DENIED:
      return "PERMISSION_DENIED";
    case grpc::StatusCode::RESOURCE_EXHAUSTED:
      return "RESOURCE_EXHAUSTED";
    case grpc::StatusCode::FAILED_PRECONDITION:
      return "FAILED_PRECONDITION";
    case grpc::StatusCode::ABORTED:
      return "ABORTED";
    case grpc::StatusCode::OUT_OF_RANGE:
      return "OUT_OF_RANGE";
    case grpc::StatusCode::UNIMPLEMENTED:
      return "UNIMPLEMENTED";
    case grpc::StatusCode::INTERNAL:
      return "INTERNAL";
    case grpc::StatusCode::UNAVAILABLE:
      return "UNAVAILABLE";
    case grpc::StatusCode::DATA_LOSS:
      return "DATA_LOSS";
    case grpc::StatusCode::UNAUTHENTICATED:
      return "UNAUTHENTICATED";
    default:
      return "STATUS";
  }
}

std::string Describe(const std::string& target, const grpc::Status& s) {
  std::string why = s.error_message();
  if (s.error_code() == grpc::StatusCode::DEADLINE_EXCEEDED) why = "no answer in time";
  return target + ": " + CodeName(s.error_code()) + (why.empty() ? "" : ": " + why);
}

std::chrono::system_clock::time_point After(double s) {
  return std::chrono::system_clock::now() +
         std::chrono::duration_cast<std::chrono::system_clock::duration>(
             std::chrono::duration<double>(s));
}

pb::StreamRequest ToRequest(const StreamOptions& o) {
  pb::StreamRequest r;
  r.set_robot_id(static_cast<std::uint32_t>(o.request.robot_id));
  r.set_camera(o.request.camera);
  for (const std::string& overlay : o.request.overlays) r.add_overlays(overlay);
  r.set_rate_hz(o.rate_hz);
  for (Encoding e : o.encodings) r.add_encodings(ToProto(e));
  r.set_max_frames(o.max_frames);
  return r;
}

// A frame message into plain data; false (with `why`) for one this version cannot use.
bool FromFrame(const pb::Frame& f, ReceivedFrame& out, std::string& why) {
  out = ReceivedFrame{};
  out.received_unix_s = UnixNow();
  out.sequence = f.sequence();
  out.capture_unix_s = static_cast<double>(f.capture_time().seconds()) +
                       static_cast<double>(f.capture_time().nanos()) * 1e-9;
  out.robot_time_s = f.robot_time_s();
  out.rate_hz = f.rate_hz();
  out.server_time_ms = f.server_time_ms();
  if (!FromProto(f.image().encoding(), &out.encoding)) {
    why = "frame " + std::to_string(f.sequence()) + ": unknown image encoding " +
          std::to_string(static_cast<int>(f.image().encoding())) + " (expected PNG or JPEG)";
    return false;
  }
  if (!FromProto(f.image().pixel_format(), &out.format)) {
    why = "frame " + std::to_string(f.sequence()) + ": unknown pixel format " +
          std::to_string(static_cast<int>(f.image().pixel_format())) +
          " (expected RGB8, GRAY8 or DEPTH16)";
    return false;
  }
  out.width = static_cast<int>(f.image().width());
  out.height = static_cast<int>(f.image().height());
  out.data = f.image().data();
  for (const pb::Detection& d : f.detections()) {
    DetectionKind kind;
    if (!FromProto(d.kind(), &kind)) {
      ++out.unknown_detections;
      continue;
    }
    out.detections.push_back(FromProto(d));
  }
  return true;
}

class GrpcStream final : public Client::Stream {
 public:
  GrpcStream(pb::Vision::Stub& stub, std::string target, const StreamOptions& o)
      : stub_(stub), target_(std::move(target)), request_(ToRequest(o)) {}
  ~GrpcStream() override {
    Cancel();
    if (reader_ && !finished_) reader_->Finish();
  }

  bool Next(ReceivedFrame& frame) override {
    if (finished_) return false;
    if (!reader_) {
      std::lock_guard<std::mutex> lock(mu_);
      if (cancelled_) return Finish("cancelled");
      reader_ = stub_.StreamFrames(&context_, request_);
    }
    pb::Frame f;
    if (!reader_->Read(&f)) {
      const grpc::Status s = reader_->Finish();
      return Finish(s.ok() ? "" : Describe(target_, s));
    }
    std::string why;
    if (!FromFrame(f, frame, why)) {
      Cancel();
      reader_->Finish();
      return Finish(target_ + ": " + why);
    }
    return true;
  }

  void Cancel() override {
    std::lock_guard<std::mutex> lock(mu_);
    cancelled_ = true;
    context_.TryCancel();
  }

  const std::string& error() const override { return error_; }

 private:
  bool Finish(std::string why) {
    finished_ = true;
    error_ = std::move(why);
    return false;
  }

  pb::Vision::Stub& stub_;
  std::string target_;
  pb::StreamRequest request_;
  grpc::ClientContext context_;
  std::unique_ptr<grpc::ClientReader<pb::Frame>> reader_;
  std::mutex mu_;
  bool cancelled_ = false;
  bool finished_ = false;
  std::string error_;
};

}  // namespace

double UnixNow() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

struct Client::Impl {
  explicit Impl(const std::string& t) : target(t) {
    QuietGrpcLogs();
    grpc::ChannelArguments args;
    args.SetMaxReceiveMessageSize(64 << 20);
    // A robot that comes back is found again within a second or so (gRPC's default backoff
    // grows to two minutes).
    args.SetInt(GRPC_ARG_INITIAL_RECONNECT_BACKOFF_MS, 250);
    args.SetInt(GRPC_ARG_MIN_RECONNECT_BACKOFF_MS, 250);
    args.SetInt(GRPC_ARG_MAX_RECONNECT_BACKOFF_MS, 1000);
    channel = grpc::CreateCustomChannel(t, grpc::InsecureChannelCredentials(), args);
    stub = pb::Vision::NewStub(channel);
  }
  std::string target;
  std::shared_ptr<grpc::Channel> channel;
  std::unique_ptr<pb::Vision::Stub> stub;
};

Client::Client(const std::string& target) : impl_(std::make_unique<Impl>(target)) {}
Client::~Client() = default;

const std::string& Client::target() const {
  return impl_->target;
}

std::vector<CameraInfo> Client::ListCameras(int robot_id, double timeout_s) {
  grpc::ClientContext context;
  context.set_deadline(After(timeout_s));
  pb::ListCamerasRequest request;
  request.set_robot_id(static_cast<std::uint32_t>(robot_id));
  pb::ListCamerasReply reply;
  const grpc::Status s = impl_->stub->ListCameras(&context, request, &reply);
  if (!s.ok()) throw RpcError(Describe(impl_->target, s), CodeName(s.error_code()));
  std::vector<CameraInfo> out;
  for (const pb::Camera& c : reply.cameras()) out.push_back(FromProto(c));
  return out;
}

ReceivedFrame Client::Grab(const StreamOptions& options, double timeout_s) {
  StreamOptions o = options;
  o.max_frames = 1;
  grpc::ClientContext context;
  context.set_deadline(After(timeout_s));
  auto reader = impl_->stub->StreamFrames(&context, ToRequest(o));
  pb::Frame f;
  const bool got = reader->Read(&f);
  if (!got) {
    const grpc::Status s = reader->Finish();
    if (s.ok()) throw RpcError(impl_->target + ": the stream ended without a frame", "OK");
    throw RpcError(Describe(impl_->target, s), CodeName(s.error_code()));
  }
  ReceivedFrame out;
  std::string why;
  const bool ok = FromFrame(f, out, why);
  context.TryCancel();
  reader->Finish();
  if (!ok) throw RpcError(impl_->target + ": " + why, "DATA_LOSS");
  return out;
}

std::unique_ptr<Client::Stream> Client::Open(const StreamOptions& options) {
  return std::make_unique<GrpcStream>(*impl_->stub, impl_->target, options);
}

}  // namespace pbs::vision
