// The camera's pull after the agent's own pushes: an efference copy.
// A camera that follows the player at the running speed and springs back
// to keep it at a home x (rate k, 1/s) scrolls the world faster than the
// player runs while the player is ahead of home: by k x its offset. The
// offset comes from the agent's own pushes (unicorn: a dash carries the
// unicorn ahead at a known extra speed for a moment), so the agent can
// predict it from what it pressed instead of reading it off the player's
// detected centre (which moves by 5-15 px between poses: 20-60 px/s at k=4).
// Per frame: the push's distance u over the interval, then the offset
// o' = (o + u) e^{-k dt}; the scroll the pull adds over the interval is
// o + u - o' (how far the camera moved beyond the running speed).
#pragma once
#include <array>

namespace star::executive {

class CameraPull {
 public:
  void reset() { *this = CameraPull{}; }
  // Advance to now_s: a push of push_px_s ran over [on_s, off_s) (empty: none).
  void step(double now_s, double k_per_s, double push_px_s, double on_s, double off_s);
  double offset_px() const { return o_; }
  // The push did not happen (the player is not where it would carry it):
  // the offset is dropped, and the rest of the last push given to step() is
  // ignored; what it added before stays.
  void cancel() { o_ = 0; ignore_until_ = last_off_; }
  // The scroll the pull added over the last step, per second (0 before two steps).
  double pull_px_s() const { return last_dt_ > 0 ? last_moved_ / last_dt_ : 0; }
  // The scroll it added over (t0, t1], px: both ends snap to the stored frames
  // at or before them (0 outside the ring).
  double moved_px(double t0_s, double t1_s) const;
  // Its mean offset over the frames in (t0, t1] (0: none).
  double mean_offset_px(double t0_s, double t1_s) const;

 private:
  static constexpr int kRing = 32;
  struct Entry {
    double t = 0, moved = 0, offset = 0;  // moved: the running total since reset
  };
  const Entry* at_or_before(double t) const;
  std::array<Entry, kRing> ring_{};
  int n_ = 0, head_ = 0;
  double o_ = 0, total_ = 0, last_t_ = 0, last_moved_ = 0, last_dt_ = 0;
  double last_off_ = -1e300, ignore_until_ = -1e300;
};

}  // namespace star::executive
