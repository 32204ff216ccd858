#include "pbs/core/link/network_config.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/link/codec.h"
#include "pbs/core/link/transport.h"

namespace pbs::link {
namespace {

std::uint32_t Address(const JsonObject& o, const std::string& key) {
  const std::string text = o.String(key);
  const auto a = ParseIpv4(text);
  if (!a) o.Fail(key, "'" + text + "' is not a dotted IPv4 address (like 127.0.0.1)");
  return *a;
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

}  // namespace

const RobotAddress* NetworkConfig::Find(int id) const {
  for (const RobotAddress& r : robots)
    if (r.id == id) return &r;
  return nullptr;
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
    if (rb.Has("address")) c.refbox = Address(rb, "address");
    if (rb.Has("port")) c.refbox_port = Port(rb, "port", true, 1);
    rb.Finish();
  }
  if (root.Has("link")) {
    JsonObject l = root.Object("link");
    c.timing.timeout_s = l.Number("timeout_s", c.timing.timeout_s, 0.01, 60);
    c.timing.rate_window_s = l.Number("rate_window_s", c.timing.rate_window_s, 0.05, 60);
    c.timing.pid_ack_timeout_s =
        l.Number("pid_ack_timeout_s", c.timing.pid_ack_timeout_s, 0.001, 10);
    c.timing.pid_retries = l.Integer("pid_retries", c.timing.pid_retries, 0, 100);
    // lar-text ids wrap at 128 (5.1 s at 25 Hz); after half of that, "newer" and "older" are no
    // longer told apart, so a lost robot must be noticed sooner.
    if (c.codec == "lar-text" && c.timing.timeout_s > 2.5)
      l.Fail("timeout_s", FormatNumber(c.timing.timeout_s) +
                              " is too long for lar-text (its ids wrap at 128; at most 2.5 s)");
    l.Finish();
  }
  const Json& robots = root.Get("robots");
  const std::string robots_ptr = root.PointerTo("robots");
  if (!robots.is_array() || robots.empty())
    JsonFail(file, robots_ptr,
             "expected a non-empty array of robots, got " +
                 (robots.is_array() ? std::string("[]") : JsonTypeName(robots)));
  // Every bound endpoint must be unique: two sockets on one port would steal each other's data.
  std::map<Endpoint, std::string> bound;
  auto claim = [&](std::uint32_t address, std::uint16_t port, const std::string& pointer) {
    if (port == 0) return;
    const Endpoint e{address, port};
    auto [it, fresh] = bound.emplace(e, pointer);
    if (!fresh) JsonFail(file, pointer, e.ToString() + " is already used by " + it->second);
  };
  std::map<Endpoint, std::string> vision;  // TCP: a namespace of its own
  std::map<int, std::string> ids;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const std::string ptr = JoinPointer(robots_ptr, i);
    JsonObject r(robots[i], file, ptr);
    RobotAddress a;
    if (!r.Has("id")) r.Get("id");
    a.id = r.Integer("id", 0, 1, 255);
    if (auto [it, fresh] = ids.emplace(a.id, r.PointerTo("id")); !fresh)
      r.Fail("id", "robot id " + std::to_string(a.id) + " is already used by " + it->second);
    a.address = Address(r, "address");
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
    if (a.vision_port != 0) {
      const Endpoint e{a.vision_address, a.vision_port};
      if (auto [it, fresh] = vision.emplace(e, r.PointerTo("vision_port")); !fresh)
        r.Fail("vision_port", e.ToString() + " is already used by " + it->second);
    }
    claim(c.base_station, a.report_port, r.PointerTo("report_port"));
    claim(c.base_station, a.command_source_port, r.PointerTo("command_source_port"));
    claim(c.base_station, a.debug_port, r.PointerTo("debug_port"));
    claim(a.address, a.report_source_port, r.PointerTo("report_source_port"));
    claim(a.address, a.command_port, r.PointerTo("command_port"));
    claim(a.address, a.debug_robot_port, r.PointerTo("debug_robot_port"));
    c.robots.push_back(a);
  }
  root.Finish();
  return c;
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

}  // namespace pbs::link
