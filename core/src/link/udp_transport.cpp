// The only file of the robot link that sees Boost.Asio.
#include <poll.h>

#include <algorithm>
#include <array>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <cmath>

#include "pbs/core/error.h"
#include "pbs/core/link/transport.h"

namespace pbs::link {

namespace asio = boost::asio;
using asio::ip::udp;

struct UdpNetwork::Impl {
  asio::io_context io;
  bool loopback_only = false;
  int receive_buffer_bytes = 0;
  int granted_receive_buffer_bytes = 0;
  std::vector<int> handles;  // of every open socket, for Wait()
};

namespace {

udp::endpoint ToAsio(const Endpoint& e) {
  return udp::endpoint(asio::ip::address_v4(e.address), e.port);
}

class UdpSocket final : public DatagramSocket {
 public:
  UdpSocket(std::shared_ptr<UdpNetwork::Impl> net, const Endpoint& local)
      : keep_(std::move(net)), net_(*keep_), socket_(net_.io) {
    boost::system::error_code ec;
    socket_.open(udp::v4(), ec);
    if (!ec) socket_.bind(ToAsio(local), ec);
    if (!ec) socket_.non_blocking(true, ec);
    if (ec) throw Error("cannot bind UDP " + local.ToString() + ": " + ec.message());
    if (net_.receive_buffer_bytes > 0) {
      // Best effort: the kernel caps it at rmem_max; a smaller buffer still works, it only
      // overflows sooner under a flood.
      boost::system::error_code ignored;
      socket_.set_option(asio::socket_base::receive_buffer_size(net_.receive_buffer_bytes),
                         ignored);
    }
    asio::socket_base::receive_buffer_size granted;
    boost::system::error_code ignored;
    socket_.get_option(granted, ignored);
    net_.granted_receive_buffer_bytes = granted.value();
    const udp::endpoint bound = socket_.local_endpoint(ec);
    local_ = Endpoint{bound.address().to_v4().to_uint(), bound.port()};
    net_.handles.push_back(socket_.native_handle());
  }
  ~UdpSocket() override { std::erase(net_.handles, socket_.native_handle()); }

  Endpoint local() const override { return local_; }

  bool Receive(Datagram& out) override {
    udp::endpoint from;
    boost::system::error_code ec;
    const std::size_t n = socket_.receive_from(asio::buffer(buffer_), from, 0, ec);
    if (ec) return false;  // would_block, or an ICMP error reported late: nothing to read
    out.bytes.assign(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(n));
    out.from = Endpoint{from.address().is_v4() ? from.address().to_v4().to_uint() : 0, from.port()};
    return true;
  }

  bool SendTo(std::span<const std::uint8_t> bytes, const Endpoint& to) override {
    if (net_.loopback_only && !IsLoopback(to.address))
      throw Error("refusing to send to " + to.ToString() + ": this network is loopback only");
    boost::system::error_code ec;
    socket_.send_to(asio::buffer(bytes.data(), bytes.size()), ToAsio(to), 0, ec);
    return !ec;
  }

 private:
  std::shared_ptr<UdpNetwork::Impl> keep_;  // the io_context and handle list outlive the socket
  UdpNetwork::Impl& net_;
  udp::socket socket_;
  Endpoint local_;
  std::array<std::uint8_t, 65536> buffer_{};
};

}  // namespace

UdpNetwork::UdpNetwork(bool loopback_only, int receive_buffer_bytes)
    : impl_(std::make_shared<Impl>()) {
  impl_->loopback_only = loopback_only;
  impl_->receive_buffer_bytes = receive_buffer_bytes;
}

int UdpNetwork::granted_receive_buffer_bytes() const {
  return impl_->granted_receive_buffer_bytes;
}

UdpNetwork::~UdpNetwork() = default;

std::unique_ptr<DatagramSocket> UdpNetwork::Open(const Endpoint& local) {
  return std::make_unique<UdpSocket>(impl_, local);
}

bool UdpNetwork::Wait(double timeout_s) {
  std::vector<pollfd> fds;
  fds.reserve(impl_->handles.size());
  for (int h : impl_->handles) fds.push_back(pollfd{h, POLLIN, 0});
  // ppoll: to the microsecond. poll's whole milliseconds, rounded up, started every station
  // tick up to 1 ms late.
  const double t = std::max(0.0, timeout_s);
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(t);
  ts.tv_nsec = static_cast<long>((t - static_cast<double>(ts.tv_sec)) * 1e9);
  return ::ppoll(fds.data(), fds.size(), &ts, nullptr) > 0;
}

}  // namespace pbs::link
