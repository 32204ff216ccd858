// `backend` plugins: where the robots' reports come from and where commands go (UDP to real
// robots, or the in-process simulator). Bytes cross the boundary in the codec's format, so every
// backend is recorded and replayed alike. Not for decoding: the robot link in core does that.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "pbs/sdk/plugin.h"

namespace pbs::sdk {

/// One datagram, as bytes, with the robot it belongs to and when it arrived.
struct Datagram {
  int robot_id = 0;
  double time_s = 0;
  std::vector<std::uint8_t> bytes;
};

/// A running backend. Poll() hands over what arrived since the last call; Send() queues bytes
/// for one robot. Advance() moves a simulated backend's clock (real backends ignore it).
class PBS_SDK_API BackendSession {
 public:
  virtual ~BackendSession() = default;
  virtual void Poll(std::vector<Datagram>& out) = 0;
  virtual void Send(int robot_id, const std::vector<std::uint8_t>& bytes) = 0;
  virtual void Advance(double dt_s) { (void)dt_s; }
  virtual double Now() const = 0;
};

class PBS_SDK_API Backend : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::kBackend;
  /// Opens a session; `options_json` is the backend's section of the network config, as text.
  virtual std::unique_ptr<BackendSession> Open(const std::string& options_json,
                                               const Params& params) const = 0;
};

}  // namespace pbs::sdk
