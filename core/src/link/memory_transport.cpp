#include <charconv>
#include <chrono>
#include <deque>

#include "pbs/core/error.h"
#include "pbs/core/link/transport.h"

namespace pbs::link {

Clock SteadyClock() {
  return [] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  };
}

std::optional<std::uint32_t> ParseIpv4(std::string_view text) {
  std::uint32_t address = 0;
  const char* p = text.data();
  const char* end = p + text.size();
  for (int part = 0; part < 4; ++part) {
    if (part > 0) {
      if (p == end || *p != '.') return std::nullopt;
      ++p;
    }
    if (p == end || *p < '0' || *p > '9') return std::nullopt;
    unsigned value = 0;
    const auto [next, ec] = std::from_chars(p, end, value);
    if (ec != std::errc() || value > 255 || next - p > 3) return std::nullopt;
    p = next;
    address = (address << 8) | value;
  }
  if (p != end) return std::nullopt;
  return address;
}

std::string FormatIpv4(std::uint32_t a) {
  return std::to_string(a >> 24) + "." + std::to_string((a >> 16) & 255) + "." +
         std::to_string((a >> 8) & 255) + "." + std::to_string(a & 255);
}

std::string Endpoint::ToString() const {
  return FormatIpv4(address) + ":" + std::to_string(port);
}

/// A queue per bound endpoint; sending looks the destination up (exact address, then any).
class MemoryNetwork::Socket final : public DatagramSocket {
 public:
  static constexpr std::size_t kQueueLimit = 4096;  // like a kernel receive buffer

  Socket(MemoryNetwork& net, Endpoint local) : net_(&net), local_(local) {
    net_->bound_[local_] = this;
  }
  ~Socket() override {
    if (net_) net_->bound_.erase(local_);
  }
  Endpoint local() const override { return local_; }
  bool Receive(Datagram& out) override {
    if (queue_.empty()) return false;
    out = std::move(queue_.front());
    queue_.pop_front();
    return true;
  }
  bool SendTo(std::span<const std::uint8_t> bytes, const Endpoint& to) override {
    if (!net_) return false;
    auto it = net_->bound_.find(to);
    if (it == net_->bound_.end()) it = net_->bound_.find(Endpoint{0, to.port});
    if (it == net_->bound_.end() || it->second->queue_.size() >= kQueueLimit) {
      ++net_->undeliverable_;
      return true;  // UDP does not tell the sender either
    }
    it->second->queue_.push_back(Datagram{{bytes.begin(), bytes.end()}, local_});
    return true;
  }
  bool has_data() const { return !queue_.empty(); }
  void Detach() { net_ = nullptr; }

 private:
  MemoryNetwork* net_;
  Endpoint local_;
  std::deque<Datagram> queue_;
};

MemoryNetwork::MemoryNetwork() = default;

MemoryNetwork::~MemoryNetwork() {
  for (auto& [endpoint, socket] : bound_) socket->Detach();
}

std::unique_ptr<DatagramSocket> MemoryNetwork::Open(const Endpoint& local) {
  Endpoint e = local;
  if (e.port == 0) {
    for (int tries = 0; tries < 16384 && e.port == 0; ++tries) {
      const std::uint16_t candidate = next_port_;
      next_port_ = next_port_ == 65535 ? 49152 : static_cast<std::uint16_t>(next_port_ + 1);
      if (!bound_.count(Endpoint{local.address, candidate})) e.port = candidate;
    }
    if (e.port == 0) throw Error("memory network: no free port on " + FormatIpv4(local.address));
  }
  if (bound_.count(e)) throw Error("memory network: " + e.ToString() + " is already bound");
  return std::make_unique<Socket>(*this, e);
}

bool MemoryNetwork::Wait(double) {
  for (const auto& [endpoint, socket] : bound_)
    if (socket->has_data()) return true;
  return false;
}

}  // namespace pbs::link
