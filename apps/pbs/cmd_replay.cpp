// `pbs replay LOG`: plays a match log back without a window and prints the recorded decisions,
// one JSON line per tick. With --config it re-runs the strategy on the recorded inputs
// (RerunTicks() with pbs::StationRerun) and reports the ticks that decide otherwise.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>

#include "commands.h"
#include "pbs/core/cli.h"
#include "pbs/core/config.h"
#include "pbs/core/decision_diff.h"
#include "pbs/core/error.h"
#include "pbs/core/json.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/recorder.h"
#include "pbs/core/replay.h"
#include "pbs/core/station.h"
#include "pbs/core/station_rerun.h"
#include "pbs/core/strategy.h"

namespace pbs::app {

namespace {

const char* DirectionName(LogDirection d) {
  return d == LogDirection::kIn ? "in" : d == LogDirection::kOut ? "out" : "none";
}

std::string Hex(const std::string& bytes) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  out.reserve(bytes.size() * 2);
  for (const char c : bytes) {
    out.push_back(digits[(static_cast<unsigned char>(c) >> 4) & 0xf]);
    out.push_back(digits[static_cast<unsigned char>(c) & 0xf]);
  }
  return out;
}

// A robot's skill in a decision, or "-" when the robot is not in it.
std::string SkillIn(const nlohmann::json& robot) {
  if (!robot.is_object()) return "-";
  const auto it = robot.find("skill");
  return it != robot.end() && it->is_string() ? it->get<std::string>() : "-";
}

// What the reader skipped and where a log ends early, on stderr.
void ReportDamage(const std::string& path, const ReplaySummary& s) {
  if (!s.skipped_summary.empty())
    std::cerr << "pbs replay: " << path << ": " << s.skipped_summary << "\n";
  if (!s.tail_problem.empty())
    std::cerr << "pbs replay: " << path << ": the log ends early: " << s.tail_problem << "; "
              << s.ignored_bytes << " bytes ignored\n";
  if (s.time_jumps > 0)
    std::cerr << "pbs replay: " << path << ": " << s.time_jumps << " time jump(s) longer than "
              << kMaxPacedGapS << " s were not waited for\n";
}

// --config: the strategy re-run on the recorded inputs, and where it decides otherwise.
int Rerun(LogReader& reader, const ReplayOptions& options, const ArgParser& p) {
  const StrategyConfig config = LoadStrategyConfigOrDefault(p.Value("--config"));
  PluginHost host;
  PreparePluginHost(host, config);
  Strategy strategy(config, host);
  LogHeader header = reader.header();
  if (p.Has("--network")) {
    std::ifstream in(p.Value("--network"), std::ios::binary);
    if (!in) throw Error(p.Value("--network") + ": cannot read the network config");
    header.network_config_path = p.Value("--network");
    header.network_config_text.assign(std::istreambuf_iterator<char>(in), {});
  }
  StationRerun rerun(header, strategy);
  const bool json = p.Has("--json");
  std::uint64_t leaf_changes = 0, play_changes = 0;
  std::map<int, std::uint64_t> robot_ticks;
  std::map<std::string, std::uint64_t> field_changes;
  const RerunSummary s = RerunTicks(
      reader, options, [&](const RecordedTick& in) { return rerun.Tick(in); },
      [&](const RecordedTick& in, const std::string& decision, bool same) {
        if (same) return;
        const DecisionDiff diff = DiffDecisions(in.recorded_decision, decision);
        leaf_changes += diff.game_leaf_changed;
        play_changes += diff.play_changed;
        for (const auto& r : diff.robots) {
          ++robot_ticks[r.id];
          for (const auto& f : r.changed) ++field_changes[f];
        }
        for (const auto& k : diff.other_keys) ++field_changes[k];
        if (json) {
          Json line{{"tick", in.index}, {"time_s", in.time_s}, {"diff", DiffToJson(diff)}};
          std::cout << line.dump(-1, ' ', false, Json::error_handler_t::replace) << "\n";
          return;
        }
        std::cout << "tick " << in.index << " at " << in.time_s << " s:";
        if (diff.game_leaf_changed)
          std::cout << " game leaf " << diff.game_leaf_recorded << " -> " << diff.game_leaf_fresh
                    << ";";
        if (diff.play_changed) std::cout << " play changed;";
        for (const auto& r : diff.robots) {
          std::cout << " robot " << r.id << ":";
          for (const auto& f : r.changed) {
            std::cout << " " << f;
            if (f == "skill") std::cout << " " << SkillIn(r.recorded) << " -> " << SkillIn(r.fresh);
          }
          std::cout << ";";
        }
        for (const auto& k : diff.other_keys) std::cout << " " << k << " changed;";
        std::cout << "\n";
      });
  Json robots = Json::object();
  for (const auto& [id, n] : robot_ticks) robots[std::to_string(id)] = n;
  Json fields = Json::object();
  for (const auto& [f, n] : field_changes) fields[f] = n;
  Json summary{{"ticks", s.same + s.different},
               {"same", s.same},
               {"different", s.different},
               {"game_leaf_changed", leaf_changes},
               {"play_changed", play_changes},
               {"robots_changed_ticks", robots},
               {"changes", fields},
               {"config", config.file},
               {"recorded_config", header.strategy_config_path}};
  if (!s.replay.tail_problem.empty()) summary["tail_problem"] = s.replay.tail_problem;
  if (!s.replay.skipped_summary.empty()) {
    summary["skipped_records"] = s.replay.skipped_damaged;
    summary["skipped_bytes"] = s.replay.skipped_bytes;
  }
  if (s.unreadable > 0) summary["unreadable_decisions"] = s.unreadable;
  if (json) {
    std::cout << Json{{"summary", summary}}.dump() << "\n";
  } else {
    std::cout << s.different << " of " << s.same + s.different
              << " ticks decide otherwise (game leaf changed in " << leaf_changes << ", play in "
              << play_changes << ")\n";
    for (const auto& [id, n] : robot_ticks)
      std::cout << "  robot " << id << ": " << n << " ticks changed\n";
  }
  ReportDamage(reader.path(), s.replay);
  if (s.unreadable > 0) {
    std::cerr << "pbs replay: " << s.first_unreadable
              << (s.unreadable > 1
                      ? " (and " + std::to_string(s.unreadable - 1) + " more not compared)"
                      : std::string(" (not compared)"))
              << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int RunReplay(const Args& args) {
  ArgParser p("pbs replay",
              "Plays a match log back without a window and prints the recorded decisions, one JSON "
              "line per tick; with --config, re-runs the strategy on the recorded inputs.",
              "LOG [--speed X] [--from S] [--to S] [--records] [--config FILE [--network FILE]] "
              "[--json]");
  p.Option("--config", "FILE", "strategy config to re-run the recorded inputs with")
      .Option("--network", "FILE",
              "network config for a re-run (default: the one in the log header)")
      .Option("--speed", "X", "1 replays at the match's pace, 2 twice as fast; 0 (default) at once")
      .Option("--from", "S", "skip records before S seconds into the log")
      .Option("--to", "S", "stop after S seconds into the log")
      .Switch("--records", "print every record (packets as hex, RefBox text), not only decisions")
      .Switch("--json", "print JSON for machines (the output is JSON lines either way)")
      .Positionals(1, 1);
  if (!p.Parse(args)) return 0;
  ReplayOptions options;
  options.speed = p.Number("--speed", 0, 0, 1000, "a factor");
  if (options.speed > 0 && options.speed < 0.01)
    throw UsageError("pbs replay: --speed expects 0 or a factor in [0.01, 1000], got '" +
                     p.Value("--speed") + "'");
  options.from_s = p.Number("--from", 0, 0, kMaxLogTimeS, "seconds");
  options.to_s = p.Number("--to", options.to_s, 0, kMaxLogTimeS, "seconds");
  if (options.to_s < options.from_s) throw UsageError("pbs replay: --to is before --from");
  const std::string path = p.positionals()[0];
  LogReader reader(path);
  if (p.Has("--config")) return Rerun(reader, options, p);
  const bool all = p.Has("--records");
  std::uint64_t bad = 0;
  const ReplaySummary summary = Replay(reader, options, [&](const LogRecord& r) {
    Json line = {{"time_s", r.time_s}};
    if (r.type == LogRecordType::kDecision) {
      Json decision;
      JsonParseError e;
      const bool parsed = TryParseJson(r.payload, decision, &e);
      if (!parsed || !decision.is_object()) {
        ++bad;
        std::cerr << "pbs replay: " << path << ": byte " << r.offset << ": the decision record is "
                  << (!parsed
                          ? "not JSON (" + e.message + ")"
                          : std::string("a JSON ") + decision.type_name() + ", expected an object")
                  << " (skipped)\n";
        return;
      }
      if (all) line["type"] = "decision";
      line["decision"] = std::move(decision);
    } else if (!all) {
      return;
    } else if (r.type == LogRecordType::kPacket) {
      line["type"] = "packet";
      line["direction"] = DirectionName(r.direction);
      line["channel"] = r.channel == LogChannel::kDebug ? "debug" : "game";
      line["robot"] = r.robot_id;
      line["bytes_hex"] = Hex(r.payload);
    } else if (r.type == LogRecordType::kRefbox) {
      line["type"] = "refbox";
      line["direction"] = DirectionName(r.direction);
      line["text"] = r.payload;
    } else {
      line["type"] = static_cast<int>(r.type);
    }
    std::cout << line.dump(-1, ' ', false, Json::error_handler_t::replace) << "\n";
    if (options.speed > 0) std::cout.flush();
  });
  ReportDamage(path, summary);
  return bad > 0 ? 1 : 0;
}

}  // namespace pbs::app
