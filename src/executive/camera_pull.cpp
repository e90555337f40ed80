#include "executive/camera_pull.h"

#include <algorithm>
#include <cmath>

namespace star::executive {

void CameraPull::step(double now_s, double k_per_s, double push_px_s, double on_s, double off_s) {
  last_moved_ = 0;
  last_dt_ = 0;
  if (n_ > 0 && now_s > last_t_) {
    const double dt = now_s - last_t_;
    const bool cancelled = off_s <= ignore_until_;  // the rest of a push cancel() dropped
    const double overlap = cancelled ? 0.0 : std::max(0.0, std::min(off_s, now_s) - std::max(on_s, last_t_));
    const double u = push_px_s * overlap;
    const double o = (o_ + u) * std::exp(-k_per_s * dt);
    last_moved_ = o_ + u - o;
    last_dt_ = dt;
    total_ += last_moved_;
    o_ = o;
  }
  last_t_ = now_s;
  last_off_ = off_s;
  ring_[head_] = {now_s, total_, o_};
  head_ = (head_ + 1) % kRing;
  n_ = std::min(n_ + 1, kRing);
}

const CameraPull::Entry* CameraPull::at_or_before(double t) const {
  for (int i = 0; i < n_; ++i) {  // newest first
    const Entry& e = ring_[(head_ - 1 - i + 2 * kRing) % kRing];
    if (e.t <= t + 1e-9) return &e;
  }
  return nullptr;
}

double CameraPull::moved_px(double t0_s, double t1_s) const {
  const Entry *a = at_or_before(t0_s), *b = at_or_before(t1_s);
  return a && b ? b->moved - a->moved : 0;
}

double CameraPull::mean_offset_px(double t0_s, double t1_s) const {
  double sum = 0;
  int n = 0;
  for (int i = 0; i < n_; ++i) {
    const Entry& e = ring_[i];
    if (e.t > t0_s + 1e-9 && e.t <= t1_s + 1e-9) { sum += e.offset; ++n; }
  }
  return n > 0 ? sum / n : 0;
}

}  // namespace star::executive
