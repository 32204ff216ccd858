#include "pbs/core/refbox/protocol.h"

#include <algorithm>
#include <cctype>

#include "pbs/core/error.h"
#include "pbs/core/json.h"
#include "pbs/core/link/transport.h"
#include "pbs/core/world_json.h"

namespace pbs::refbox {

using sdk::RefboxCommand;
using sdk::TeamSide;

namespace {

bool IsBlank(std::string_view s) {
  return std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isspace(c) != 0; });
}

// Set pieces and every both-team command except START stop the game until START.
bool StopsPlay(RefboxCommand c) {
  switch (c) {
    case RefboxCommand::kStart:
    case RefboxCommand::kWelcome:
    case RefboxCommand::kRepair:
    case RefboxCommand::kRepairEnd:
    case RefboxCommand::kYellowCard:
    case RefboxCommand::kDoubleYellow:
    case RefboxCommand::kRedCard:
    case RefboxCommand::kSubstitution:
    case RefboxCommand::kIsAlive:
    case RefboxCommand::kTestmodeOn:
    case RefboxCommand::kTestmodeOff:
    case RefboxCommand::kGoal:
    case RefboxCommand::kSubgoal:
      return false;
    default:
      return true;
  }
}

}  // namespace

void Framer::Feed(std::string_view bytes, std::vector<std::string>* out) {
  while (!bytes.empty()) {
    const std::size_t nul = bytes.find('\0');
    if (nul == std::string_view::npos) {
      if (discarding_) return;
      buffer_.append(bytes);
      if (buffer_.size() > kMaxMessageBytes) {
        ++dropped_oversize_;
        buffer_.clear();
        buffer_.shrink_to_fit();
        discarding_ = true;
      }
      return;
    }
    if (discarding_) {
      discarding_ = false;
    } else if (buffer_.size() + nul > kMaxMessageBytes) {
      ++dropped_oversize_;
      buffer_.clear();
    } else {
      buffer_.append(bytes.substr(0, nul));
      if (!IsBlank(buffer_)) out->push_back(std::move(buffer_));
      buffer_.clear();
    }
    bytes.remove_prefix(nul + 1);
  }
}

void Framer::Reset() {
  buffer_.clear();
  discarding_ = false;
}

bool SameTeam(std::string_view target_team, std::string_view our_address) {
  if (our_address.empty() || target_team.substr(0, our_address.size()) != our_address) return false;
  std::string_view rest = target_team.substr(our_address.size());
  if (rest.empty()) return true;
  if (rest.size() < 2 || rest[0] != ':') return false;
  return std::all_of(rest.begin() + 1, rest.end(),
                     [](unsigned char c) { return std::isdigit(c) != 0; });
}

std::optional<RefboxEvent> Parser::Reject(const std::string& why) {
  ++rejected_;
  last_error_ = "RefBox message " + std::to_string(accepted_ + rejected_) + ": " + why;
  return std::nullopt;
}

std::optional<RefboxEvent> Parser::Parse(const std::string& text) {
  // Strict: a key twice ({"command": "STOP", "command": "START"}) is refused, not "last wins",
  // and nesting is bounded like every document PBS reads.
  Json j;
  JsonParseError error;
  if (!TryParseJson(text, j, &error)) {
    if (error.kind == JsonParseError::Kind::kDuplicateKey)
      return Reject(error.pointer + ": " + error.message);
    std::string shown = text.substr(0, 40);
    for (char& c : shown)
      if (!std::isprint(static_cast<unsigned char>(c))) c = '?';
    if (error.kind == JsonParseError::Kind::kDepth || error.kind == JsonParseError::Kind::kTooLarge)
      return Reject(error.message);
    return Reject("not JSON: '" + shown + (text.size() > 40 ? "...'" : "'"));
  }
  if (!j.is_object()) return Reject("expected a JSON object, got " + JsonTypeName(j));
  const auto command_it = j.find("command");
  if (command_it == j.end()) return Reject("missing 'command'");
  if (!command_it->is_string())
    return Reject("'command' must be a string, got " + JsonTypeName(*command_it));
  const auto target_it = j.find("targetTeam");
  if (target_it == j.end()) return Reject("missing 'targetTeam'");
  if (!target_it->is_string())
    return Reject("'targetTeam' must be a string, got " + JsonTypeName(*target_it));
  const std::string name = command_it->get<std::string>();
  const auto command = RefboxCommandFromString(name);
  if (!command) return Reject("unknown command '" + name + "'" + DidYouMean(name, CommandNames()));

  RefboxEvent event;
  event.command = *command;
  event.target_team = target_it->get<std::string>();
  event.raw = text;
  const auto robot_it = j.find("robotID");
  if (robot_it != j.end()) {
    if (!robot_it->is_number_integer())
      return Reject(name + ": 'robotID' must be an integer 1..99, got " + JsonTypeName(*robot_it));
    const auto id = robot_it->get<std::int64_t>();
    if (id < 1 || id > 99)
      return Reject(name + ": 'robotID' " + std::to_string(id) + " is outside 1..99");
    event.robot_id = static_cast<int>(id);
  } else if (*command == RefboxCommand::kSubstitution || *command == RefboxCommand::kIsAlive) {
    return Reject(name + " without 'robotID'");
  }
  if (!IsTeamCommand(*command) || event.target_team.empty())
    event.team = TeamSide::kBoth;
  else
    event.team = std::any_of(our_addresses_.begin(), our_addresses_.end(),
                             [&](const std::string& a) { return SameTeam(event.target_team, a); })
                     ? TeamSide::kOurs
                     : TeamSide::kTheirs;
  ++accepted_;
  return event;
}

void RefboxState::Apply(const RefboxEvent& e) {
  ++events;
  last_command = e.command;
  last_team = e.team;
  const bool ours = e.team == TeamSide::kOurs, theirs = e.team == TeamSide::kTheirs;
  if (StopsPlay(e.command)) playing = false;
  switch (e.command) {
    case RefboxCommand::kStart:
      playing = true;
      break;
    case RefboxCommand::kFirstHalf:
      half = 1;
      half_time = false;
      break;
    case RefboxCommand::kSecondHalf:
      half = 2;
      half_time = false;
      break;
    case RefboxCommand::kFirstHalfOvertime:
      half = 3;
      half_time = false;
      break;
    case RefboxCommand::kSecondHalfOvertime:
      half = 4;
      half_time = false;
      break;
    case RefboxCommand::kHalfTime:
      half_time = true;
      break;
    case RefboxCommand::kEndGame:
    case RefboxCommand::kGameOver:
      game_over = true;
      break;
    case RefboxCommand::kReset: {
      const std::uint64_t n = events;
      const std::string welcome = welcome_target;
      *this = RefboxState{};
      events = n;
      welcome_target = welcome;
      last_command = e.command;
      break;
    }
    case RefboxCommand::kWelcome:
      welcome_target = e.target_team;
      break;
    case RefboxCommand::kGoal:
      if (ours) ++score_ours;
      if (theirs) ++score_theirs;
      break;
    case RefboxCommand::kSubgoal:
      if (ours && score_ours > 0) --score_ours;
      if (theirs && score_theirs > 0) --score_theirs;
      break;
    case RefboxCommand::kRepair:
      if (ours) ++repairs_ours;
      if (theirs) ++repairs_theirs;
      break;
    case RefboxCommand::kYellowCard:
      if (ours) ++yellow_ours;
      if (theirs) ++yellow_theirs;
      break;
    case RefboxCommand::kDoubleYellow:
      if (ours) ++double_yellow_ours;
      if (theirs) ++double_yellow_theirs;
      break;
    case RefboxCommand::kRedCard:
      if (ours) ++red_ours;
      if (theirs) ++red_theirs;
      break;
    case RefboxCommand::kTestmodeOn:
      test_mode = true;
      break;
    case RefboxCommand::kTestmodeOff:
      test_mode = false;
      break;
    default:
      break;
  }
}

sdk::GameState RefboxState::ToGameState() const {
  sdk::GameState g;
  if (last_command) g.command = *last_command;
  g.team = last_team;
  g.score_ours = score_ours;
  g.score_theirs = score_theirs;
  return g;
}

std::vector<std::string> CommandNames() {
  std::vector<std::string> names;
  for (int i = 0; i <= static_cast<int>(RefboxCommand::kTestmodeOff); ++i)
    names.push_back(ToString(static_cast<RefboxCommand>(i)));
  return names;
}

std::string CommandMessage(RefboxCommand command, std::string_view target_team,
                           std::optional<int> robot_id) {
  Json j = Json::object();
  j["command"] = ToString(command);
  j["targetTeam"] = std::string(target_team);
  if (robot_id) j["robotID"] = *robot_id;
  return j.dump();
}

std::string TeamAddressForPeer(std::string_view ip) {
  // Parsed strictly (sscanf's %d is undefined past int, and took "300.1.2.3").
  const auto address = link::ParseIpv4(ip);
  if (!address) return "";
  const unsigned a = *address >> 24, b = (*address >> 16) & 255, c = (*address >> 8) & 255;
  if (a == 127 && b == 0 && c == 0) return kLoopbackTeam;
  if (a == 172 && b == 16) return "224.16.32." + std::to_string(c);
  return "";
}

}  // namespace pbs::refbox
