// The RefBox client against the emulator over real TCP on loopback (an ephemeral port).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <mutex>
#include <thread>

#include "link_test_util.h"
#include "pbs/core/error.h"
#include "pbs/core/json.h"
#include "pbs/core/refbox/client.h"
#include "pbs/core/refbox/server.h"
#include "pbs/core/world_json.h"
#include "test_util.h"

namespace pbs::refbox {
namespace {

using sdk::RefboxCommand;
using sdk::TeamSide;
using namespace std::chrono_literals;

constexpr double kTimeoutS = 5.0;

// Collects events until `n` have arrived or the timeout passed.
std::vector<RefboxEvent> Collect(Client& client, std::size_t n, double timeout_s = kTimeoutS) {
  std::vector<RefboxEvent> all;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (all.size() < n && std::chrono::steady_clock::now() < until) {
    client.WaitForEvent(0.05);
    for (auto& e : client.TakeEvents()) all.push_back(std::move(e));
  }
  return all;
}

template <typename Pred>
bool Eventually(Pred pred, double timeout_s = kTimeoutS) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!pred()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(5ms);
  }
  return true;
}

ServerOptions Ephemeral() {
  ServerOptions o;
  o.port = 0;
  return o;
}

ClientOptions FastClient(std::uint16_t port) {
  ClientOptions o;
  o.port = port;
  o.reconnect_initial_s = 0.05;
  o.reconnect_max_s = 0.2;
  return o;
}

struct RefboxTcp : ::testing::Test {
  void SetUp() override {
    ServerOptions so;
    so.port = 0;
    so.on_world_state = [this](const WorldStateReport& r) {
      std::lock_guard lock(mu);
      reports.push_back(r);
    };
    server = std::make_unique<Server>(so);
    port = server->Start();
    client = std::make_unique<Client>(FastClient(port));
    client->Start();
    ASSERT_TRUE(server->WaitForConnections(1, kTimeoutS));
    const auto welcome = Collect(*client, 1);
    ASSERT_EQ(welcome.size(), 1u);
    EXPECT_EQ(welcome[0].command, RefboxCommand::kWelcome);
    EXPECT_EQ(welcome[0].target_team, "224.16.32.127");
    EXPECT_EQ(welcome[0].team, TeamSide::kOurs);
  }
  void TearDown() override {
    client->Stop();
    server->Stop();
  }
  // Declared before the server: its thread writes here until it is stopped.
  std::mutex mu;
  std::vector<WorldStateReport> reports;
  std::unique_ptr<Server> server;
  std::unique_ptr<Client> client;
  std::uint16_t port = 0;
};

TEST_F(RefboxTcp, EveryCommandReachesTheEventStreamWithTheRightTeam) {
  struct Expect {
    RefboxCommand command;
    TeamSide team;
    std::optional<int> robot;
  };
  std::vector<Expect> expected;
  for (int i = 0; i <= static_cast<int>(RefboxCommand::kTestmodeOff); ++i) {
    const auto c = static_cast<RefboxCommand>(i);
    const bool robot = c == RefboxCommand::kSubstitution || c == RefboxCommand::kIsAlive;
    const std::optional<int> id = robot ? std::optional<int>(i % 5 + 1) : std::nullopt;
    if (!IsTeamCommand(c)) {
      server->Send(c, "");
      expected.push_back({c, TeamSide::kBoth, std::nullopt});
      continue;
    }
    server->Send(c, "224.16.32.127", id);
    expected.push_back({c, TeamSide::kOurs, id});
    server->Send(c, "224.16.32.5", id);  // the opponent's: their kickoff, their goal
    expected.push_back({c, TeamSide::kTheirs, id});
  }
  const auto got = Collect(*client, expected.size());
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].command, expected[i].command) << i;
    EXPECT_EQ(got[i].team, expected[i].team) << pbs::ToString(got[i].command);
    EXPECT_EQ(got[i].robot_id, expected[i].robot) << pbs::ToString(got[i].command);
  }
  const RefboxState s = client->state();
  EXPECT_EQ(s.score_ours, 0);  // GOAL then SUBGOAL for each team
  EXPECT_EQ(s.repairs_ours, 1);
  EXPECT_EQ(s.repairs_theirs, 1);
  EXPECT_EQ(client->stats().rejected, 0u);
}

TEST_F(RefboxTcp, SplitGluedPrettyAndCompactMessages) {
  const std::string nul(1, '\0');
  // One message in three reads (TCP_NODELAY and pauses make separate segments).
  server->SendRaw("{\"command\": \"KICK");
  std::this_thread::sleep_for(30ms);
  server->SendRaw("OFF\", \"targetTe");
  std::this_thread::sleep_for(30ms);
  server->SendRaw("am\": \"224.16.32.127\"}" + nul);
  // Three glued into one write, one of them pretty-printed, one with its keys reordered.
  server->SendRaw(R"({"command":"START","targetTeam":""})" + nul +
                  "{\n    \"command\": \"GOAL\",\n    \"targetTeam\": \"224.16.32.9\"\n}\n" + nul +
                  R"({"targetTeam":"224.16.32.127","robotID":2,"command":"IS_ALIVE"})" + nul);
  const auto got = Collect(*client, 4);
  ASSERT_EQ(got.size(), 4u);
  EXPECT_EQ(got[0].command, RefboxCommand::kKickoff);
  EXPECT_EQ(got[0].team, TeamSide::kOurs);
  EXPECT_EQ(got[1].command, RefboxCommand::kStart);
  EXPECT_EQ(got[2].command, RefboxCommand::kGoal);
  EXPECT_EQ(got[2].team, TeamSide::kTheirs);
  EXPECT_EQ(got[3].robot_id, 2);
  EXPECT_EQ(client->state().score_theirs, 1);
}

TEST_F(RefboxTcp, UnknownCommandIsCountedAndTheStreamGoesOn) {
  const std::string nul(1, '\0');
  server->SendRaw(R"({"command":"KIKOFF","targetTeam":""})" + nul + "not json" + nul +
                  R"({"command":"STOP","targetTeam":""})" + nul);
  const auto got = Collect(*client, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].command, RefboxCommand::kStop);
  const ClientStats s = client->stats();
  EXPECT_EQ(s.rejected, 2u);
  EXPECT_EQ(s.last_error, "RefBox message 3: not JSON: 'not json'");
}

TEST_F(RefboxTcp, OversizeMessageIsDroppedCountedAndTheNextWorks) {
  server->SendRaw(std::string(100 * 1024, 'x'));  // 100 kB, no NUL
  std::this_thread::sleep_for(50ms);
  server->SendRaw(std::string(1, '\0') + R"({"command":"STOP","targetTeam":""})" +
                  std::string(1, '\0'));
  const auto got = Collect(*client, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].command, RefboxCommand::kStop);
  EXPECT_EQ(client->stats().dropped_oversize, 1u);
  EXPECT_EQ(client->stats().rejected, 0u);
}

TEST_F(RefboxTcp, DroppedConnectionIsRestoredWithBackOff) {
  EXPECT_EQ(client->connection(), ConnectionState::kConnected);
  server->DisconnectAll();
  // The client notices, waits, reconnects, and gets WELCOME again.
  const auto welcome = Collect(*client, 1);
  ASSERT_EQ(welcome.size(), 1u);
  EXPECT_EQ(welcome[0].command, RefboxCommand::kWelcome);
  EXPECT_EQ(client->stats().connections, 2u);
  ASSERT_TRUE(Eventually([&] { return client->connection() == ConnectionState::kConnected; }));

  // The RefBox goes away: connection attempts fail, the wait doubles up to its maximum.
  server->Stop();
  ASSERT_TRUE(Eventually([&] { return client->stats().failed_connects >= 4; }));
  EXPECT_NE(client->connection(), ConnectionState::kConnected);
  EXPECT_DOUBLE_EQ(client->stats().reconnect_wait_s, 0.2);
  EXPECT_THAT(client->stats().last_error, ::testing::HasSubstr("cannot connect to 127.0.0.1:"));

  // It comes back on the same port: the client finds it.
  ServerOptions so;
  so.port = port;
  Server again(so);
  again.Start();
  ASSERT_TRUE(again.WaitForConnections(1, kTimeoutS));
  again.Send(RefboxCommand::kStart, "");
  const auto got = Collect(*client, 2);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].command, RefboxCommand::kWelcome);
  EXPECT_EQ(got[1].command, RefboxCommand::kStart);
  EXPECT_EQ(client->stats().connections, 3u);
  EXPECT_DOUBLE_EQ(client->stats().reconnect_wait_s, 0.05);  // reset by the good connection
}

TEST_F(RefboxTcp, SecondConnectionOfATeamGetsTheSuffixAndIsStillOurs) {
  Client second(FastClient(port));
  second.Start();
  const auto welcome = Collect(second, 1);
  ASSERT_EQ(welcome.size(), 1u);
  EXPECT_EQ(welcome[0].target_team, "224.16.32.127:1");
  EXPECT_EQ(welcome[0].team, TeamSide::kOurs);
  EXPECT_EQ(server->connected_teams(),
            (std::vector<std::string>{"224.16.32.127", "224.16.32.127:1"}));
  // Every command but WELCOME goes to every base station.
  server->Send(RefboxCommand::kCorner, "224.16.32.127:1");
  EXPECT_EQ(Collect(second, 1).at(0).team, TeamSide::kOurs);
  EXPECT_EQ(Collect(*client, 1).at(0).command, RefboxCommand::kCorner);
}

TEST_F(RefboxTcp, WorldStatesArriveValidAtTenHzOrMore) {
  WorldStateInput input;
  input.team_name = "PBS test";
  sdk::TeamRobot r;
  r.id = 3;
  r.pose = {1, 2, 0.5};
  input.world.team = {r};
  client->SetWorldState(input, 5);
  {
    std::lock_guard lock(mu);
    reports.clear();
  }
  const auto start = server->stats().world_states_valid;
  std::this_thread::sleep_for(1s);
  const auto stats = server->stats();
  // 12.5 Hz nominal: a real second of traffic must carry at least 9 (generous slack).
  EXPECT_GE(stats.world_states_valid - start, 9u);
  EXPECT_EQ(stats.world_states_invalid, 0u);
  std::lock_guard lock(mu);
  ASSERT_FALSE(reports.empty());
  const Json j = Json::parse(reports.back().text);
  EXPECT_EQ(j["teamName"], "PBS test");
  EXPECT_EQ(j["robots"][0]["id"], 3);
  EXPECT_GE(j["ageMs"].get<int>(), 5);
  EXPECT_EQ(reports.back().team, "224.16.32.127");
}

TEST(RefboxClient, TrafficHookSeesBothDirections) {
  Server server(Ephemeral());
  const auto port = server.Start();
  std::mutex mu;
  std::vector<std::pair<bool, std::string>> seen;
  ClientOptions o = FastClient(port);
  o.on_traffic = [&](bool incoming, std::string_view text) {
    std::lock_guard lock(mu);
    seen.emplace_back(incoming, std::string(text));
  };
  Client client(o);
  client.Start();
  ASSERT_EQ(Collect(client, 1).size(), 1u);
  ASSERT_TRUE(Eventually([&] {
    std::lock_guard lock(mu);
    for (const auto& [incoming, text] : seen)
      if (!incoming && text.find("\"worldstate\"") != std::string::npos) return true;
    return false;
  }));
  std::lock_guard lock(mu);
  const std::pair<bool, std::string> welcome{
      true, R"({"command":"WELCOME","targetTeam":"224.16.32.127"})"};
  EXPECT_THAT(seen, ::testing::Contains(welcome));
  // Before the strategy sets a world state the client sends an empty one: no ball it never saw.
  for (const auto& [incoming, text] : seen)
    if (!incoming) {
      EXPECT_THAT(text, ::testing::HasSubstr(R"("robots":[],"balls":[],"obstacles":[])"));
    }
}

// A TCP server on loopback that accepts and never says a word: something listening on the RefBox
// port that is not a RefBox talking to us.
class MuteServer {
 public:
  MuteServer() {
    listener_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(listener_, reinterpret_cast<sockaddr*>(&a), sizeof a);
    ::listen(listener_, 4);
    socklen_t n = sizeof a;
    ::getsockname(listener_, reinterpret_cast<sockaddr*>(&a), &n);
    port_ = ntohs(a.sin_port);
    accepter_ = std::thread([this] { peer_ = ::accept(listener_, nullptr, nullptr); });
  }
  ~MuteServer() {
    ::shutdown(listener_, SHUT_RDWR);
    accepter_.join();
    if (peer_ >= 0) ::close(peer_);
    ::close(listener_);
  }
  std::uint16_t port() const { return port_; }
  void Say(const std::string& bytes) {
    accepter_.join();
    accepter_ = std::thread([] {});
    ASSERT_EQ(::send(peer_, bytes.data(), bytes.size(), 0), static_cast<ssize_t>(bytes.size()));
  }

 private:
  int listener_ = -1;
  int peer_ = -1;
  std::uint16_t port_ = 0;
  std::thread accepter_;
};

TEST(RefboxClient, AServerThatNeverSpeaksIsShownSilentNotConnected) {
  MuteServer mute;
  ClientOptions o = FastClient(mute.port());
  o.silent_after_s = 0.2;
  Client client(o);
  client.Start();
  ASSERT_TRUE(Eventually([&] { return client.stats().connections == 1; }));
  ASSERT_TRUE(Eventually([&] { return client.connection() == ConnectionState::kSilent; }));
  EXPECT_STREQ(ToString(client.connection()), "silent");
  // It speaks at last (WELCOME): connected.
  mute.Say(CommandMessage(RefboxCommand::kWelcome, "224.16.32.127") + std::string(1, '\0'));
  ASSERT_TRUE(Eventually([&] { return client.connection() == ConnectionState::kConnected; }));
  EXPECT_EQ(Collect(client, 1).size(), 1u);
  EXPECT_GT(client.stats().bytes_received, 0u);
  client.Stop();
}

TEST(RefboxClient, EveryTeamAddressOfOursIsOurs) {
  Server server(Ephemeral());
  ClientOptions o = FastClient(server.Start());
  o.team_addresses = {"224.16.32.49", "172.16.49.0", "224.16.32.127"};
  Client client(o);
  client.Start();
  ASSERT_TRUE(server.WaitForConnections(1, kTimeoutS));
  server.Send(RefboxCommand::kKickoff, "172.16.49.0");
  server.Send(RefboxCommand::kCorner, "224.16.32.49:1");
  server.Send(RefboxCommand::kGoal, "224.16.32.30");
  const auto got = Collect(client, 4);  // WELCOME first
  ASSERT_EQ(got.size(), 4u);
  EXPECT_EQ(got[0].team, TeamSide::kOurs);  // WELCOME to 224.16.32.127
  EXPECT_EQ(got[1].team, TeamSide::kOurs);
  EXPECT_EQ(got[2].team, TeamSide::kOurs);
  EXPECT_EQ(got[3].team, TeamSide::kTheirs);
  client.Stop();
  server.Stop();
}

TEST(RefboxServer, PortInUseIsAClearError) {
  Server first(Ephemeral());
  const auto port = first.Start();
  ServerOptions o;
  o.port = port;
  o.bind_address = "127.0.0.1";
  Server second(o);
  // SO_REUSEADDR does not let two listeners share a port on Linux.
  EXPECT_THROW_MSG(second.Start(), pbs::Error,
                   "^RefBox emulator: cannot listen on 127.0.0.1:" + std::to_string(port) + ": ");
}

// The tests' RefBox ports come from below the kernel's ephemeral range, where no connection of
// a test running beside them can take them, and an emulator can listen on each.
TEST(RefboxServer, TheTestsFreeTcpPortsAreBelowTheEphemeralRangeAndListenable) {
  for (int i = 0; i < 10; ++i) {
    const std::uint16_t port = test::FreeTcpPort();
    EXPECT_GE(port, 11000);
    EXPECT_LE(port, 19999);
    const auto [lo, hi] = test::EphemeralPorts();
    EXPECT_TRUE(port < lo || port > hi) << port << " in " << lo << "-" << hi;
    ServerOptions o;
    o.port = port;
    o.bind_address = "127.0.0.1";
    Server server(o);
    EXPECT_EQ(server.Start(), port);
  }
}

}  // namespace
}  // namespace pbs::refbox
