// One JSON loader, the RefBox framer or parser, or the log reader under libFuzzer; the define
// PBS_FUZZ_<target> picks which (tests/fuzz/CMakeLists.txt builds one binary each). Every input
// must be read or refused with pbs::Error: a crash, a hang, a sanitizer report, any other
// exception (nlohmann's type_error, std::out_of_range, bad_alloc) or a broken invariant (checked
// with Require) is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "pbs/core/config.h"
#include "pbs/core/crc32.h"
#include "pbs/core/decision_diff.h"
#include "pbs/core/error.h"
#include "pbs/core/formation.h"
#include "pbs/core/heat_map.h"
#include "pbs/core/json.h"
#include "pbs/core/link/network_config.h"
#include "pbs/core/log_stats.h"
#include "pbs/core/map_weights.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/recorder.h"
#include "pbs/core/refbox/protocol.h"
#include "pbs/core/refbox/script.h"
#include "pbs/core/refbox/world_state.h"
#include "pbs/core/replay.h"
#include "pbs/core/situation_stream.h"
#include "pbs/core/skill_registry.h"
#include "pbs/core/station.h"
#include "pbs/core/trees.h"
#include "pbs/core/world_json.h"

namespace {

[[maybe_unused]] void Require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "invariant broken: %s\n", what);
    std::abort();
  }
}

// Each target uses some of these helpers.
// A scratch folder of this process (the loaders that take a path read a real file).
[[maybe_unused]] const std::filesystem::path& Scratch() {
  static const std::filesystem::path dir = [] {
    const char* shm = "/dev/shm";
    std::filesystem::path base = std::filesystem::is_directory(shm)
                                     ? std::filesystem::path(shm)
                                     : std::filesystem::temp_directory_path();
    auto d = base / ("pbs-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

[[maybe_unused]] std::string WriteScratch(const std::string& name, std::string_view bytes) {
  const std::string path = (Scratch() / name).string();
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

[[maybe_unused]] pbs::PluginHost& Host() {
  static pbs::PluginHost* host = [] {
    auto* h = new pbs::PluginHost();
    h->AddStaticPlugins();
    return h;
  }();
  return *host;
}

[[maybe_unused]] std::vector<std::string> BaseMaps() {
  return Host().Names(pbs::sdk::PluginKind::kBaseMap);
}

// The built-in skills, loaded once (a tree's leaves name them).
[[maybe_unused]] std::shared_ptr<const pbs::SkillRegistry> Skills() {
  static const auto skills = pbs::SkillRegistry::Load(Host());
  return skills;
}

// One framed log record: length, a 16-byte record head (type, then the time in microseconds at
// byte 8), the payload, CRC-32 over all of it.
[[maybe_unused]] std::string Record(char type, char time_us, std::string_view payload) {
  std::string body(16, '\0');
  body[0] = type;
  body[8] = time_us;
  body.append(payload);
  std::string rec;
  const auto n = static_cast<std::uint32_t>(body.size());
  for (int i = 0; i < 4; ++i) rec.push_back(static_cast<char>((n >> (8 * i)) & 0xff));
  rec += body;
  const std::uint32_t crc = pbs::Crc32(rec);
  for (int i = 0; i < 4; ++i) rec.push_back(static_cast<char>((crc >> (8 * i)) & 0xff));
  return rec;
}

// A log of the preamble, a header whose JSON is `header`, and `records` after it.
[[maybe_unused]] std::string Log(std::string_view header, const std::string& records = "") {
  std::string b = "PBSLOG";
  b.push_back(1);
  b.push_back(0);
  return b + Record(1, 0, header) + records;  // 1: the header
}

// Everything a reader of logs does with one: stats, records, ticks, the re-run comparison.
[[maybe_unused]] void ReadLog(const std::string& path) {
  pbs::LogReader reader(path);
  std::uint64_t n = 0;
  for (pbs::LogRecord r; reader.Next(&r);) {
    ++n;
    Require(r.time_s >= 0 && r.time_s <= pbs::kMaxLogTimeS, "record time in range");
    Require(static_cast<unsigned>(r.direction) <= 2 && static_cast<unsigned>(r.channel) <= 2,
            "direction and channel in range");
  }
  Require(reader.skipped_bytes() + reader.ignored_bytes() <= reader.file_size(),
          "skipped bytes are bytes of the file");
  reader.Rewind();
  pbs::ComputeLogStats(reader);
  const pbs::RerunSummary s = pbs::RerunTicks(
      reader, {}, [](const pbs::RecordedTick& in) { return in.recorded_decision; },
      [](const pbs::RecordedTick& in, const std::string& fresh, bool) {
        pbs::DiffDecisions(in.recorded_decision, fresh);
      });
  Require(s.different == 0, "a decision compared with itself is the same");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::string text(bytes);
  try {
#if defined(PBS_FUZZ_json)
    pbs::Json ordered;
    nlohmann::json sorted;
    const bool a = pbs::TryParseJson(bytes, ordered);
    const bool b = pbs::TryParseJson(bytes, sorted);
    Require(a == b, "both document kinds accept the same texts");
    if (a) {
      // What parses prints and parses again to the same document (and copies: recursive).
      const pbs::Json copy = ordered;
      pbs::Json again;
      Require(pbs::TryParseJson(copy.dump(), again) && again == ordered, "dump round trip");
    }
#elif defined(PBS_FUZZ_situation)
    pbs::ForEachSituation(text, "fuzz.json", [](const pbs::Json& j, const std::string& label) {
      const pbs::sdk::World w = pbs::WorldFromSituation(j, label);
      // What it reads, it writes so that it reads again.
      try {
        const pbs::sdk::World back = pbs::WorldFromSituation(pbs::SituationToJson(w), label);
        Require(back.team.size() == w.team.size() && back.opponents.size() == w.opponents.size(),
                "a situation reads back the same");
      } catch (const pbs::Error& e) {
        std::fprintf(stderr, "%s\n", e.what());
        Require(false, "a situation read is written so that it reads again");
      }
    });
#elif defined(PBS_FUZZ_strategy_config)
    const pbs::StrategyConfig c = pbs::LoadStrategyConfig(WriteScratch("strategy.json", bytes));
    Require(c.cell_m >= 0.02 && c.cell_m <= 1.0, "cell size in range");
#elif defined(PBS_FUZZ_game_tree)
    pbs::Tree::Parse(text, "game.json", pbs::TreeKind::kGame,
                     {&Host(), BaseMaps(), nullptr, Skills()});
#elif defined(PBS_FUZZ_player_tree)
    pbs::Tree::Parse(text, "player.json", pbs::TreeKind::kPlayer,
                     {&Host(), BaseMaps(), nullptr, Skills()});
#elif defined(PBS_FUZZ_formations)
    const pbs::Formations f = pbs::LoadFormations(WriteScratch("formations.json", bytes), {});
    for (const auto& [name, formation] : f.all)
      Require(!formation.zones.empty() && formation.zones.size() <= pbs::kMaxZones, "zones");
#elif defined(PBS_FUZZ_network_config)
    pbs::link::ParseNetworkConfig(pbs::ParseJson(bytes, "network.json"), "network.json");
#elif defined(PBS_FUZZ_manifest)
    static const std::filesystem::path dir = Scratch() / "plugins";
    std::filesystem::create_directories(dir);
    WriteScratch("plugins/plugin.json", bytes);
    pbs::PluginHost host;
    host.ScanDir(dir.string(), true);
#elif defined(PBS_FUZZ_weights)
    static pbs::HeatMapEngine* engine = [] {
      auto* e = new pbs::HeatMapEngine(pbs::sdk::Field{}, 0.1, 1e-3);
      pbs::LoadBaseMaps(Host(), pbs::StrategyConfig{}, *e);
      return e;
    }();
    pbs::LoadWeightsFile(WriteScratch("weights.json", bytes), *engine);
#elif defined(PBS_FUZZ_log_header)
    ReadLog(WriteScratch("header.pbslog", Log(bytes)));
#elif defined(PBS_FUZZ_decision)
    // The input as a tick's decision record (type 4, at 64 us), after a header naming a network
    // config.
    const std::string rec = Record(4, 0x40, bytes);
    ReadLog(
        WriteScratch("decision.pbslog",
                     Log(R"({"format": 1, "pbs_version": "0.1.0", "git_commit": "fuzz"})", rec)));
#elif defined(PBS_FUZZ_log_reader)
    ReadLog(WriteScratch("reader.pbslog", bytes));
#elif defined(PBS_FUZZ_refbox_framer)
    // The first byte decides where the stream is cut into reads.
    if (size == 0) return 0;
    const std::size_t step = 1 + data[0] % 64;
    pbs::refbox::Framer framer;
    std::vector<std::string> messages;
    std::string_view rest = bytes.substr(1);
    while (!rest.empty()) {
      const std::size_t n = std::min(step, rest.size());
      framer.Feed(rest.substr(0, n), &messages);
      rest.remove_prefix(n);
      Require(framer.buffered_bytes() <= pbs::refbox::kMaxMessageBytes, "buffer bounded");
    }
    for (const std::string& m : messages)
      Require(m.find('\0') == std::string::npos && m.size() <= pbs::refbox::kMaxMessageBytes,
              "a message has no NUL and a bounded size");
#elif defined(PBS_FUZZ_refbox_parser)
    pbs::refbox::Parser parser;
    pbs::refbox::RefboxState state;
    if (auto e = parser.Parse(text)) {
      state.Apply(*e);
      Require(!e->robot_id || (*e->robot_id >= 1 && *e->robot_id <= 99), "robot id in range");
    } else {
      Require(parser.rejected() == 1 && !parser.last_error().empty(), "a refusal is said");
    }
    pbs::refbox::ValidateWorldState(text);  // what the emulator checks from a base station
#elif defined(PBS_FUZZ_refbox_script)
    pbs::refbox::ParseScript(text, "script.txt");
#else
#error "define PBS_FUZZ_<target> (see tests/fuzz/CMakeLists.txt)"
#endif
  } catch (const pbs::Error&) {
    // A refusal with a message: what hostile input should get.
  }
  return 0;
}
