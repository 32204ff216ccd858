#include "proto_convert.h"

#include <grpc/support/log.h>

#include <cstdlib>
#include <mutex>

namespace pbs::vision {

pb::PixelFormat ToProto(PixelFormat f) {
  switch (f) {
    case PixelFormat::kRgb8:
      return pb::RGB8;
    case PixelFormat::kGray8:
      return pb::GRAY8;
    case PixelFormat::kDepth16:
      return pb::DEPTH16;
  }
  return pb::PIXEL_FORMAT_UNSPECIFIED;
}

pb::Encoding ToProto(Encoding e) {
  return e == Encoding::kPng ? pb::PNG : pb::JPEG;
}

pb::Detection::Kind ToProto(DetectionKind k) {
  switch (k) {
    case DetectionKind::kBall:
      return pb::Detection::BALL;
    case DetectionKind::kTeammate:
      return pb::Detection::TEAMMATE;
    case DetectionKind::kOpponent:
      return pb::Detection::OPPONENT;
    case DetectionKind::kLine:
      return pb::Detection::LINE;
    case DetectionKind::kObstacle:
      return pb::Detection::OBSTACLE;
  }
  return pb::Detection::KIND_UNSPECIFIED;
}

void ToProto(const CameraInfo& c, pb::Camera* out) {
  out->set_name(c.name);
  out->set_description(c.description);
  out->set_width(static_cast<std::uint32_t>(c.width));
  out->set_height(static_cast<std::uint32_t>(c.height));
  out->set_pixel_format(ToProto(c.format));
  out->set_max_rate_hz(c.max_rate_hz);
  for (const OverlayInfo& o : c.overlays) {
    pb::Overlay* po = out->add_overlays();
    po->set_name(o.name);
    po->set_description(o.description);
  }
  for (Encoding e : c.encodings.empty() ? EncodingsFor(c.format) : c.encodings)
    out->add_encodings(ToProto(e));
  out->set_depth_unit_m(c.depth_unit_m);
  out->set_min_depth_m(c.min_depth_m);
  out->set_max_depth_m(c.max_depth_m);
}

void ToProto(const Detection& d, pb::Detection* out) {
  out->set_kind(ToProto(d.kind));
  out->set_confidence(static_cast<float>(d.confidence));
  pb::Box* b = out->mutable_box();
  b->set_x(static_cast<float>(d.x_px));
  b->set_y(static_cast<float>(d.y_px));
  b->set_width(static_cast<float>(d.width_px));
  b->set_height(static_cast<float>(d.height_px));
  out->set_has_position(d.has_position);
  out->set_x_m(static_cast<float>(d.x_m));
  out->set_y_m(static_cast<float>(d.y_m));
}

bool FromProto(pb::PixelFormat f, PixelFormat* out) {
  switch (f) {
    case pb::RGB8:
      *out = PixelFormat::kRgb8;
      return true;
    case pb::GRAY8:
      *out = PixelFormat::kGray8;
      return true;
    case pb::DEPTH16:
      *out = PixelFormat::kDepth16;
      return true;
    default:
      return false;
  }
}

bool FromProto(pb::Encoding e, Encoding* out) {
  if (e == pb::PNG) *out = Encoding::kPng;
  if (e == pb::JPEG) *out = Encoding::kJpeg;
  return e == pb::PNG || e == pb::JPEG;
}

bool FromProto(pb::Detection::Kind k, DetectionKind* out) {
  switch (k) {
    case pb::Detection::BALL:
      *out = DetectionKind::kBall;
      return true;
    case pb::Detection::TEAMMATE:
      *out = DetectionKind::kTeammate;
      return true;
    case pb::Detection::OPPONENT:
      *out = DetectionKind::kOpponent;
      return true;
    case pb::Detection::LINE:
      *out = DetectionKind::kLine;
      return true;
    case pb::Detection::OBSTACLE:
      *out = DetectionKind::kObstacle;
      return true;
    default:
      return false;
  }
}

CameraInfo FromProto(const pb::Camera& c) {
  CameraInfo out;
  out.name = c.name();
  out.description = c.description();
  out.width = static_cast<int>(c.width());
  out.height = static_cast<int>(c.height());
  if (!FromProto(c.pixel_format(), &out.format)) out.format = PixelFormat::kRgb8;
  out.max_rate_hz = c.max_rate_hz();
  for (const pb::Overlay& o : c.overlays()) out.overlays.push_back({o.name(), o.description()});
  for (int e : c.encodings()) {
    Encoding enc;
    if (FromProto(static_cast<pb::Encoding>(e), &enc)) out.encodings.push_back(enc);
  }
  out.depth_unit_m = c.depth_unit_m();
  out.min_depth_m = c.min_depth_m();
  out.max_depth_m = c.max_depth_m();
  return out;
}

Detection FromProto(const pb::Detection& d) {
  Detection out;
  if (!FromProto(d.kind(), &out.kind)) out.kind = DetectionKind::kObstacle;
  out.confidence = d.confidence();
  out.x_px = d.box().x();
  out.y_px = d.box().y();
  out.width_px = d.box().width();
  out.height_px = d.box().height();
  out.has_position = d.has_position();
  out.x_m = d.x_m();
  out.y_m = d.y_m();
  return out;
}

namespace {
void DropLog(gpr_log_func_args*) {}
}  // namespace

void QuietGrpcLogs() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (!std::getenv("GRPC_VERBOSITY")) gpr_set_log_function(DropLog);
  });
}

}  // namespace pbs::vision
