#include "pbs/core/refbox/client.h"

#include <array>
#include <utility>  // before Boost.Asio 1.74, whose awaitable.hpp uses std::exchange

#include <boost/asio/connect.hpp>
#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/write.hpp>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>

#include "pbs/core/error.h"
#include "pbs/core/pi_mutex.h"

namespace pbs::refbox {

namespace asio = boost::asio;
using asio::ip::tcp;
using Clock = std::chrono::steady_clock;

const char* ToString(ConnectionState state) {
  switch (state) {
    case ConnectionState::kDisconnected:
      return "disconnected";
    case ConnectionState::kConnecting:
      return "connecting";
    case ConnectionState::kConnected:
      return "connected";
    case ConnectionState::kSilent:
      return "silent";
  }
  return "disconnected";
}

void ParseRefboxAddress(const std::string& host_port, ClientOptions* options) {
  const auto bad = [&] {
    return UsageError("--refbox expects HOST:PORT (port 1..65535), got '" + host_port + "'");
  };
  const std::size_t colon = host_port.rfind(':');
  std::string host = host_port.substr(0, colon);
  long port = kDefaultPort;
  if (colon != std::string::npos) {
    const std::string digits = host_port.substr(colon + 1);
    char* end = nullptr;
    port = std::strtol(digits.c_str(), &end, 10);
    if (digits.empty() || *end != '\0' || port < 1 || port > 65535) throw bad();
  }
  if (host.empty()) host = "127.0.0.1";
  if (host.find_first_of(" \t") != std::string::npos) throw bad();
  options->host = host;
  options->port = static_cast<std::uint16_t>(port);
}

// Everything below the mutex line is touched only by the io thread; the rest under `mu`.
struct Client::Impl {
  explicit Impl(ClientOptions o)
      : options(std::move(o)),
        parser(options.team_addresses.empty() ? std::vector<std::string>{options.team_address}
                                              : options.team_addresses),
        schedule(options.world_state_period_s) {
    world_state.world.ball.known = false;  // until the strategy sets a world state: no ball seen
  }

  void Connect();
  void OnConnected(std::uint64_t gen);
  void Read(std::uint64_t gen);
  void SendTick(std::uint64_t gen);
  void SendWorldState(std::uint64_t gen);
  void Fail(std::uint64_t gen, const std::string& why);
  double Now() const { return std::chrono::duration<double>(Clock::now() - t0).count(); }

  ClientOptions options;
  Clock::time_point t0 = Clock::now();
  asio::io_context io;
  std::optional<asio::executor_work_guard<asio::io_context::executor_type>> work;
  std::thread thread;
  std::optional<tcp::socket> socket;
  std::optional<asio::steady_timer> reconnect_timer, send_timer;
  std::array<char, 64 * 1024> read_buffer{};
  Framer framer;
  Parser parser;
  SendSchedule schedule;
  double backoff_s = 0;
  bool writing = false;
  bool stopping = false;
  std::string write_buffer;
  std::uint64_t generation = 0;  // one per connection attempt: stale handlers see another value

  // The station's tick (real-time with --realtime) takes it to read events and state.
  mutable PiMutex mu;
  std::condition_variable_any cv;
  std::deque<RefboxEvent> events;
  RefboxState state;
  ClientStats stats;
  ConnectionState connection = ConnectionState::kDisconnected;
  double connected_at_s = 0;  // when the current connection opened
  bool heard = false;         // a byte arrived on the current connection
  WorldStateInput world_state;
  double world_state_age_ms = 0;
  double world_state_set_s = 0;
};

void Client::Impl::Connect() {
  if (stopping) return;
  const std::uint64_t gen = ++generation;
  {
    std::lock_guard lock(mu);
    connection = ConnectionState::kConnecting;
  }
  socket.emplace(io);
  boost::system::error_code ec;
  tcp::resolver resolver(io);
  const auto endpoints = resolver.resolve(options.host, std::to_string(options.port), ec);
  if (ec) {
    Fail(gen, "cannot resolve " + options.host + ": " + ec.message());
    return;
  }
  asio::async_connect(*socket, endpoints,
                      [this, gen](const boost::system::error_code& error, const tcp::endpoint&) {
                        if (gen != generation) return;
                        if (error) {
                          Fail(gen, "cannot connect to " + options.host + ":" +
                                        std::to_string(options.port) + ": " + error.message());
                          return;
                        }
                        OnConnected(gen);
                      });
}

void Client::Impl::OnConnected(std::uint64_t gen) {
  boost::system::error_code ec;
  socket->set_option(tcp::no_delay(true), ec);
  backoff_s = options.reconnect_initial_s;
  framer.Reset();
  writing = false;
  schedule.Restart();
  {
    std::lock_guard lock(mu);
    connection = ConnectionState::kConnected;
    connected_at_s = Now();
    heard = false;
    ++stats.connections;
    stats.reconnect_wait_s = backoff_s;
  }
  Read(gen);
  SendTick(gen);
}

void Client::Impl::Read(std::uint64_t gen) {
  socket->async_read_some(asio::buffer(read_buffer),
                          [this, gen](const boost::system::error_code& error, std::size_t n) {
                            if (gen != generation) return;
                            if (error) {
                              Fail(gen, error == asio::error::eof
                                            ? "the RefBox closed the connection"
                                            : "connection lost: " + error.message());
                              return;
                            }
                            {
                              std::lock_guard lock(mu);
                              heard = heard || n > 0;
                              stats.bytes_received += n;
                            }
                            std::vector<std::string> messages;
                            framer.Feed(std::string_view(read_buffer.data(), n), &messages);
                            for (const auto& text : messages) {
                              if (options.on_traffic) options.on_traffic(true, text);
                              auto event = parser.Parse(text);
                              std::lock_guard lock(mu);
                              ++stats.messages_received;
                              if (event) {
                                state.Apply(*event);
                                events.push_back(std::move(*event));
                              } else {
                                ++stats.rejected;
                                stats.last_error = parser.last_error();
                              }
                            }
                            {
                              std::lock_guard lock(mu);
                              stats.dropped_oversize = framer.dropped_oversize();
                            }
                            if (!messages.empty()) cv.notify_all();
                            Read(gen);
                          });
}

void Client::Impl::SendTick(std::uint64_t gen) {
  if (schedule.Due(Now())) SendWorldState(gen);
  send_timer->expires_at(t0 + std::chrono::duration_cast<Clock::duration>(
                                  std::chrono::duration<double>(schedule.next_s())));
  send_timer->async_wait([this, gen](const boost::system::error_code& error) {
    if (error || gen != generation) return;
    SendTick(gen);
  });
}

void Client::Impl::SendWorldState(std::uint64_t gen) {
  std::string text;
  {
    std::lock_guard lock(mu);
    if (writing) {
      // The RefBox is not reading: keep the newest world state rather than queue stale ones.
      ++stats.world_states_skipped;
      return;
    }
    text = BuildWorldStateMessage(world_state,
                                  world_state_age_ms + (Now() - world_state_set_s) * 1000.0);
    ++stats.world_states_sent;
  }
  if (options.on_traffic) options.on_traffic(false, text);
  write_buffer = std::move(text);
  write_buffer.push_back('\0');
  writing = true;
  asio::async_write(*socket, asio::buffer(write_buffer),
                    [this, gen](const boost::system::error_code& error, std::size_t) {
                      if (gen != generation) return;
                      writing = false;
                      if (error) Fail(gen, "cannot send the world state: " + error.message());
                    });
}

void Client::Impl::Fail(std::uint64_t gen, const std::string& why) {
  if (gen != generation) return;
  ++generation;  // every handler of this connection is now stale
  boost::system::error_code ec;
  if (socket) socket->close(ec);
  send_timer->cancel();
  writing = false;
  framer.Reset();
  const double wait_s = backoff_s;
  backoff_s = std::min(backoff_s * 2, options.reconnect_max_s);
  {
    std::lock_guard lock(mu);
    connection = ConnectionState::kDisconnected;
    stats.last_error = why;
    ++stats.failed_connects;
    stats.reconnect_wait_s = backoff_s;
  }
  if (stopping) return;
  reconnect_timer->expires_after(
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(wait_s)));
  const std::uint64_t after = generation;
  reconnect_timer->async_wait([this, after](const boost::system::error_code& error) {
    if (error || after != generation) return;
    Connect();
  });
}

Client::Client(ClientOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}

Client::~Client() {
  Stop();
}

void Client::Start() {
  Impl& m = *impl_;
  if (m.thread.joinable()) return;
  m.stopping = false;
  m.backoff_s = m.options.reconnect_initial_s;
  m.reconnect_timer.emplace(m.io);
  m.send_timer.emplace(m.io);
  m.work.emplace(m.io.get_executor());
  asio::post(m.io, [&m] { m.Connect(); });
  m.thread = std::thread([&m] { m.io.run(); });
}

void Client::Stop() {
  Impl& m = *impl_;
  if (!m.thread.joinable()) return;
  asio::post(m.io, [&m] {
    m.stopping = true;
    ++m.generation;
    boost::system::error_code ec;
    if (m.socket) m.socket->close(ec);
    m.reconnect_timer->cancel();
    m.send_timer->cancel();
  });
  m.work.reset();
  m.thread.join();
  m.io.restart();
  std::lock_guard lock(m.mu);
  m.connection = ConnectionState::kDisconnected;
}

ConnectionState Client::connection() const {
  std::lock_guard lock(impl_->mu);
  const Impl& m = *impl_;
  if (m.connection == ConnectionState::kConnected && !m.heard &&
      m.Now() - m.connected_at_s >= m.options.silent_after_s)
    return ConnectionState::kSilent;
  return m.connection;
}

std::vector<RefboxEvent> Client::TakeEvents() {
  std::lock_guard lock(impl_->mu);
  std::vector<RefboxEvent> out(std::make_move_iterator(impl_->events.begin()),
                               std::make_move_iterator(impl_->events.end()));
  impl_->events.clear();
  return out;
}

bool Client::WaitForEvent(double timeout_s) {
  std::unique_lock lock(impl_->mu);
  return impl_->cv.wait_for(lock, std::chrono::duration<double>(timeout_s),
                            [&] { return !impl_->events.empty(); });
}

RefboxState Client::state() const {
  std::lock_guard lock(impl_->mu);
  return impl_->state;
}

ClientStats Client::stats() const {
  std::lock_guard lock(impl_->mu);
  return impl_->stats;
}

void Client::SetWorldState(const WorldStateInput& input, double age_ms) {
  std::lock_guard lock(impl_->mu);
  impl_->world_state = input;
  impl_->world_state_age_ms = age_ms;
  impl_->world_state_set_s = impl_->Now();
}

}  // namespace pbs::refbox
