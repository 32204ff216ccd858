// `pbs replay LOG`: plays a match log back without a window and prints the recorded decisions,
// one JSON line per tick. Re-running the strategy on the recorded inputs (--config) goes through
// RerunTicks() (pbs/core/replay.h) once the strategy tick is in the build.
#include <cstdio>
#include <iostream>

#include "commands.h"
#include "pbs/core/cli.h"
#include "pbs/core/error.h"
#include "pbs/core/json.h"
#include "pbs/core/recorder.h"
#include "pbs/core/replay.h"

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

}  // namespace

int RunReplay(const Args& args) {
  ArgParser p("pbs replay",
              "Plays a match log back without a window and prints the recorded decisions, one JSON "
              "line per tick; with --config, re-runs the strategy on the recorded inputs.",
              "LOG [--speed X] [--from S] [--to S] [--records] [--config FILE]");
  p.Option("--config", "FILE", "strategy config to re-run the recorded inputs with")
      .Option("--network", "FILE", "network config")
      .Option("--speed", "X", "1 replays at the match's pace, 2 twice as fast; 0 (default) at once")
      .Option("--from", "S", "skip records before S seconds into the log")
      .Option("--to", "S", "stop after S seconds into the log")
      .Switch("--records", "print every record (packets as hex, RefBox text), not only decisions")
      .Switch("--json", "print JSON for machines (the output is JSON lines either way)")
      .Positionals(1, 1);
  if (!p.Parse(args)) return 0;
  if (p.Has("--config"))
    throw Error(
        "re-running the strategy on a log needs the strategy tick, which is not in this "
        "build yet (see docs/roadmap.md)");
  ReplayOptions options;
  options.speed = p.Number("--speed", 0);
  options.from_s = p.Number("--from", 0);
  options.to_s = p.Number("--to", options.to_s);
  if (options.speed < 0) throw UsageError("pbs replay: --speed expects a factor >= 0");
  if (options.to_s < options.from_s) throw UsageError("pbs replay: --to is before --from");
  const std::string path = p.positionals()[0];
  LogReader reader(path);
  const bool all = p.Has("--records");
  std::uint64_t bad = 0;
  const ReplaySummary summary = Replay(reader, options, [&](const LogRecord& r) {
    Json line = {{"time_s", r.time_s}};
    if (r.type == LogRecordType::kDecision) {
      Json decision = Json::parse(r.payload, nullptr, /*allow_exceptions=*/false);
      if (decision.is_discarded()) {
        ++bad;
        std::cerr << "pbs replay: " << path << ": byte " << r.offset
                  << ": the decision record is not JSON (skipped)\n";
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
  if (!summary.tail_problem.empty())
    std::cerr << "pbs replay: " << path << ": the log ends early: " << summary.tail_problem << "; "
              << summary.ignored_bytes << " bytes ignored\n";
  return bad > 0 ? 1 : 0;
}

}  // namespace pbs::app
