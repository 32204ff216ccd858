#include "pbs/core/log_stats.h"

#include <algorithm>
#include <bitset>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <set>

#include "pbs/core/error.h"
#include "pbs/core/link/codec.h"
#include "pbs/core/link/network_config.h"
#include "pbs/core/messages.h"

namespace pbs {

namespace {

struct Tracker {
  RobotLinkStats s;
  double previous_in_s = -1;
  std::optional<std::uint64_t> previous_sequence;
  std::uint64_t sequence_received = 0;
};

void AddGap(RobotLinkStats& s, double from_s, double to_s, double threshold_s) {
  const double gap = to_s - from_s;
  if (gap > s.longest_gap_s) {
    s.longest_gap_s = gap;
    s.longest_gap_start_s = from_s;
  }
  if (gap > threshold_s) {
    ++s.gaps_over_threshold;
    s.time_in_gaps_s += gap;
  }
}

void CountSequence(Tracker& t, std::uint64_t seq, double gap_s, const LogStatsOptions& o) {
  const std::uint64_t m = std::max<std::uint64_t>(2, o.sequence_modulus);
  seq %= m;
  if (!t.previous_sequence) {
    t.previous_sequence = seq;
    ++t.sequence_received;
    return;
  }
  const std::uint64_t delta = (seq + m - *t.previous_sequence) % m;
  if (delta == 0) {
    ++t.s.sequence_duplicates;
    return;
  }
  if (delta > m / 2) {  // behind the newest: a late packet, already counted as lost
    ++t.s.sequence_reordered;
    return;
  }
  std::uint64_t lost = delta - 1;
  // A silence longer than half the sequence space wraps the counter unseen: trust the clock.
  const double by_time = gap_s * o.expected_rate_hz;
  if (by_time > static_cast<double>(m) / 2)
    lost = static_cast<std::uint64_t>(std::llround(by_time)) - 1;
  t.s.sequence_lost += lost;
  ++t.sequence_received;
  t.previous_sequence = seq;
}

// The ids of the robots in a decision record (its "robots": [{"id": 2, ...}, ...]), read from
// the SAX events without building the document: a match has tens of thousands of them.
using RobotIds = std::bitset<256>;

class RobotIdsReader {
 public:
  explicit RobotIdsReader(RobotIds& ids) : ids_(ids) {}
  bool object() const { return root_object_; }
  /// Whether the record has a top-level "robots" array (a decision of the strategy tick).
  bool has_robots() const { return has_robots_; }

  bool null() { return Value(); }
  bool boolean(bool) { return Value(); }
  bool number_integer(std::int64_t v) { return Id(v >= 0 ? static_cast<std::uint64_t>(v) : ~0ull); }
  bool number_unsigned(std::uint64_t v) { return Id(v); }
  bool number_float(double, const std::string&) { return Value(); }
  bool string(std::string&) { return Value(); }
  bool binary(nlohmann::json::binary_t&) { return Value(); }
  bool start_object(std::size_t) {
    if (depth_ == 0) root_object_ = true;
    Value();
    return ++depth_ <= kMaxDepth;
  }
  bool end_object() {
    --depth_;
    return true;
  }
  bool start_array(std::size_t) {
    const bool robots = next_is_robots_;
    Value();
    if (++depth_ > kMaxDepth) return false;
    if (robots) {
      robots_depth_ = depth_;
      has_robots_ = true;
    }
    return true;
  }
  bool end_array() {
    if (depth_ == robots_depth_) robots_depth_ = -1;
    --depth_;
    return true;
  }
  bool key(std::string& k) {
    next_is_robots_ = depth_ == 1 && k == "robots";
    next_is_id_ = robots_depth_ > 0 && depth_ == robots_depth_ + 1 && k == "id";
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::json::exception&) {
    return false;
  }

 private:
  static constexpr int kMaxDepth = 128;
  bool Value() {
    next_is_robots_ = next_is_id_ = false;
    return true;
  }
  bool Id(std::uint64_t v) {
    if (next_is_id_ && v < ids_.size()) ids_.set(v);
    return Value();
  }

  RobotIds& ids_;
  int depth_ = 0, robots_depth_ = -1;
  bool root_object_ = false, has_robots_ = false, next_is_robots_ = false, next_is_id_ = false;
};

std::string Fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

std::string UseHeaderCodec(const LogHeader& header, LogStatsOptions& options) {
  if (header.network_config_text.empty()) return "";
  Json net;
  if (!TryParseJson(header.network_config_text, net)) return "";
  std::shared_ptr<const link::Codec> codec;
  try {
    codec = link::MakeCodec(link::ParseNetworkConfig(net, "(log header)").codec);
  } catch (const Error&) {
    return "";  // a config or codec this build does not know: the rate estimate stays
  }
  options.sequence_modulus = codec->sequence_modulus();
  options.decode_sequence = [codec](std::string_view bytes) -> std::optional<std::uint32_t> {
    RobotReport report;
    const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data());
    if (!codec->DecodeReport({data, bytes.size()}, report).ok()) return std::nullopt;
    return report.sequence;
  };
  return std::string(codec->name());
}

LogStats ComputeLogStats(LogReader& reader, const LogStatsOptions& options) {
  reader.Rewind();
  LogStats stats;
  stats.has_sequence = static_cast<bool>(options.decode_sequence);
  std::map<int, Tracker> robots;
  auto robot = [&](int id) -> Tracker& {
    Tracker& t = robots[id];
    t.s.robot_id = id;
    return t;
  };
  // The robots the log's network config names are expected in the world from the start.
  if (!reader.header().network_config_text.empty()) {
    Json net;
    if (TryParseJson(reader.header().network_config_text, net)) {
      try {
        for (const link::RobotAddress& a : link::ParseNetworkConfig(net, "(log header)").robots)
          robot(a.id);
      } catch (const Error&) {
        // A header config this build cannot read still leaves the robots the log shows.
      }
    }
  }
  std::vector<std::pair<double, RobotIds>> decisions;
  for (LogRecord r; reader.Next(&r);) {
    ++stats.records;
    stats.duration_s = std::max(stats.duration_s, r.time_s);
    switch (r.type) {
      case LogRecordType::kPacket: {
        ++stats.packets;
        Tracker& t = robot(r.robot_id);
        if (r.channel == LogChannel::kDebug) {
          ++t.s.debug_packets;
          break;
        }
        if (r.direction == LogDirection::kOut) {
          ++t.s.packets_out;
          t.s.bytes_out += r.payload.size();
          break;
        }
        if (r.direction != LogDirection::kIn) break;
        ++t.s.packets_in;
        t.s.bytes_in += r.payload.size();
        const double since = t.previous_in_s < 0 ? r.time_s : r.time_s - t.previous_in_s;
        if (t.previous_in_s < 0) {
          t.s.first_in_s = r.time_s;
          AddGap(t.s, 0, r.time_s, options.gap_threshold_s);
        } else {
          AddGap(t.s, t.previous_in_s, r.time_s, options.gap_threshold_s);
        }
        t.previous_in_s = r.time_s;
        t.s.last_in_s = r.time_s;
        if (options.decode_sequence) {
          if (auto seq = options.decode_sequence(r.payload))
            CountSequence(t, *seq, since, options);
          else
            ++t.s.undecodable;
        }
        break;
      }
      case LogRecordType::kRefbox:
        ++(r.direction == LogDirection::kOut ? stats.refbox_out : stats.refbox_in);
        break;
      case LogRecordType::kDecision: {
        ++stats.decisions;
        RobotIds ids;
        RobotIdsReader ids_reader(ids);
        if (!nlohmann::json::sax_parse(r.payload, &ids_reader) || !ids_reader.object()) {
          ++stats.unreadable_decisions;
          break;
        }
        // A record without "robots" (not a strategy tick's) says nothing about the world.
        if (!ids_reader.has_robots()) break;
        decisions.emplace_back(r.time_s, ids);
        for (std::size_t id = 1; id < ids.size(); ++id)
          if (ids.test(id)) robot(static_cast<int>(id));
        break;
      }
      case LogRecordType::kDrops: {
        nlohmann::json counts;
        if (!TryParseJson(r.payload, counts) || !counts.is_object()) break;
        Tracker& t = robot(r.robot_id);
        for (const auto& [reason, n] : counts.items()) {
          if (!n.is_number_unsigned()) continue;
          t.s.dropped += n.get<std::uint64_t>();
          t.s.dropped_by_reason[reason] += n.get<std::uint64_t>();
        }
        break;
      }
      case LogRecordType::kHeader:
        break;
      default:
        ++stats.unknown_records;
        break;
    }
  }
  stats.tail_problem = reader.tail_problem();
  stats.ignored_bytes = reader.ignored_bytes();
  stats.skipped_summary = reader.SkippedSummary();
  stats.skipped_records = reader.skipped().size();
  stats.skipped_bytes = reader.skipped_bytes();
  for (auto& [id, t] : robots) {
    RobotLinkStats& s = t.s;
    if (!decisions.empty()) {
      double out = 0, run = 0, run_start = 0, previous = 0;
      for (const auto& [time_s, ids] : decisions) {
        const double span = std::max(0.0, time_s - previous);
        if (id >= 0 && static_cast<std::size_t>(id) < ids.size() &&
            ids.test(static_cast<std::size_t>(id))) {
          ++s.ticks_in_world;
          run = 0;
        } else {
          if (run == 0) run_start = previous;
          run += span;
          out += span;
          if (run > s.longest_out_of_world_s) {
            s.longest_out_of_world_s = run;
            s.longest_out_of_world_start_s = run_start;
          }
        }
        previous = std::max(previous, time_s);
      }
      s.out_of_world_s = out;
    }
    if (s.packets_in == 0) {
      AddGap(s, 0, stats.duration_s, options.gap_threshold_s);
    } else {
      AddGap(s, s.last_in_s, stats.duration_s, options.gap_threshold_s);
      if (s.last_in_s > s.first_in_s)
        s.active_rate_hz = static_cast<double>(s.packets_in - 1) / (s.last_in_s - s.first_in_s);
    }
    if (stats.duration_s > 0) {
      s.mean_rate_hz = static_cast<double>(s.packets_in) / stats.duration_s;
      const double expected = options.expected_rate_hz * stats.duration_s;
      if (expected > 0)
        s.loss_from_rate = std::clamp(1.0 - static_cast<double>(s.packets_in) / expected, 0.0, 1.0);
    }
    if (options.decode_sequence && t.sequence_received + s.sequence_lost > 0)
      s.loss_from_sequence = static_cast<double>(s.sequence_lost) /
                             static_cast<double>(s.sequence_lost + t.sequence_received);
    stats.robots.push_back(s);
  }
  return stats;
}

Json LogStatsToJson(const LogStats& stats, const LogStatsOptions& options) {
  Json robots = Json::array();
  for (const auto& s : stats.robots) {
    Json r = {{"robot", s.robot_id},
              {"packets_in", s.packets_in},
              {"packets_out", s.packets_out},
              {"bytes_in", s.bytes_in},
              {"bytes_out", s.bytes_out},
              {"debug_packets", s.debug_packets},
              {"first_in_s", s.first_in_s},
              {"last_in_s", s.last_in_s},
              {"mean_rate_hz", s.mean_rate_hz},
              {"active_rate_hz", s.active_rate_hz},
              {"longest_gap_s", s.longest_gap_s},
              {"longest_gap_start_s", s.longest_gap_start_s},
              {"gaps_over_threshold", s.gaps_over_threshold},
              {"time_in_gaps_s", s.time_in_gaps_s},
              {"loss_from_rate", s.loss_from_rate},
              {"dropped", s.dropped},
              {"dropped_by_reason", s.dropped_by_reason},
              {"out_of_world_s", s.out_of_world_s ? Json(*s.out_of_world_s) : Json(nullptr)},
              {"longest_out_of_world_s", s.longest_out_of_world_s},
              {"longest_out_of_world_start_s", s.longest_out_of_world_start_s},
              {"ticks_in_world", s.ticks_in_world}};
    if (stats.has_sequence) {
      r["loss_from_sequence"] = s.loss_from_sequence ? Json(*s.loss_from_sequence) : Json(nullptr);
      r["sequence_lost"] = s.sequence_lost;
      r["sequence_duplicates"] = s.sequence_duplicates;
      r["sequence_reordered"] = s.sequence_reordered;
      r["undecodable"] = s.undecodable;
    }
    robots.push_back(std::move(r));
  }
  return Json{{"duration_s", stats.duration_s},
              {"expected_rate_hz", options.expected_rate_hz},
              {"gap_threshold_s", options.gap_threshold_s},
              {"records", stats.records},
              {"packets", stats.packets},
              {"refbox_in", stats.refbox_in},
              {"refbox_out", stats.refbox_out},
              {"decisions", stats.decisions},
              {"unknown_records", stats.unknown_records},
              {"robots", robots},
              {"tail_problem", stats.tail_problem},
              {"ignored_bytes", stats.ignored_bytes},
              {"skipped_records", stats.skipped_records},
              {"skipped_bytes", stats.skipped_bytes},
              {"unreadable_decisions", stats.unreadable_decisions}};
}

std::string FormatLogStats(const LogStats& stats, const LogStatsOptions& options) {
  std::string out;
  out += "duration " + Fixed(stats.duration_s, 1) + " s, " + std::to_string(stats.records) +
         " records: " + std::to_string(stats.packets) + " packets, " +
         std::to_string(stats.refbox_in) + " RefBox in, " + std::to_string(stats.refbox_out) +
         " RefBox out, " + std::to_string(stats.decisions) + " decisions\n";
  const std::string gap_ms = Fixed(options.gap_threshold_s * 1000, 0);
  char line[256];
  std::snprintf(line, sizeof line, "%5s %8s %8s %9s %13s %11s %7s%s %9s %15s\n", "robot", "in",
                "out", "rate Hz", "longest gap s", ("gaps>" + gap_ms + "ms").c_str(), "loss",
                stats.has_sequence ? "  seq loss" : "", "dropped", "out of world s");
  out += line;
  for (const auto& s : stats.robots) {
    std::string seq;
    if (stats.has_sequence)
      seq = "  " + (s.loss_from_sequence ? Fixed(*s.loss_from_sequence * 100, 1) + "%" : "-");
    const std::string world = s.out_of_world_s ? Fixed(*s.out_of_world_s, 1) : "-";
    std::snprintf(line, sizeof line, "%5d %8llu %8llu %9.2f %13.3f %11d %6.1f%%%s %9llu %15s\n",
                  s.robot_id, static_cast<unsigned long long>(s.packets_in),
                  static_cast<unsigned long long>(s.packets_out), s.mean_rate_hz, s.longest_gap_s,
                  s.gaps_over_threshold, s.loss_from_rate * 100, seq.c_str(),
                  static_cast<unsigned long long>(s.dropped), world.c_str());
    out += line;
  }
  if (stats.robots.empty()) out += "no robot packets in this log\n";
  out += "loss is 1 - received / (" + Fixed(options.expected_rate_hz, 0) +
         " Hz x duration); gaps count from the log's start and to its end\n";
  if (std::any_of(stats.robots.begin(), stats.robots.end(),
                  [](const RobotLinkStats& s) { return s.out_of_world_s.has_value(); }))
    out += "out of world: time the robot was not in the strategy's world (decision records)\n";
  for (const auto& s : stats.robots)
    if (s.out_of_world_s && s.longest_out_of_world_s > 1.0)
      out += "robot " + std::to_string(s.robot_id) + " was out of the world for " +
             Fixed(s.longest_out_of_world_s, 1) + " s from " +
             Fixed(s.longest_out_of_world_start_s, 1) + " s" +
             (s.dropped > 0 ? " (" + std::to_string(s.dropped) + " datagrams dropped)" : "") + "\n";
  if (!stats.skipped_summary.empty()) out += "the log is damaged: " + stats.skipped_summary + "\n";
  if (stats.unreadable_decisions > 0)
    out += std::to_string(stats.unreadable_decisions) +
           " decision records are not JSON objects (not counted for the world)\n";
  if (!stats.tail_problem.empty())
    out += "the log ends early: " + stats.tail_problem + "; " +
           std::to_string(stats.ignored_bytes) + " bytes ignored\n";
  return out;
}

}  // namespace pbs
