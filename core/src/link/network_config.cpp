#include "pbs/core/link/network_config.h"

#include <netdb.h>
#include <sys/socket.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/link/codec.h"
#include "pbs/core/link/transport.h"
#include "pbs/core/refbox/protocol.h"

namespace pbs::link {
namespace {

std::uint32_t Address(const JsonObject& o, const std::string& key) {
  const std::string text = o.String(key);
  const auto a = ParseIpv4(text);
  if (!a) o.Fail(key, "'" + text + "' is not a dotted IPv4 address (like 127.0.0.1)");
  return *a;
}

/// A host name as DNS allows it: letters, digits, '-' and '.', 1..253 characters.
bool IsHostName(const std::string& s) {
  if (s.empty() || s.size() > 253 || s.front() == '-' || s.front() == '.') return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
           c == '.';
  });
}

/// `address`: "172.16.49.11", "robot1", or ["robot1", "172.16.49.11"] (tried in order).
std::vector<std::string> Hosts(const JsonObject& o, const std::string& key) {
  const Json& v = o.Get(key);
  std::vector<std::string> hosts;
  auto one = [&](const Json& e, const std::string& pointer) {
    if (!e.is_string())
      JsonFail(o.file(), pointer,
               "expected a dotted IPv4 address or a host name, got " + JsonTypeName(e));
    const std::string text = e.get<std::string>();
    const bool numeric = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
      return (c >= '0' && c <= '9') || c == '.';
    });
    if (numeric && !ParseIpv4(text))
      JsonFail(o.file(), pointer,
               "'" + text + "' is not a dotted IPv4 address (four numbers 0..255, like " +
                   "172.16.49.11)");
    if (!ParseIpv4(text) && !IsHostName(text))
      JsonFail(o.file(), pointer,
               "'" + text + "' is neither a dotted IPv4 address (like 172.16.49.11) nor a host " +
                   "name (like robot1)");
    hosts.push_back(text);
  };
  if (v.is_array()) {
    if (v.empty())
      JsonFail(o.file(), o.PointerTo(key), "expected at least one address or host name");
    for (std::size_t i = 0; i < v.size(); ++i) one(v[i], JoinPointer(o.PointerTo(key), i));
  } else {
    one(v, o.PointerTo(key));
  }
  return hosts;
}

std::uint16_t Port(const JsonObject& o, const std::string& key, bool required, int min) {
  const Json* v = o.Find(key);
  if (!v) {
    if (required) o.Get(key);  // throws "missing required key" (or names a typo)
    return 0;
  }
  const double d = ExpectNumber(*v, o.file(), o.PointerTo(key));
  if (d != std::floor(d) || d < min || d > 65535)
    o.Fail(key, "expected a port " + std::to_string(min) + "..65535, got " + FormatNumber(d));
  return static_cast<std::uint16_t>(d);
}

/// A RefBox targetTeam: a dotted quad, optionally with the RefBox's ":N" connection suffix.
bool IsTeamAddress(const std::string& s) {
  const std::size_t colon = s.find(':');
  if (!ParseIpv4(s.substr(0, colon))) return false;
  if (colon == std::string::npos) return true;
  const std::string n = s.substr(colon + 1);
  return !n.empty() && n.size() <= 3 &&
         std::all_of(n.begin(), n.end(), [](char c) { return c >= '0' && c <= '9'; });
}

/// The first IPv4 address `host` resolves to, or the resolver's complaint.
bool Resolve(const std::string& host, std::uint32_t* out, std::string* why) {
  if (const auto a = ParseIpv4(host)) {
    *out = *a;
    return true;
  }
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* result = nullptr;
  const int rc = ::getaddrinfo(host.c_str(), nullptr, &hints, &result);
  if (rc != 0 || !result) {
    *why = host + ": " + ::gai_strerror(rc);
    return false;
  }
  const auto* in = reinterpret_cast<const sockaddr_in*>(result->ai_addr);
  *out = ntohl(in->sin_addr.s_addr);
  ::freeaddrinfo(result);
  return true;
}

std::string Quoted(const std::vector<std::string>& hosts) {
  std::string s;
  for (const std::string& h : hosts) {
    if (!s.empty()) s.append(", ");
    s.append(1, '\'').append(h).append(1, '\'');
  }
  return s;
}

}  // namespace

const RobotAddress* NetworkConfig::Find(int id) const {
  for (const RobotAddress& r : robots)
    if (r.id == id) return &r;
  return nullptr;
}

std::vector<std::string> SeedTeamAddresses() {
  return {"172.16.49.0", "172.16.49.1", "127.0.0.1", "224.16.32.127", "224.16.32.49"};
}

std::vector<std::string> NetworkConfig::TeamAddresses() const {
  if (!refbox_team_addresses.empty()) return refbox_team_addresses;
  std::vector<std::string> out;
  const std::string league = refbox::TeamAddressForPeer(FormatIpv4(base_station));
  out.push_back(league.empty() ? std::string(refbox::kLoopbackTeam) : league);
  for (const std::string& a : SeedTeamAddresses())
    if (std::find(out.begin(), out.end(), a) == out.end()) out.push_back(a);
  return out;
}

bool NetworkConfig::resolved() const {
  if (refbox == 0) return false;
  return std::all_of(robots.begin(), robots.end(),
                     [](const RobotAddress& r) { return r.address != 0 || r.hosts.empty(); });
}

NetworkConfig ParseNetworkConfig(const Json& json, const std::string& file) {
  NetworkConfig c;
  c.file = file;
  JsonObject root(json, file, "");
  c.codec = root.String("codec", "native");
  const auto names = CodecNames();
  if (std::find(names.begin(), names.end(), c.codec) == names.end())
    root.Fail("codec", "unknown codec '" + c.codec + "'" + DidYouMean(c.codec, names) +
                           " (known: native, lar-text)");
  if (root.Has("base_station")) {
    JsonObject bs = root.Object("base_station");
    c.base_station = Address(bs, "address");
    bs.Finish();
  }
  if (root.Has("refbox")) {
    JsonObject rb = root.Object("refbox");
    if (rb.Has("address")) {
      const Json& a = rb.Get("address");
      if (a.is_array())
        rb.Fail("address", "expected one dotted IPv4 address or host name, got an array");
      c.refbox_host = Hosts(rb, "address").front();
      const auto dotted = ParseIpv4(c.refbox_host);
      c.refbox = dotted ? *dotted : 0;
    }
    if (rb.Has("port")) c.refbox_port = Port(rb, "port", true, 1);
    if (rb.Has("team_addresses")) {
      const Json& t = rb.Get("team_addresses");
      const std::string ptr = rb.PointerTo("team_addresses");
      if (!t.is_array() || t.empty())
        JsonFail(file, ptr,
                 "expected a non-empty array of RefBox team addresses (like \"224.16.32.49\")");
      for (std::size_t i = 0; i < t.size(); ++i) {
        const std::string p = JoinPointer(ptr, i);
        if (!t[i].is_string() || !IsTeamAddress(t[i].get<std::string>())) {
          std::string got = JsonTypeName(t[i]);
          if (t[i].is_string()) got = std::string(1, '\'').append(t[i].get<std::string>()) + "'";
          JsonFail(file, p,
                   "expected a RefBox team address, a dotted IPv4 address optionally with ':N' "
                   "(like \"224.16.32.49\"), got " +
                       got);
        }
        c.refbox_team_addresses.push_back(t[i].get<std::string>());
      }
    }
    rb.Finish();
  }
  if (root.Has("link")) {
    JsonObject l = root.Object("link");
    c.timing.timeout_s = l.Number("timeout_s", c.timing.timeout_s, 0.01, 60);
    c.timing.rate_window_s = l.Number("rate_window_s", c.timing.rate_window_s, 0.05, 60);
    c.timing.pid_ack_timeout_s =
        l.Number("pid_ack_timeout_s", c.timing.pid_ack_timeout_s, 0.001, 10);
    c.timing.pid_retries = l.Integer("pid_retries", c.timing.pid_retries, 0, 100);
    c.timing.start_period_s = l.Number("start_period_s", c.timing.start_period_s, 0, 60);
    l.Finish();
  }
  const Json& robots = root.Get("robots");
  const std::string robots_ptr = root.PointerTo("robots");
  if (!robots.is_array() || robots.empty())
    JsonFail(file, robots_ptr,
             "expected a non-empty array of robots, got " +
                 (robots.is_array() ? std::string("[]") : JsonTypeName(robots)));
  // Every bound endpoint must be unique: two sockets on one port would steal each other's data.
  // Robots named by host name are checked by name (two names may still meet at one address).
  std::map<std::pair<std::string, std::uint16_t>, std::string> bound;
  auto claim = [&](const std::string& host, std::uint16_t port, const std::string& pointer) {
    if (port == 0) return;
    auto [it, fresh] = bound.emplace(std::make_pair(host, port), pointer);
    if (!fresh)
      JsonFail(file, pointer,
               host + ":" + std::to_string(port) + " is already used by " + it->second);
  };
  const std::string bs = FormatIpv4(c.base_station);
  std::map<std::pair<std::string, std::uint16_t>, std::string>
      vision;  // TCP: a namespace of its own
  std::map<int, std::string> ids;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const std::string ptr = JoinPointer(robots_ptr, i);
    JsonObject r(robots[i], file, ptr);
    RobotAddress a;
    if (!r.Has("id")) r.Get("id");
    a.id = r.Integer("id", 0, 1, 255);
    if (auto [it, fresh] = ids.emplace(a.id, r.PointerTo("id")); !fresh)
      r.Fail("id", "robot id " + std::to_string(a.id) + " is already used by " + it->second);
    a.hosts = Hosts(r, "address");
    if (const auto dotted = ParseIpv4(a.hosts.front())) a.address = *dotted;
    a.report_port = Port(r, "report_port", true, 1);
    a.report_source_port = Port(r, "report_source_port", false, 0);
    a.command_port = Port(r, "command_port", true, 1);
    a.command_source_port = Port(r, "command_source_port", false, 0);
    a.debug_port = Port(r, "debug_port", true, 1);
    a.debug_robot_port = Port(r, "debug_robot_port", true, 1);
    a.vision_address = r.Find("vision_address") ? Address(r, "vision_address") : a.address;
    a.vision_port = Port(r, "vision_port", false, 1);
    if (r.Find("vision_address") && a.vision_port == 0)
      r.Fail("vision_address", "given without a vision_port");
    r.Finish();
    const std::string host = a.hosts.front();
    if (a.vision_port != 0) {
      const std::string vhost = r.Find("vision_address") ? FormatIpv4(a.vision_address) : host;
      if (auto [it, fresh] =
              vision.emplace(std::make_pair(vhost, a.vision_port), r.PointerTo("vision_port"));
          !fresh)
        r.Fail("vision_port",
               vhost + ":" + std::to_string(a.vision_port) + " is already used by " + it->second);
    }
    claim(bs, a.report_port, r.PointerTo("report_port"));
    claim(bs, a.command_source_port, r.PointerTo("command_source_port"));
    claim(bs, a.debug_port, r.PointerTo("debug_port"));
    claim(host, a.report_source_port, r.PointerTo("report_source_port"));
    claim(host, a.command_port, r.PointerTo("command_port"));
    claim(host, a.debug_robot_port, r.PointerTo("debug_robot_port"));
    c.robots.push_back(a);
  }
  if (root.Has("port_offset")) {
    const long offset = root.Integer("port_offset", 0, -65535, 65535);
    try {
      ApplyPortOffset(c, static_cast<int>(offset));
    } catch (const Error& e) {
      root.Fail("port_offset", e.what());
    }
  }
  root.Finish();
  return c;
}

void ApplyPortOffset(NetworkConfig& c, int offset) {
  if (offset == 0) return;
  auto shift = [&](std::uint16_t& port, const std::string& what) {
    if (port == 0) return;
    const long moved = static_cast<long>(port) + offset;
    if (moved < 1 || moved > 65535)
      throw Error("port offset " + std::to_string(offset) + " moves " + what + " " +
                  std::to_string(port) + " to " + std::to_string(moved) + ", outside 1..65535");
    port = static_cast<std::uint16_t>(moved);
  };
  shift(c.refbox_port, "the RefBox port");
  for (RobotAddress& a : c.robots) {
    const std::string robot = "robot " + std::to_string(a.id) + "'s ";
    shift(a.report_port, robot + "report_port");
    shift(a.report_source_port, robot + "report_source_port");
    shift(a.command_port, robot + "command_port");
    shift(a.command_source_port, robot + "command_source_port");
    shift(a.debug_port, robot + "debug_port");
    shift(a.debug_robot_port, robot + "debug_robot_port");
    shift(a.vision_port, robot + "vision_port");
  }
  c.port_offset += offset;
}

void ResolveHosts(NetworkConfig& c, bool offline) {
  for (std::size_t i = 0; i < c.robots.size(); ++i) {
    RobotAddress& a = c.robots[i];
    if (a.address != 0 || a.hosts.empty()) continue;
    std::string why;
    for (const std::string& h : a.hosts) {
      std::string w;
      if (Resolve(h, &a.address, &w)) break;
      why += (why.empty() ? "" : "; ") + w;
    }
    if (a.vision_address == 0) a.vision_address = a.address;  // a camera on the robot itself
    if (a.address != 0) continue;
    if (offline) {
      a.address = 0x7FFF0000u + static_cast<std::uint32_t>(i + 1);
      if (a.vision_address == 0) a.vision_address = a.address;
      continue;
    }
    throw Error((c.file.empty() ? std::string("network config") : c.file) + ": " +
                JoinPointer(JoinPointer("/robots", i), "address") + ": none of " + Quoted(a.hosts) +
                " resolves to an IPv4 address (" + why + ")");
  }
  if (c.refbox == 0) {
    std::string why;
    if (!Resolve(c.refbox_host, &c.refbox, &why)) {
      if (!offline)
        throw Error((c.file.empty() ? std::string("network config") : c.file) +
                    ": /refbox/address: '" + c.refbox_host +
                    "' does not resolve to an IPv4 address (" + why + ")");
      c.refbox = 0x7FFFFFFEu;
    }
  }
}

NetworkConfig LoadNetworkConfig(const std::string& path) {
  return ParseNetworkConfig(LoadJsonFile(path), path);
}

std::string DefaultNetworkConfigPath() {
  return ShareDir() + "/config/network/loopback.json";
}

NetworkConfig LoadNetworkConfigOrDefault(const std::string& path) {
  return LoadNetworkConfig(path.empty() ? DefaultNetworkConfigPath() : path);
}

Json MatchNetworkJson(const std::string& codec, int robots) {
  Json j = {{"codec", codec}, {"base_station", {{"address", "127.0.0.1"}}}};
  Json list = Json::array();
  for (int id = 1; id <= robots; ++id)
    list.push_back({{"id", id},
                    {"address", "127.0.0.1"},
                    {"report_port", 23000 + 10 * id},
                    {"command_port", 23100 + 10 * id},
                    {"debug_port", 23200 + id},
                    {"debug_robot_port", 23210 + id}});
  j["robots"] = list;
  return j;
}

}  // namespace pbs::link
