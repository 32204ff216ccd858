// Datagram transports of the robot link: real UDP sockets (Boost.Asio, kept out of this header),
// an in-memory network for the in-process simulator and tests (same bytes, same codecs, no
// kernel), and a fault-injection wrapper (loss, duplication, reordering, delay, corruption from a
// seeded RNG) around either. Everything is non-blocking, to suit a tick loop. Not for codecs or
// robot identity: RobotLink does that on top.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "pbs/core/link/clock.h"

namespace pbs::link {

/// An IPv4 address and UDP port (host byte order).
struct Endpoint {
  std::uint32_t address = 0;
  std::uint16_t port = 0;
  friend bool operator==(const Endpoint&, const Endpoint&) = default;
  friend auto operator<=>(const Endpoint&, const Endpoint&) = default;
  /// "127.0.0.1:21010".
  std::string ToString() const;
};

/// Dotted-quad IPv4 ("172.16.49.11"); nullopt for anything else (no host names: no DNS).
std::optional<std::uint32_t> ParseIpv4(std::string_view text);
std::string FormatIpv4(std::uint32_t address);
/// True for 127.0.0.0/8.
inline bool IsLoopback(std::uint32_t address) {
  return (address >> 24) == 127;
}

struct Datagram {
  std::vector<std::uint8_t> bytes;
  Endpoint from;
};

/// One bound datagram socket.
class DatagramSocket {
 public:
  virtual ~DatagramSocket() = default;
  /// Where it is bound (the real port when bound to port 0).
  virtual Endpoint local() const = 0;
  /// The next datagram that has arrived, without waiting; false when none.
  virtual bool Receive(Datagram& out) = 0;
  /// Sends one datagram; false when the transport refused it (counted by the caller).
  virtual bool SendTo(std::span<const std::uint8_t> bytes, const Endpoint& to) = 0;
};

/// Where sockets come from.
class Network {
 public:
  virtual ~Network() = default;
  /// A socket bound to `local` (port 0: any free port). Throws pbs::Error naming the endpoint.
  virtual std::unique_ptr<DatagramSocket> Open(const Endpoint& local) = 0;
  /// Waits up to `timeout_s` for a socket of this network to have something to read; true when
  /// one has. Lets a loop sleep until a packet or its next tick, whichever comes first.
  virtual bool Wait(double timeout_s) = 0;
};

/// Real UDP over the operating system (Boost.Asio in udp_transport.cpp).
class UdpNetwork final : public Network {
 public:
  /// The receive buffer every socket asks for: Linux doubles it to 4 MiB of accounting, about
  /// 5,500 small datagrams (~750 bytes each), half a second of a 10,000 datagrams/s flood
  /// (docs/network.md). Linux caps the request at net.core.rmem_max (212,992 unless raised).
  static constexpr int kReceiveBufferBytes = 2 * 1024 * 1024;

  /// With `loopback_only`, sending to anything outside 127.0.0.0/8 throws: what tests and
  /// benchmarks use, so that no packet ever leaves the machine. `receive_buffer_bytes` 0 keeps
  /// the system's default (for measurements).
  explicit UdpNetwork(bool loopback_only = false, int receive_buffer_bytes = kReceiveBufferBytes);
  /// The receive buffer the kernel gave the last socket opened, in the unit it is asked in
  /// (Boost.Asio halves the doubled figure Linux reports): at most net.core.rmem_max.
  int granted_receive_buffer_bytes() const;
  ~UdpNetwork() override;
  std::unique_ptr<DatagramSocket> Open(const Endpoint& local) override;
  bool Wait(double timeout_s) override;

  struct Impl;

 private:
  std::shared_ptr<Impl> impl_;  // shared with its sockets, which may outlive the network
};

/// Datagrams between sockets in one process: an endpoint map, queues, no kernel. Any address is
/// allowed (127.0.0.2 stands for a stray sender). Single-threaded.
class MemoryNetwork final : public Network {
 public:
  MemoryNetwork();
  ~MemoryNetwork() override;
  std::unique_ptr<DatagramSocket> Open(const Endpoint& local) override;
  bool Wait(double timeout_s) override;
  /// Datagrams sent to an endpoint no socket is bound to (UDP drops them too).
  std::uint64_t undeliverable() const { return undeliverable_; }

  class Socket;

 private:
  friend class Socket;
  std::map<Endpoint, Socket*> bound_;
  std::uint16_t next_port_ = 49152;
  std::uint64_t undeliverable_ = 0;
};

/// What the fault layer does to each datagram a wrapped socket receives.
struct FaultConfig {
  double loss = 0;               ///< probability a datagram vanishes
  double duplicate = 0;          ///< probability it arrives twice
  double reorder = 0;            ///< probability it is held back by reorder_delay_s
  double corrupt = 0;            ///< probability one byte is changed or the tail cut off
  double delay_s = 0;            ///< added to every datagram
  double reorder_delay_s = 0.1;  ///< extra delay of a reordered datagram
};

struct FaultCounts {
  std::uint64_t passed = 0;
  std::uint64_t lost = 0;
  std::uint64_t duplicated = 0;
  std::uint64_t reordered = 0;
  std::uint64_t corrupted = 0;
};

/// Wraps another network: every socket it opens applies FaultConfig to what it receives, with a
/// RNG per socket seeded from `seed` and the socket's opening order (the same seed and arrivals
/// give the same faults) and the given clock for delays.
class FaultyNetwork final : public Network {
 public:
  FaultyNetwork(Network& inner, FaultConfig faults, std::uint64_t seed, Clock clock);
  ~FaultyNetwork() override;
  std::unique_ptr<DatagramSocket> Open(const Endpoint& local) override;
  bool Wait(double timeout_s) override;
  const FaultCounts& counts() const { return counts_; }
  const FaultConfig& faults() const { return faults_; }

  class Socket;

 private:
  friend class Socket;
  Network& inner_;
  FaultConfig faults_;
  std::uint64_t seed_;
  std::uint64_t opened_ = 0;
  Clock clock_;
  FaultCounts counts_;
  std::vector<Socket*> sockets_;
};

}  // namespace pbs::link
