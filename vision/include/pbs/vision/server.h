// The vision service's gRPC server (vision/proto/pbs/vision/v1/vision.proto, docs/vision.md):
// serves any CameraProvider on one or more addresses. Each stream runs on a thread of gRPC's
// own pool: it waits for the provider's next moment at the asked rate, captures (the simulator
// renders then, not before), encodes and writes; nothing is captured for a stream nobody asked
// for. Requests are checked before the first frame (CheckRequest). Not for robots' own code:
// a robot implements the .proto in whatever language it likes; this is the simulator's side.
//
// @code
//   pbs::vision::ServerOptions o;
//   o.listen = {"127.0.0.1:0"};                 // 0: a free port
//   pbs::vision::Server server(cameras, o);     // serving from here on
//   const int port = server.ports()[0];
// @endcode
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "pbs/vision/camera.h"
#include "pbs/vision/image_codec.h"

namespace pbs::vision {

struct ServerOptions {
  std::vector<std::string> listen;  ///< "HOST:PORT" each; port 0 picks a free one
  EncodeOptions encode;
};

class Server {
 public:
  /// Starts serving `provider`, which must outlive the server. Throws pbs::Error naming an
  /// address it cannot listen on.
  Server(CameraProvider& provider, const ServerOptions& options);
  /// Stop().
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /// The ports bound, in the order of ServerOptions::listen (a port 0 resolved).
  const std::vector<int>& ports() const;
  /// Ends every open stream (the client sees UNAVAILABLE) and stops listening. Idempotent.
  void Stop();

  /// Frames written so far, over every stream (thread-safe).
  std::uint64_t frames_sent() const;
  /// Streams open now (thread-safe).
  int open_streams() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pbs::vision
