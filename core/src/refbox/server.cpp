#include "pbs/core/refbox/server.h"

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
#include <deque>
#include <mutex>
#include <thread>

#include "pbs/core/error.h"
#include "pbs/core/refbox/protocol.h"
#include "pbs/core/refbox/world_state.h"

namespace pbs::refbox {

namespace asio = boost::asio;
using asio::ip::tcp;
using Clock = std::chrono::steady_clock;

namespace {

struct Session {
  explicit Session(tcp::socket s) : socket(std::move(s)) {}
  tcp::socket socket;
  std::string team;
  Framer framer;
  std::deque<std::string> out;
  bool writing = false;
  bool open = true;
  std::array<char, 64 * 1024> buffer{};
};

}  // namespace

// The session list and the sockets belong to the io thread; `mu` guards the snapshot and stats.
struct Server::Impl {
  explicit Impl(ServerOptions o) : options(std::move(o)) {}

  void Accept();
  void OnAccepted(tcp::socket socket);
  void Read(const std::shared_ptr<Session>& s);
  void Queue(const std::shared_ptr<Session>& s, std::string bytes);
  void Write(const std::shared_ptr<Session>& s);
  void Close(const std::shared_ptr<Session>& s);
  void Broadcast(const std::string& bytes);
  void Publish();  // copies the session teams into the snapshot
  double Now() const { return std::chrono::duration<double>(Clock::now() - t0).count(); }

  ServerOptions options;
  Clock::time_point t0 = Clock::now();
  asio::io_context io;
  std::optional<asio::executor_work_guard<asio::io_context::executor_type>> work;
  std::optional<tcp::acceptor> acceptor;
  std::thread thread;
  std::vector<std::shared_ptr<Session>> sessions;
  std::uint16_t port = 0;

  mutable std::mutex mu;
  mutable std::condition_variable cv;
  std::vector<std::string> teams;
  ServerStats stats;
};

void Server::Impl::Accept() {
  acceptor->async_accept([this](const boost::system::error_code& error, tcp::socket socket) {
    if (error) {
      if (error == asio::error::operation_aborted || !acceptor->is_open()) return;
      Accept();
      return;
    }
    OnAccepted(std::move(socket));
    Accept();
  });
}

void Server::Impl::OnAccepted(tcp::socket socket) {
  boost::system::error_code ec;
  const auto peer = socket.remote_endpoint(ec);
  const std::string base = ec ? "" : TeamAddressForPeer(peer.address().to_string());
  if (base.empty()) {
    // The RefBox's answer to an address outside every team's /24.
    {
      std::lock_guard lock(mu);
      ++stats.refused;
    }
    const std::string reset = CommandMessage(sdk::RefboxCommand::kReset, "");
    if (options.on_traffic) options.on_traffic(false, reset);
    Broadcast(reset + '\0');
    socket.close(ec);
    return;
  }
  socket.set_option(tcp::no_delay(true), ec);
  // A team's second connection is "ADDR:1", its third "ADDR:2": the smallest suffix not in use.
  std::string team = base;
  for (int k = 1;; ++k) {
    bool used = false;
    for (const auto& s : sessions) used = used || s->team == team;
    if (!used) break;
    team = base + ":" + std::to_string(k);
  }
  auto session = std::make_shared<Session>(std::move(socket));
  session->team = team;
  sessions.push_back(session);
  {
    std::lock_guard lock(mu);
    ++stats.connections;
  }
  // Published before WELCOME is queued, so a base station that has its WELCOME is counted.
  // Commands posted after WaitForConnections() still queue behind WELCOME (same io thread).
  Publish();
  const std::string welcome = CommandMessage(sdk::RefboxCommand::kWelcome, team);
  if (options.on_traffic) options.on_traffic(false, welcome);
  Queue(session, welcome + '\0');
  if (options.on_connection) options.on_connection(team, true);
  Read(session);
}

void Server::Impl::Read(const std::shared_ptr<Session>& s) {
  s->socket.async_read_some(
      asio::buffer(s->buffer), [this, s](const boost::system::error_code& error, std::size_t n) {
        if (!s->open) return;
        if (error) {
          Close(s);
          return;
        }
        std::vector<std::string> messages;
        const std::uint64_t dropped_before = s->framer.dropped_oversize();
        s->framer.Feed(std::string_view(s->buffer.data(), n), &messages);
        if (s->framer.dropped_oversize() != dropped_before) {
          std::lock_guard lock(mu);
          stats.dropped_oversize += s->framer.dropped_oversize() - dropped_before;
        }
        for (auto& text : messages) {
          if (options.on_traffic) options.on_traffic(true, text);
          WorldStateReport report;
          report.team = s->team;
          report.reason = ValidateWorldState(text);
          report.valid = report.reason.empty();
          report.text = std::move(text);
          report.time_s = Now();
          {
            std::lock_guard lock(mu);
            ++(report.valid ? stats.world_states_valid : stats.world_states_invalid);
          }
          if (options.on_world_state) options.on_world_state(report);
        }
        Read(s);
      });
}

void Server::Impl::Queue(const std::shared_ptr<Session>& s, std::string bytes) {
  if (!s->open) return;
  s->out.push_back(std::move(bytes));
  if (!s->writing) Write(s);
}

void Server::Impl::Write(const std::shared_ptr<Session>& s) {
  s->writing = true;
  asio::async_write(s->socket, asio::buffer(s->out.front()),
                    [this, s](const boost::system::error_code& error, std::size_t) {
                      s->writing = false;
                      if (!s->open) return;
                      if (error) {
                        Close(s);
                        return;
                      }
                      s->out.pop_front();
                      if (!s->out.empty()) Write(s);
                    });
}

void Server::Impl::Close(const std::shared_ptr<Session>& s) {
  if (!s->open) return;
  s->open = false;
  boost::system::error_code ec;
  s->socket.shutdown(tcp::socket::shutdown_both, ec);
  s->socket.close(ec);
  std::erase(sessions, s);
  Publish();
  if (options.on_connection) options.on_connection(s->team, false);
}

void Server::Impl::Broadcast(const std::string& bytes) {
  for (const auto& s : sessions) Queue(s, bytes);
}

void Server::Impl::Publish() {
  std::vector<std::string> now;
  for (const auto& s : sessions) now.push_back(s->team);
  {
    std::lock_guard lock(mu);
    teams = std::move(now);
  }
  cv.notify_all();
}

Server::Server(ServerOptions options) : impl_(std::make_shared<Impl>(std::move(options))) {}

Server::~Server() {
  Stop();
}

std::uint16_t Server::Start() {
  Impl& m = *impl_;
  if (m.thread.joinable()) return m.port;
  boost::system::error_code ec;
  const auto address = asio::ip::make_address(m.options.bind_address, ec);
  if (ec) throw Error("RefBox emulator: bad bind address '" + m.options.bind_address + "'");
  const tcp::endpoint endpoint(address, m.options.port);
  m.acceptor.emplace(m.io);
  m.acceptor->open(endpoint.protocol(), ec);
  if (!ec) m.acceptor->set_option(tcp::acceptor::reuse_address(true), ec);
  if (!ec) m.acceptor->bind(endpoint, ec);
  if (!ec) m.acceptor->listen(asio::socket_base::max_listen_connections, ec);
  if (ec) {
    m.acceptor.reset();
    throw Error("RefBox emulator: cannot listen on " + m.options.bind_address + ":" +
                std::to_string(m.options.port) + ": " + ec.message());
  }
  m.port = m.acceptor->local_endpoint().port();
  m.work.emplace(m.io.get_executor());
  m.Accept();
  m.thread = std::thread([&m] { m.io.run(); });
  return m.port;
}

void Server::Stop() {
  Impl& m = *impl_;
  if (!m.thread.joinable()) return;
  asio::post(m.io, [&m] {
    boost::system::error_code ec;
    m.acceptor->close(ec);
    for (const auto& s : std::vector(m.sessions)) m.Close(s);
  });
  m.work.reset();
  m.thread.join();
  m.io.restart();
  m.acceptor.reset();
}

std::uint16_t Server::port() const {
  return impl_->port;
}

void Server::Send(sdk::RefboxCommand command, const std::string& target_team,
                  std::optional<int> robot_id) {
  const std::string text = CommandMessage(command, target_team, robot_id);
  asio::post(impl_->io, [m = impl_.get(), text] {
    if (m->options.on_traffic) m->options.on_traffic(false, text);
    m->Broadcast(text + '\0');
    std::lock_guard lock(m->mu);
    ++m->stats.commands_sent;
  });
}

void Server::SendRaw(const std::string& bytes) {
  asio::post(impl_->io, [m = impl_.get(), bytes] {
    if (m->options.on_traffic) m->options.on_traffic(false, bytes);
    m->Broadcast(bytes);
  });
}

void Server::DisconnectAll() {
  asio::post(impl_->io, [m = impl_.get()] {
    for (const auto& s : std::vector(m->sessions)) m->Close(s);
  });
}

std::size_t Server::connection_count() const {
  std::lock_guard lock(impl_->mu);
  return impl_->teams.size();
}

std::vector<std::string> Server::connected_teams() const {
  std::lock_guard lock(impl_->mu);
  return impl_->teams;
}

bool Server::WaitForConnections(std::size_t n, double timeout_s) const {
  std::unique_lock lock(impl_->mu);
  return impl_->cv.wait_for(lock, std::chrono::duration<double>(timeout_s),
                            [&] { return impl_->teams.size() >= n; });
}

ServerStats Server::stats() const {
  std::lock_guard lock(impl_->mu);
  return impl_->stats;
}

}  // namespace pbs::refbox
