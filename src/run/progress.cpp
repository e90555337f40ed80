#include "run/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace star::run {

namespace {
std::string duration_text(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  long t = std::lround(s);
  char b[32];
  if (t >= 3600) std::snprintf(b, sizeof b, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else if (t >= 60) std::snprintf(b, sizeof b, "%ldm%02lds", t / 60, t % 60);
  else std::snprintf(b, sizeof b, "%lds", t);
  return b;
}
}  // namespace

ProgressBar::ProgressBar(int total, bool enabled, std::FILE* stream, double log_every_s)
    : total_(total), active_(enabled && stream), tty_(active_ && isatty(fileno(stream))), log_every_s_(log_every_s),
      stream_(stream), start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

ProgressBar::~ProgressBar() { finish(); }

std::string ProgressBar::line(int done, int total, double mean, double elapsed_s, const std::string& unit) {
  constexpr int kWidth = 30;
  int fill = total > 0 ? std::clamp(done * kWidth / total, 0, kWidth) : kWidth;
  std::string bar(fill, '#');
  bar.resize(kWidth, '.');
  double eta = done > 0 ? elapsed_s / done * (total - done) : -1;
  char b[160];
  std::snprintf(b, sizeof b, "[%s] %d/%d games, mean %.0f %s, ETA %s", bar.c_str(), done, total, mean,
                unit.c_str(), duration_text(eta).c_str());
  return b;
}

void ProgressBar::add(double score, const std::string& unit) {
  ++done_;
  sum_ += score;
  unit_ = unit;
  if (!active_) return;
  auto now = std::chrono::steady_clock::now();
  // A terminal: at most 10 redraws a second, and always the last one. A log:
  // a whole line every log_every_s, none at the end (the summary follows).
  const bool last = done_ >= total_;
  if (tty_ ? !last && now - last_draw_ < std::chrono::milliseconds(100)
           : last || now - last_draw_ < std::chrono::duration<double>(log_every_s_))
    return;
  last_draw_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  std::fprintf(stream_, tty_ ? "\r%s\x1b[K" : "%s\n", line(done_, total_, sum_ / done_, elapsed, unit_).c_str());
  std::fflush(stream_);
}

void ProgressBar::finish() {
  if (!active_) return;
  if (tty_ && done_ > 0) std::fputc('\n', stream_);
  active_ = false;
}

}  // namespace star::run
