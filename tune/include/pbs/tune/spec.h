// The tuning spec of `pbs tune` (docs/tuning.md, "The spec"): which numbers of a strategy config
// the tuner may change and within which bounds — base-map weights of a player tree's states,
// and parameters of condition, formula or base-map plugins (the shot and pass hysteresis) — and
// the writer that turns one vector of values into a strategy config and player tree on disk, in
// the format the GUI edits.
//
// Not for the search (tuner.h) nor for playing matches (evaluate.h).
//
// @code
//   pbs::tune::TuningSpec spec = pbs::tune::LoadTuningSpec("config/tuning/default.json", start,
//   host); pbs::tune::CandidateWriter writer(spec, start); pbs::StrategyConfig tuned =
//   writer.Write(spec.StartValues(), "out/tuned");  // strategy.json, player.json
// @endcode
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "pbs/core/config.h"
#include "pbs/core/json.h"
#include "pbs/core/plugin_host.h"

namespace pbs::tune {

/// One tuned number.
struct TunedParam {
  enum class Kind { kWeight, kPluginParam };
  Kind kind = Kind::kWeight;
  std::string state, map;     ///< kWeight: the player state (leaf name) and the base map
  std::string leaf_pointer;   ///< kWeight: JSON pointer of the state's leaf in the tree file
  std::string plugin, param;  ///< kPluginParam: the plugin and its parameter
  double min = 0, max = 1;    ///< bounds (default: the declared range; weights [0, 1])
  double start = 0;           ///< its value in the starting config
  bool integer = false;       ///< an integer parameter: rounded when written
  /// "OurBall/InPath/MyBall/Goal:forward_field" or "goal.threshold".
  std::string Name() const;
};

struct TuningSpec {
  std::string file;
  std::vector<TunedParam> params;
  /// Every parameter's start value.
  std::vector<double> StartValues() const;
  /// Values in [min, max] <-> the unit box the optimiser searches (each bound maps to 0 and 1).
  std::vector<double> ToUnit(const std::vector<double>& values) const;
  std::vector<double> FromUnit(const std::vector<double>& unit) const;
};

/// Reads a spec against the starting config `start` (its player tree's states and weights, its
/// plugins' declarations through `host`, which must be prepared for it). Throws pbs::Error
/// "FILE: POINTER: ..." for an unknown key, state, map, plugin or parameter (with
/// did-you-mean), a boolean parameter, bounds outside the declared range or reversed, a start
/// value outside the bounds, or a number tuned twice.
TuningSpec LoadTuningSpec(const std::string& path, const StrategyConfig& start, PluginHost& host);
TuningSpec ParseTuningSpec(const Json& json, const std::string& file, const StrategyConfig& start,
                           PluginHost& host);

/// Writes candidates: the starting config's file with the tuned plugin parameters set and its
/// player tree pointing at a copy of the starting tree with the tuned weights set (everything
/// else in both files kept; other paths rewritten relative to the new folder).
class CandidateWriter {
 public:
  /// Reads the starting config's file and player tree (throws pbs::Error naming them).
  CandidateWriter(const TuningSpec& spec, const StrategyConfig& start);
  ~CandidateWriter();
  CandidateWriter(const CandidateWriter&) = delete;
  CandidateWriter& operator=(const CandidateWriter&) = delete;

  /// `values` (one per spec parameter, clamped to its bounds; weights and numbers rounded to
  /// 1e-4, integers to whole numbers) written as `dir`/strategy.json and `dir`/player.json
  /// (the folder is created); returns the config read back from there (LoadStrategyConfig).
  StrategyConfig Write(const std::vector<double>& values, const std::string& dir) const;
  /// What Write() stores for `values`: clamped and rounded.
  std::vector<double> Written(const std::vector<double>& values) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pbs::tune
