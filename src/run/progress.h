// A one-line progress bar on stderr for long evaluations: games done / total,
// the running mean score (rooftop: metres; unicorn: points) and the time
// left. When stderr is not a terminal (logs, CI, pipes) the same line, whole,
// at most once a minute, so that a long batch is not silent and a short one
// prints nothing. Quiet when asked.
#pragma once
#include <chrono>
#include <cstdio>
#include <string>

namespace star::run {

class ProgressBar {
 public:
  // `enabled` false: never prints. `log_every_s`: on a stream that is not a
  // TTY, the seconds between whole lines.
  ProgressBar(int total, bool enabled, std::FILE* stream = stderr, double log_every_s = 60);
  ~ProgressBar();
  // One more game finished with this score, in `unit` ("m": a distance,
  // "points"). Thread-compatible: call under the caller's lock.
  void add(double score, const std::string& unit = "m");
  void finish();  // ends the line (once)
  bool active() const { return active_; }
  // The line it would print after `done` games, `mean` (in `unit`), `elapsed_s` seconds (for tests).
  static std::string line(int done, int total, double mean, double elapsed_s, const std::string& unit = "m");

 private:
  int total_, done_ = 0;
  double sum_ = 0;
  std::string unit_ = "m";
  bool active_, tty_;
  double log_every_s_;
  std::FILE* stream_;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace star::run
