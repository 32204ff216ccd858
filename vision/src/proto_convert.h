// The plain types of pbs/vision/camera.h to and from their generated protobuf messages. Private
// to pbs::vision: only the server's and the client's translation units include the generated
// headers.
#pragma once

#include <string>

#include "pbs/vision/camera.h"
#include "pbs/vision/v1/vision.pb.h"

namespace pbs::vision {

namespace pb = ::pbs::vision::v1;

pb::PixelFormat ToProto(PixelFormat f);
pb::Encoding ToProto(Encoding e);
pb::Detection::Kind ToProto(DetectionKind k);
void ToProto(const CameraInfo& c, pb::Camera* out);
void ToProto(const Detection& d, pb::Detection* out);

/// False for a value this version does not know (a newer peer's): the caller says so.
bool FromProto(pb::PixelFormat f, PixelFormat* out);
bool FromProto(pb::Encoding e, Encoding* out);
bool FromProto(pb::Detection::Kind k, DetectionKind* out);
CameraInfo FromProto(const pb::Camera& c);
Detection FromProto(const pb::Detection& d);

/// Installs (once) a gRPC log function that drops gRPC's own log lines, unless GRPC_VERBOSITY
/// is set: every failure reaches the user as a status with its message, once.
void QuietGrpcLogs();

}  // namespace pbs::vision
