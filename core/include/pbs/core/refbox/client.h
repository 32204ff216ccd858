// The base station's RefBox client: a TCP connection to the RefBox (or the emulator) that turns
// its messages into RefboxEvents, keeps the RefboxState, reconnects with back-off when the
// connection drops, and sends our world state back on a fixed schedule (>= 10 Hz).
//
// Threading: the client runs its own background thread (Boost.Asio, hidden in client.cpp); every
// public method is thread-safe. The strategy tick polls: TakeEvents() hands over the events that
// arrived since the last call, in arrival order, and SetWorldState() leaves the latest world state
// for the next send. Not for the protocol's rules (refbox/protocol.h) nor for the emulator.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "pbs/core/refbox/protocol.h"
#include "pbs/core/refbox/world_state.h"

namespace pbs::refbox {

/// kSilent: the TCP connection is up but the RefBox has not sent a byte on it for
/// ClientOptions::silent_after_s since it opened (a RefBox greets a base station with WELCOME at
/// once): something is listening on the port, but not a RefBox that talks to us.
enum class ConnectionState { kDisconnected, kConnecting, kConnected, kSilent };
/// "disconnected", "connecting", "connected" or "silent".
const char* ToString(ConnectionState state);

struct ClientOptions {
  std::string host = "127.0.0.1";  ///< an address or a host name
  std::uint16_t port = kDefaultPort;
  std::string team_address = kLoopbackTeam;  ///< our multicast address, e.g. "224.16.32.49"
  /// Every targetTeam that means us (NetworkConfig::TeamAddresses); empty: {team_address}.
  std::vector<std::string> team_addresses{};
  /// A connection the RefBox has said nothing on for this long is shown as silent.
  double silent_after_s = 2.0;
  double reconnect_initial_s = 0.1;  ///< first wait after a failed or lost connection
  double reconnect_max_s = 2.0;      ///< the wait doubles up to this
  /// 12.5 Hz: the protocol asks for 10 Hz or more; the margin absorbs timer jitter.
  double world_state_period_s = 0.08;
  /// Called from the client's thread with every message in (incoming = true) and out, text
  /// without the NUL: the recorder's hook. Must be cheap and thread-safe.
  std::function<void(bool incoming, std::string_view text)> on_traffic{};
};

/// Reads the `--refbox HOST:PORT` flag ("172.16.1.2:28097", "localhost", ":28097") into
/// options.host and options.port; the port defaults to 28097. Throws pbs::UsageError
/// "--refbox expects HOST:PORT, got 'x'".
void ParseRefboxAddress(const std::string& host_port, ClientOptions* options);

struct ClientStats {
  std::uint64_t messages_received = 0;  ///< whole messages, valid or not
  std::uint64_t rejected = 0;           ///< not JSON, missing fields, unknown command
  std::uint64_t bytes_received = 0;     ///< on every connection so far
  std::uint64_t dropped_oversize = 0;   ///< > 100,000 bytes without a NUL
  std::uint64_t world_states_sent = 0;
  std::uint64_t world_states_skipped = 0;  ///< not sent because the previous one was still queued
  std::uint64_t connections = 0;           ///< successful connects so far
  std::uint64_t failed_connects = 0;
  double reconnect_wait_s = 0;  ///< the back-off the next failure would wait
  std::string last_error;       ///< the last rejected message's reason or socket error
};

/// @code
///   refbox::ClientOptions options;
///   options.host = "172.16.1.2";
///   options.team_address = "224.16.32.49";
///   refbox::Client client(options);
///   client.Start();
///   for (;;) {                                   // every strategy tick
///     for (const auto& event : client.TakeEvents()) game_state.Apply(event);
///     client.SetWorldState(input);
///   }
/// @endcode
class Client {
 public:
  explicit Client(ClientOptions options = {});
  ~Client();  ///< stops the thread and closes the connection
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;

  /// Starts connecting (in the background); returns at once.
  void Start();
  /// Closes the connection and joins the thread. Start() may be called again.
  void Stop();

  ConnectionState connection() const;
  /// The events received since the last call, oldest first.
  std::vector<RefboxEvent> TakeEvents();
  /// Waits until at least one event is pending or the timeout passes; true if one is.
  bool WaitForEvent(double timeout_s);
  RefboxState state() const;
  ClientStats stats() const;
  /// The world state the next sends carry (its ageMs grows from now on until replaced).
  void SetWorldState(const WorldStateInput& input, double age_ms = 0);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pbs::refbox
