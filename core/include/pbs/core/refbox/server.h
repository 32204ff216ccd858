// A RefBox emulator (server) speaking the league's protocol: base stations connect over TCP, get
// WELCOME with the team address the RefBox derives from their IP (the /24 rule; a second
// connection of a team gets ":1"), receive the commands it sends, and send their world states,
// which it validates and counts. Used by `pbs refbox`, the tests, the simulator's automatic
// referee and the GUI's local RefBox buttons. Runs its own background thread (Boost.Asio, hidden
// in server.cpp); every public method is thread-safe. Not the official RefBox (no GUI, no timing
// of the game): it sends what it is told.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pbs/sdk/world.h"

namespace pbs::refbox {

/// One world state received from a base station, as the emulator judged it.
struct WorldStateReport {
  std::string team;  ///< the sender's team address ("224.16.32.127", "224.16.32.127:1")
  bool valid = false;
  std::string reason;  ///< why it is invalid ("" when valid)
  std::string text;    ///< the message as received
  double time_s = 0;   ///< seconds since the server started
};

struct ServerOptions {
  std::string bind_address = "127.0.0.1";  ///< "0.0.0.0" to serve a real network
  std::uint16_t port = 28097;              ///< 0 picks a free port (tests)
  /// Called from the server's thread for every world state received. Must be thread-safe.
  std::function<void(const WorldStateReport&)> on_world_state{};
  /// Called from the server's thread when a base station connects (its team) or leaves.
  std::function<void(const std::string& team, bool connected)> on_connection{};
  /// Called from the server's thread with every message the server sends or receives (text
  /// without the NUL), for the recorder.
  std::function<void(bool incoming, const std::string& text)> on_traffic{};
};

struct ServerStats {
  std::uint64_t connections = 0;  ///< accepted so far
  std::uint64_t refused = 0;      ///< from an address outside the /24 rule
  std::uint64_t commands_sent = 0;
  std::uint64_t world_states_valid = 0;
  std::uint64_t world_states_invalid = 0;
  std::uint64_t dropped_oversize = 0;
};

/// @code
///   refbox::ServerOptions options;
///   options.port = 0;                          // any free port
///   refbox::Server server(options);
///   const auto port = server.Start();
///   server.WaitForConnections(1, 5.0);
///   server.Send(sdk::RefboxCommand::kKickoff, "224.16.32.127");
/// @endcode
class Server {
 public:
  explicit Server(ServerOptions options = {});
  ~Server();  ///< stops
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /// Binds and starts serving; returns the port (the chosen one when options.port is 0).
  /// Throws pbs::Error when the address cannot be bound.
  std::uint16_t Start();
  /// Closes every connection and the listening socket; joins the thread.
  void Stop();
  std::uint16_t port() const;

  /// Sends a command to every connected base station. `target_team` is "" for both teams or a
  /// team address; `robot_id` adds robotID.
  void Send(sdk::RefboxCommand command, const std::string& target_team,
            std::optional<int> robot_id = std::nullopt);
  /// Sends bytes exactly as given (no NUL added) to every connection: split messages, glued
  /// messages, garbage.
  void SendRaw(const std::string& bytes);
  /// Closes every base station's connection (they may reconnect).
  void DisconnectAll();

  std::size_t connection_count() const;
  /// The team address of each connection, in connection order.
  std::vector<std::string> connected_teams() const;
  /// Waits until at least `n` base stations are connected; false on timeout.
  bool WaitForConnections(std::size_t n, double timeout_s) const;
  ServerStats stats() const;

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;
};

}  // namespace pbs::refbox
