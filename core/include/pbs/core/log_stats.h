// Link statistics of a match log, per robot (the seed's Figure 71 as a table: packets, mean
// rate, longest gap, gaps over a threshold, loss): what `pbs log stats` prints. Loss is estimated
// from the received rate against the robots' nominal rate; when a SequenceDecoder is given (the
// codec knows where a packet's sequence number is), loss is also counted from sequence numbers.
// Datagrams the link dropped are counted from the log's drop records, and the time each robot
// was out of the strategy's world is read from the decision records: a robot whose genuine
// reports were lost in a flood is out of the world however many datagrams arrived for it.
// Not for decoding packets itself.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pbs/core/json.h"
#include "pbs/core/recorder.h"

namespace pbs {

/// The sequence number of one robot -> base station packet, or nullopt when it cannot be
/// decoded. Supplied by whoever knows the wire format (the codec).
using SequenceDecoder = std::function<std::optional<std::uint32_t>(std::string_view bytes)>;

struct LogStatsOptions {
  double expected_rate_hz = 25;                 ///< what a robot sends (seed 9.2: 25 Hz)
  double gap_threshold_s = 0.1;                 ///< a silence longer than this is a gap
  SequenceDecoder decode_sequence;              ///< optional
  std::uint64_t sequence_modulus = 1ull << 32;  ///< sequence numbers wrap here (lar-text: 128)
};

struct RobotLinkStats {
  int robot_id = 0;
  std::uint64_t packets_in = 0, packets_out = 0, bytes_in = 0, bytes_out = 0;
  std::uint64_t debug_packets = 0;       ///< both directions, debug channel
  double first_in_s = 0, last_in_s = 0;  ///< first and last packet received (0 when none)
  double mean_rate_hz = 0;               ///< packets received over the whole log's duration
  double active_rate_hz = 0;             ///< over first to last packet received
  /// Longest silence, counting from the log's start to the first packet and from the last
  /// packet to the log's end (a robot that joins late or leaves early shows it).
  double longest_gap_s = 0;
  double longest_gap_start_s = 0;
  int gaps_over_threshold = 0;
  double time_in_gaps_s = 0;  ///< total length of those gaps
  /// 1 - received / (expected rate x log duration), in [0, 1].
  double loss_from_rate = 0;
  /// With a decoder: lost / (lost + received) from sequence numbers.
  std::optional<double> loss_from_sequence;
  std::uint64_t sequence_lost = 0, sequence_duplicates = 0, sequence_reordered = 0;
  std::uint64_t undecodable = 0;
  /// Datagrams the link dropped (drop records), both channels, and by reason name.
  std::uint64_t dropped = 0;
  std::map<std::string, std::uint64_t> dropped_by_reason;
  /// Time the robot was not in the strategy's world: the spans between decision records whose
  /// robots do not include it, from the log's start (nullopt for a log without decisions that
  /// list their robots).
  std::optional<double> out_of_world_s;
  double longest_out_of_world_s = 0, longest_out_of_world_start_s = 0;
  std::uint64_t ticks_in_world = 0;  ///< decision records that include it
};

struct LogStats {
  double duration_s = 0;  ///< time of the last record
  std::uint64_t records = 0, packets = 0, refbox_in = 0, refbox_out = 0, decisions = 0;
  std::uint64_t unknown_records = 0;   ///< of a type this build does not know
  std::vector<RobotLinkStats> robots;  ///< by robot id
  std::string tail_problem;
  std::uint64_t ignored_bytes = 0;
  std::string skipped_summary;  ///< LogReader::SkippedSummary(): damaged records skipped
  std::uint64_t skipped_records = 0, skipped_bytes = 0;
  std::uint64_t unreadable_decisions = 0;  ///< decision records that are not a JSON object
  bool has_sequence = false;
};

/// Sets `options`' sequence decoder and modulus from the codec the log's header names (its network
/// config's "codec"), so loss is also counted from the reports' sequence numbers. Returns the
/// codec's name, or "" (options unchanged) when the header carries no network config this build
/// can read: loss is then estimated from the rate only.
std::string UseHeaderCodec(const LogHeader& header, LogStatsOptions& options);

/// Reads the log from its first record on.
LogStats ComputeLogStats(LogReader& reader, const LogStatsOptions& options = {});
Json LogStatsToJson(const LogStats& stats, const LogStatsOptions& options);
/// A table, one robot a line, as `pbs log stats` prints it.
std::string FormatLogStats(const LogStats& stats, const LogStatsOptions& options);

}  // namespace pbs
