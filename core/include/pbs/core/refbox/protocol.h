// The MSL RefBox protocol (version 2.x, protocols/msl-refbox.md) without sockets: splitting the
// byte stream into NUL-terminated messages, turning each RefBox message into a RefboxEvent
// relative to our team, and the small RefboxState the strategy's game-state machine reads.
// Bad input is counted and described, never thrown: a RefBox that sends garbage must not stop a
// match. Not for TCP (refbox/client.h, refbox/server.h) nor for the world state we send back
// (refbox/world_state.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pbs/sdk/world.h"

namespace pbs::refbox {

/// Messages longer than this without a NUL are garbage (protocols/msl-refbox.md).
inline constexpr std::size_t kMaxMessageBytes = 100000;
/// The RefBox's TCP port.
inline constexpr std::uint16_t kDefaultPort = 28097;
/// The team address of a base station on loopback (127.0.0.x -> 224.16.32.127).
inline constexpr const char* kLoopbackTeam = "224.16.32.127";

/// Splits a byte stream into NUL-terminated messages, whatever the read boundaries.
///
/// @code
///   Framer framer;
///   std::vector<std::string> messages;
///   framer.Feed(bytes_from_socket, &messages);  // 0, 1 or many complete messages
/// @endcode
class Framer {
 public:
  /// Appends `bytes` and moves every complete message (without its NUL) to `out`. A message that
  /// grows past kMaxMessageBytes without a NUL is dropped (counted); the bytes up to its NUL, when
  /// it comes, are discarded with it, so the next message is read whole. Frames holding only
  /// whitespace (keep-alives) are skipped.
  void Feed(std::string_view bytes, std::vector<std::string>* out);
  /// Forgets a partial message (after a reconnection).
  void Reset();

  std::size_t buffered_bytes() const { return buffer_.size(); }
  /// How many oversize messages were dropped.
  std::uint64_t dropped_oversize() const { return dropped_oversize_; }

 private:
  std::string buffer_;
  bool discarding_ = false;  // inside an oversize message, until its NUL
  std::uint64_t dropped_oversize_ = 0;
};

/// One RefBox message, seen from our team.
struct RefboxEvent {
  sdk::RefboxCommand command = sdk::RefboxCommand::kStop;
  /// kBoth for the both-team commands and for targetTeam ""; kOurs when targetTeam is our address
  /// (or it with a ":N" connection suffix); kTheirs for any other address.
  sdk::TeamSide team = sdk::TeamSide::kBoth;
  std::optional<int> robot_id;  ///< robotID (1..99) of SUBSTITUTION, IS_ALIVE, or when given
  std::string target_team;      ///< targetTeam as received
  std::string raw;              ///< the message text as received
};

/// "224.16.32.49" and "224.16.32.49:1" name the same team.
bool SameTeam(std::string_view target_team, std::string_view our_address);

/// Turns message texts into events; counts and describes the ones it refuses.
class Parser {
 public:
  /// `our_address` is our team's multicast address, e.g. "224.16.32.49".
  explicit Parser(std::string our_address = kLoopbackTeam)
      : our_address_(our_address), our_addresses_{std::move(our_address)} {}
  /// Every targetTeam that means us (the seed base station takes several, refBox.py myIPs); the
  /// first is our_address(). An empty list is taken as {kLoopbackTeam}.
  explicit Parser(std::vector<std::string> our_addresses)
      : our_address_(our_addresses.empty() ? kLoopbackTeam : our_addresses.front()),
        our_addresses_(our_addresses.empty() ? std::vector<std::string>{kLoopbackTeam}
                                             : std::move(our_addresses)) {}

  /// The event of one message, or nullopt (counted in rejected(), described in last_error())
  /// when it is not JSON, misses command or targetTeam, has a wrong type or an unknown command.
  std::optional<RefboxEvent> Parse(const std::string& text);

  const std::string& our_address() const { return our_address_; }
  const std::vector<std::string>& our_addresses() const { return our_addresses_; }
  std::uint64_t accepted() const { return accepted_; }
  std::uint64_t rejected() const { return rejected_; }
  /// "RefBox message 3: unknown command 'KIKOFF' (did you mean 'KICKOFF'?)"; "" when none.
  const std::string& last_error() const { return last_error_; }

 private:
  std::optional<RefboxEvent> Reject(const std::string& why);

  std::string our_address_;
  std::vector<std::string> our_addresses_;
  std::uint64_t accepted_ = 0, rejected_ = 0;
  std::string last_error_;
};

/// What the RefBox has told us so far: the input of the strategy's game-state machine.
struct RefboxState {
  std::optional<sdk::RefboxCommand> last_command;  ///< none before the first message
  sdk::TeamSide last_team = sdk::TeamSide::kBoth;
  int score_ours = 0, score_theirs = 0;  ///< GOAL adds one, SUBGOAL takes one away (not below 0)
  /// 0 before the game, 1 and 2 the halves, 3 and 4 the halves of overtime.
  int half = 0;
  bool half_time = false;
  bool game_over = false;  ///< END_GAME or GAMEOVER
  /// True after START, until STOP or any other command that stops play (set pieces wait for
  /// START, halves and RESET stop); REPAIR, cards, WELCOME, IS_ALIVE and SUBSTITUTION leave it.
  bool playing = false;
  bool test_mode = false;
  int repairs_ours = 0, repairs_theirs = 0;  ///< REPAIR commands so far
  int yellow_ours = 0, yellow_theirs = 0, double_yellow_ours = 0, double_yellow_theirs = 0;
  int red_ours = 0, red_theirs = 0;
  std::string welcome_target;  ///< targetTeam of the last WELCOME (how the RefBox knows us)
  std::uint64_t events = 0;

  /// Updates the state with one event (in arrival order).
  void Apply(const RefboxEvent& event);
  /// The game state of the world model: last command, its team, the score.
  sdk::GameState ToGameState() const;
};

/// Every command name of the protocol, as sent ("START", ..., "TESTMODE_OFF").
std::vector<std::string> CommandNames();

/// The JSON text of a RefBox -> base station message (no NUL).
std::string CommandMessage(sdk::RefboxCommand command, std::string_view target_team,
                           std::optional<int> robot_id = std::nullopt);

/// The RefBox's /24 rule: "127.0.0.x" -> "224.16.32.127", "172.16.N.x" -> "224.16.32.N";
/// "" for any other address (the RefBox refuses it).
std::string TeamAddressForPeer(std::string_view ipv4);

}  // namespace pbs::refbox
