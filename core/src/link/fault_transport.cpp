#include <algorithm>
#include <chrono>
#include <random>
#include <thread>

#include "pbs/core/link/transport.h"

namespace pbs::link {

/// Pulls everything the inner socket has, decides each datagram's fate and due time, and hands
/// out those that are due, earliest first.
class FaultyNetwork::Socket final : public DatagramSocket {
 public:
  Socket(FaultyNetwork& net, std::unique_ptr<DatagramSocket> inner, std::uint64_t seed)
      : net_(&net), inner_(std::move(inner)), rng_(seed) {
    net_->sockets_.push_back(this);
  }
  ~Socket() override {
    if (net_) std::erase(net_->sockets_, this);
  }
  Endpoint local() const override { return inner_->local(); }

  bool Receive(Datagram& out) override {
    Pull();
    if (held_.empty()) return false;
    const double now = net_ ? net_->clock_() : 0;
    auto first = std::min_element(held_.begin(), held_.end(), [](const Held& a, const Held& b) {
      return a.due_s != b.due_s ? a.due_s < b.due_s : a.order < b.order;
    });
    if (first->due_s > now) return false;
    out = std::move(first->datagram);
    held_.erase(first);
    return true;
  }

  bool SendTo(std::span<const std::uint8_t> bytes, const Endpoint& to) override {
    return inner_->SendTo(bytes, to);
  }

  /// Earliest due time of what is held, or a negative value when nothing is.
  double NextDue() {
    Pull();
    double due = -1;
    for (const Held& h : held_)
      if (due < 0 || h.due_s < due) due = h.due_s;
    return due;
  }
  void Detach() { net_ = nullptr; }

 private:
  struct Held {
    Datagram datagram;
    double due_s;
    std::uint64_t order;
  };

  void Pull() {
    if (!net_) return;
    Datagram d;
    while (inner_->Receive(d)) Schedule(std::move(d));
  }

  void Schedule(Datagram d) {
    FaultyNetwork& n = *net_;
    std::uniform_real_distribution<double> u(0, 1);
    const FaultConfig& f = n.faults_;
    if (u(rng_) < f.loss) {
      ++n.counts_.lost;
      return;
    }
    const double now = n.clock_();
    const bool duplicate = u(rng_) < f.duplicate;
    if (u(rng_) < f.corrupt && !d.bytes.empty()) {
      ++n.counts_.corrupted;
      std::uniform_int_distribution<std::size_t> at(0, d.bytes.size() - 1);
      if (u(rng_) < 0.5) {
        d.bytes[at(rng_)] ^= static_cast<std::uint8_t>(1 + at(rng_) % 255);
      } else {
        d.bytes.resize(at(rng_));
      }
    }
    double due = now + f.delay_s;
    if (u(rng_) < f.reorder) {
      ++n.counts_.reordered;
      due += f.reorder_delay_s;
    }
    ++n.counts_.passed;
    if (duplicate) {
      ++n.counts_.duplicated;
      held_.push_back(Held{d, due + f.reorder_delay_s * u(rng_), order_++});
    }
    held_.push_back(Held{std::move(d), due, order_++});
  }

  FaultyNetwork* net_;
  std::unique_ptr<DatagramSocket> inner_;
  std::mt19937_64 rng_;
  std::vector<Held> held_;
  std::uint64_t order_ = 0;
};

FaultyNetwork::FaultyNetwork(Network& inner, FaultConfig faults, std::uint64_t seed, Clock clock)
    : inner_(inner), faults_(faults), seed_(seed), clock_(std::move(clock)) {}

FaultyNetwork::~FaultyNetwork() {
  for (Socket* s : sockets_) s->Detach();
}

std::unique_ptr<DatagramSocket> FaultyNetwork::Open(const Endpoint& local) {
  // One RNG per socket, so a socket's faults depend only on its own arrivals (not on how the
  // sockets' reads interleave).
  const std::uint64_t seed = seed_ + 0x9E3779B97F4A7C15ull * ++opened_;
  return std::make_unique<Socket>(*this, inner_.Open(local), seed);
}

bool FaultyNetwork::Wait(double timeout_s) {
  const double now = clock_();
  double earliest = -1;
  for (Socket* s : sockets_) {
    const double due = s->NextDue();
    if (due >= 0 && (earliest < 0 || due < earliest)) earliest = due;
  }
  if (earliest >= 0 && earliest <= now) return true;
  // Sleep on the inner network up to the first held datagram's due time (or the timeout).
  const double wait = earliest >= 0 ? std::min(timeout_s, earliest - now) : timeout_s;
  const bool inner_ready = inner_.Wait(std::max(0.0, wait));
  if (!inner_ready && earliest >= 0 && earliest - now <= timeout_s) return true;
  return inner_ready;
}

}  // namespace pbs::link
