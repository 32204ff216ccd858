// `pbs vision`: a robot's cameras from the command line (docs/vision.md), for scripts and for
// checking a robot at the venue: `--list` its cameras and overlays, or grab one frame `--out`
// a PNG or JPEG file. The robot is found where the network config's vision_address and
// vision_port say (or --address). Exit 2 for a bad command line, a bad file or a request the
// robot refuses (an unknown camera); 1 when the robot cannot be reached.
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "commands.h"
#include "pbs/core/cli.h"
#include "pbs/core/error.h"
#include "pbs/core/json.h"
#include "pbs/core/link/network_config.h"
#include "pbs/core/link/transport.h"
#ifdef PBS_HAVE_VISION
#include "pbs/vision/client.h"
#include "pbs/vision/image_codec.h"
#endif

namespace pbs::app {

#ifdef PBS_HAVE_VISION
namespace {

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

Json CameraJson(const vision::CameraInfo& c) {
  Json overlays = Json::array(), encodings = Json::array();
  for (const vision::OverlayInfo& o : c.overlays)
    overlays.push_back({{"name", o.name}, {"description", o.description}});
  for (vision::Encoding e : c.encodings) encodings.push_back(vision::ToString(e));
  Json j = {{"name", c.name},
            {"description", c.description},
            {"width", c.width},
            {"height", c.height},
            {"pixel_format", vision::ToString(c.format)},
            {"max_rate_hz", c.max_rate_hz},
            {"overlays", overlays},
            {"encodings", encodings}};
  if (c.format == vision::PixelFormat::kDepth16) {
    j["depth_unit_m"] = c.depth_unit_m;
    j["min_depth_m"] = c.min_depth_m;
    j["max_depth_m"] = c.max_depth_m;
  }
  return j;
}

std::string DetectionSummary(const std::vector<vision::Detection>& ds) {
  std::map<std::string, int> counts;
  for (const vision::Detection& d : ds) ++counts[vision::ToString(d.kind)];
  std::string out;
  for (const auto& [kind, n] : counts) {
    if (!out.empty()) out += ", ";
    out += std::to_string(n) + " " + (kind == "line" ? "line point" : kind) + (n == 1 ? "" : "s");
  }
  return out.empty() ? "none" : out;
}

// The robot refused the request (its fault is ours: exit 2) or could not be asked (exit 1).
[[noreturn]] void Rethrow(const vision::RpcError& e) {
  if (e.refused()) throw Error(e.what());
  throw std::runtime_error(e.what());
}

}  // namespace
#endif

int RunVision(const Args& args) {
  ArgParser p("pbs vision",
              "A robot's cameras over the vision service (gRPC, docs/vision.md): list them, or "
              "grab one frame into a PNG or JPEG file.",
              "[--network FILE | --address HOST:PORT] --robot N (--list [--json] | --camera NAME "
              "[--overlay A,B] --out FRAME.png|.jpg) [--timeout S]");
  p.Option("--network", "FILE",
           "network config naming each robot's vision_address and vision_port (default "
           "config/network/loopback.json)")
      .Option("--address", "HOST:PORT", "ask this address instead of the network config's")
      .Option("--robot", "N", "the robot's id")
      .Switch("--list", "print the robot's cameras and their overlays")
      .Switch("--json", "with --list: as JSON")
      .Option("--camera", "NAME", "the camera to grab a frame of")
      .Option("--overlay", "A,B", "overlays to draw into the frame, comma separated")
      .Option("--out", "FILE", "where the frame goes: .png (any camera) or .jpg/.jpeg")
      .Option("--timeout", "S", "give up after this many seconds (default 5)")
      .Epilog(
          "Exit status: 0 done, 2 a bad command line or file or a request the robot "
          "refuses, 1 the robot cannot be reached.");
  if (!p.Parse(args)) return 0;
  if (!p.Has("--robot")) throw UsageError("pbs vision: --robot N is required");
  const long robot = p.Integer("--robot", 0);
  if (robot < 1 || robot > 255) throw UsageError("--robot: expected 1 .. 255");
  const bool list = p.Has("--list");
  if (list == p.Has("--camera"))
    throw UsageError("pbs vision: expected --list or --camera NAME (one of them)");
  if (p.Has("--camera") && !p.Has("--out"))
    throw UsageError("pbs vision: --camera needs --out FRAME.png (or .jpg)");
  if (list && (p.Has("--out") || p.Has("--overlay")))
    throw UsageError("pbs vision: --list takes no --out or --overlay");
  if (p.Has("--json") && !list) throw UsageError("pbs vision: --json is for --list");
  if (p.Has("--address") && p.Has("--network"))
    throw UsageError("pbs vision: --address excludes --network");
  const double timeout_s = p.Number("--timeout", 5);
  if (!(timeout_s > 0) || timeout_s > 3600)
    throw UsageError("--timeout: expected seconds, more than 0");
  const std::string out_path = p.Value("--out");
  if (!out_path.empty() && !out_path.ends_with(".png") && !out_path.ends_with(".jpg") &&
      !out_path.ends_with(".jpeg"))
    throw UsageError("--out: expected a file name ending in .png, .jpg or .jpeg, not '" + out_path +
                     "'");

  std::string target = p.Value("--address");
  if (target.empty()) {
    const link::NetworkConfig net = link::LoadNetworkConfigOrDefault(p.Value("--network"));
    const std::string file = net.file.empty() ? "the network config" : net.file;
    const link::RobotAddress* a = net.Find(static_cast<int>(robot));
    if (!a) throw Error(file + ": /robots: no robot " + std::to_string(robot));
    if (a->vision_port == 0)
      throw Error(file + ": robot " + std::to_string(robot) +
                  " has no vision_port (where it serves its cameras, docs/network.md)");
    target = link::FormatIpv4(a->vision_address) + ":" + std::to_string(a->vision_port);
  }

#ifndef PBS_HAVE_VISION
  (void)timeout_s;
  throw std::runtime_error(
      "this pbs was built without the vision service (gRPC): " PBS_VISION_MISSING
      " were not found when it was configured; install them and configure again");
#else
  vision::Client client(target);
  if (list) {
    std::vector<vision::CameraInfo> cams;
    try {
      cams = client.ListCameras(static_cast<int>(robot), timeout_s);
    } catch (const vision::RpcError& e) {
      Rethrow(e);
    }
    if (p.Has("--json")) {
      Json j = {{"robot", robot}, {"address", target}, {"cameras", Json::array()}};
      for (const auto& c : cams) j["cameras"].push_back(CameraJson(c));
      std::cout << j.dump(2) << "\n";
      return 0;
    }
    std::cout << "robot " << robot << " at " << target << ": " << cams.size()
              << (cams.size() == 1 ? " camera" : " cameras") << "\n";
    for (const auto& c : cams) {
      std::string encodings;
      for (vision::Encoding e : c.encodings) {
        if (!encodings.empty()) encodings += ' ';
        encodings += vision::ToString(e);
      }
      std::cout << "  " << c.name << "  " << c.width << "x" << c.height << " "
                << vision::ToString(c.format) << ", up to " << FormatNumber(c.max_rate_hz)
                << " Hz, " << encodings << ": " << c.description << "\n";
      for (const auto& o : c.overlays)
        std::cout << "    --overlay " << o.name << ": " << o.description << "\n";
    }
    return 0;
  }

  vision::StreamOptions o;
  o.request = {static_cast<int>(robot), p.Value("--camera"), SplitList(p.Value("--overlay"))};
  o.rate_hz = 1;
  o.encodings = {out_path.ends_with(".png") ? vision::Encoding::kPng : vision::Encoding::kJpeg};
  vision::ReceivedFrame f;
  try {
    f = client.Grab(o, timeout_s);
  } catch (const vision::RpcError& e) {
    Rethrow(e);
  }
  if (f.encoding != o.encodings[0])
    throw std::runtime_error(target + ": asked for " + vision::ToString(o.encodings[0]) +
                             ", the robot sent " + vision::ToString(f.encoding));
  try {
    vision::DecodeImage(f.data);  // a broken file is the robot's fault: say so, write nothing
  } catch (const Error& e) {
    throw std::runtime_error(target + ": the frame does not decode: " + e.what());
  }
  std::ofstream out(out_path, std::ios::binary);
  out.write(f.data.data(), static_cast<std::streamsize>(f.data.size()));
  out.close();
  if (!out) throw Error("--out: cannot write " + out_path);
  std::string overlays;
  for (const std::string& ov : o.request.overlays) overlays += " + " + ov;
  std::cout << out_path << ": robot " << robot << " " << o.request.camera << overlays << ", "
            << f.width << "x" << f.height << " " << vision::ToString(f.format) << " "
            << vision::ToString(f.encoding) << ", " << f.data.size() << " bytes, "
            << std::lround((f.received_unix_s - f.capture_unix_s) * 1000)
            << " ms after capture; detections: " << DetectionSummary(f.detections) << "\n";
  return 0;
#endif
}

}  // namespace pbs::app
