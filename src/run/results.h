// Evaluation results: one JSON line per game (JSONL), written by `star-rt eval`
// and read, validated and merged by `star-rt report`. Shards of one batch are
// separate files; merging refuses a seed that appears twice. Every statistic
// the report shows is computed here (tools/report.py only draws).
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/json.h"
#include "core/stats.h"  // median_of, percentile_of
#include "core/status.h"

namespace star::run {

// How well the agent's perception matched the truth over one game (summable).
struct PerceptionTally {
  std::vector<std::string> classes;  // class names, index = class id
  std::vector<int64_t> present, found, false_positives;
  int64_t frames = 0;
  // Scroll-speed estimate minus truth (frame px/s), histogram with fixed bins
  // so that shards merge exactly: kSpeedBins bins of kSpeedBinPxS from
  // -kSpeedRangePxS, plus under- and overflow at both ends.
  static constexpr double kSpeedBinPxS = 10, kSpeedRangePxS = 200;
  static constexpr int kSpeedBins = 40;
  std::vector<int64_t> speed_hist;  // kSpeedBins + 2 entries, or empty when no estimate
  int64_t speed_n = 0;
  double speed_abs_sum = 0;  // sum of |error| (px/s)
  int64_t speed_within_50 = 0;

  void init(std::vector<std::string> class_names);
  void add_speed_error(double err_px_s);
  void merge(const PerceptionTally& o);  // o's classes must equal ours
  bool has_detection() const { return frames > 0 && !present.empty(); }
  bool has_speed() const { return speed_n > 0; }
};

// One run of a game that gives several (unicorn: its three wishes, whose
// scores add up to the game's).
struct RunRecord {
  double score = 0;      // the run's own points
  std::string cause;     // the game's cause of death, or "truncated"
  double seconds = 0;    // game seconds from the run's start to its end
};

// One game of an evaluation.
struct GameRecord {
  uint64_t seed = 0;
  std::string game, player, mode;  // mode: virtual, fixed, realtime, or truth (ground-truth players)
  double latency_ms = 0;           // mode fixed: the charge per agent step
  double score = 0, distance_m = 0;
  int64_t frames = 0;
  double game_seconds = 0;
  std::string cause;               // the game's cause of death, or "truncated"
  bool truncated = false;
  std::vector<double> press_ms;    // each jump key press, ms of game time
  int64_t obstacle_hits = -1;      // obstacles run into (rooftop: crates); -1: the game does not count them
  std::vector<RunRecord> runs;     // games with several runs only (empty otherwise)
  // Agent timing (pixel agents only).
  bool has_agent = false;
  int64_t agent_steps = 0;
  double agent_ms_median = 0, agent_ms_p99 = 0, agent_ms_mean = 0;
  std::map<std::string, double> stage_ms_median, stage_ms_p99;
  // Perception against the truth (agents that expose it).
  bool has_perception = false;
  PerceptionTally perception;
};

Json to_json(const GameRecord& r);
// Validates every field; the message names the field and what was expected.
Result<GameRecord> record_from_json(const Json& j);

// A line that could not be read: where and why (reported, then skipped).
struct LineIssue {
  std::string file;
  int64_t line = 0;
  std::string message;
  std::string to_string() const { return file + ":" + std::to_string(line) + ": " + message; }
};

struct LoadedRecords {
  std::vector<GameRecord> records;  // sorted by seed
  std::vector<LineIssue> skipped;   // malformed or truncated lines
  std::vector<std::string> files;
};

// Reads and merges JSONL files. Malformed lines are collected in `skipped`
// (never silently dropped); a duplicate seed, a file that cannot be opened or
// mixed games/players/modes are errors.
Result<LoadedRecords> load_results(const std::vector<std::string>& paths);

// The figures `star-rt eval` prints and the report's summary table.
Json summarize(const std::vector<GameRecord>& records);

// Every statistic of the report (its --json output and tools/report.py's input).
struct ReportOptions {
  std::string jump_model_path;  // empty or missing file: no jump-model section
};
Result<Json> build_report(const LoadedRecords& loaded, const ReportOptions& options);

// Writes DIR/stats.json, runs `python3 <script> DIR/stats.json DIR` for the
// PNGs, then DIR/report.md and DIR/report.html.
Status write_report(const Json& report, const std::string& dir, const std::string& script);

}  // namespace star::run
