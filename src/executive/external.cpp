#include "executive/external.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "executive/roof_end.h"

namespace star::executive {

DisplacementVote vote_displacement(const memory::Blackboard& cur, const memory::Blackboard& prev,
                                   const DisplacementVoteDef& def, std::vector<float>& cand, std::vector<int>& hist) {
  cand.clear();
  auto consider = [&](float d) {
    if (d <= 0.5f && d >= -def.max_dx_px) cand.push_back(std::min(d, 0.0f));
  };
  // The foreground's columns, in each frame: between two edges that span the
  // view's height, as far apart as a girder or bar is wide.
  std::array<std::vector<std::pair<float, float>>, 2> fg;
  if (def.foreground_span > 0 && def.frame_height > 0) {
    const float span = def.foreground_span * static_cast<float>(def.frame_height);
    std::vector<float> xs;
    for (int f = 0; f < 2; ++f) {
      xs.clear();
      for (const auto& l : (f == 0 ? cur : prev).lines)
        if (wall_line(l, span, 3.0f)) xs.push_back(0.5f * (l.x1 + l.x2));
      std::sort(xs.begin(), xs.end());
      for (size_t a = 0; a < xs.size(); ++a)
        for (size_t b = a + 1; b < xs.size() && xs[b] - xs[a] <= def.foreground_max_w_px; ++b)
          if (xs[b] - xs[a] >= def.foreground_min_w_px) fg[f].push_back({xs[a] - 6.0f, xs[b] + 6.0f});
    }
  }
  auto in_fg = [&](int f, float x) {
    for (const auto& c : fg[f])
      if (x >= c.first && x <= c.second) return true;
    return false;
  };
  for (const auto& a : cur.detections) {
    if (a.class_id == def.exclude_class || in_fg(0, a.x)) continue;
    for (const auto& b : prev.detections)
      if (b.class_id == a.class_id && std::fabs(a.y - b.y) <= def.y_tol_px && !in_fg(1, b.x)) consider(a.x - b.x);
  }
  const float right = static_cast<float>(def.frame_width) - def.border_px;
  for (const auto& a : cur.lines)
    for (const auto& b : prev.lines) {
      if (std::fabs(a.y1 - b.y1) > def.y_tol_px || std::fabs(a.y2 - b.y2) > def.y_tol_px) continue;
      // Only real ends move with the world; an end clipped by the frame border does not.
      if (a.x1 > def.border_px && b.x1 > def.border_px && !in_fg(0, a.x1) && !in_fg(1, b.x1)) consider(a.x1 - b.x1);
      if (a.x2 < right && b.x2 < right && !in_fg(0, a.x2) && !in_fg(1, b.x2)) consider(a.x2 - b.x2);
    }
  DisplacementVote v;
  v.candidates = static_cast<int>(cand.size());
  if (cand.empty()) return v;
  const int nb = static_cast<int>(std::ceil(def.max_dx_px)) + 2;
  hist.assign(static_cast<size_t>(nb), 0);
  for (float d : cand) hist[std::min(nb - 1, static_cast<int>(std::lround(-d)))]++;
  int best_score = 0;
  for (int b = 0; b < nb; ++b) {
    const int s = hist[b] + (b > 0 ? hist[b - 1] : 0) + (b + 1 < nb ? hist[b + 1] : 0);
    best_score = std::max(best_score, s);
  }
  if (best_score <= 1) {
    // All displacements unique: the minimum move (paper).
    float m = cand[0];
    for (float d : cand) if (std::fabs(d) < std::fabs(m)) m = d;
    v.valid = true;
    v.dx = m;
    v.support = 1;
    return v;
  }
  // The distant skyline scrolls slower (parallax) and has many edges; the
  // playfield is what moves fastest. So: the largest move that several
  // features agree on, if enough of them do, else the most agreed one.
  const int need = std::min(best_score, std::max(3, static_cast<int>(std::ceil(def.fastest_share * best_score))));
  int best_bin = -1;
  for (int b = nb - 1; b >= 0 && best_bin < 0; --b) {
    const int s = hist[b] + (b > 0 ? hist[b - 1] : 0) + (b + 1 < nb ? hist[b + 1] : 0);
    if (s >= need) best_bin = b;
  }
  double sum = 0;
  int n = 0;
  for (float d : cand)
    if (std::fabs(-d - best_bin) <= 1.5f) { sum += d; ++n; }
  v.valid = true;
  v.dx = static_cast<float>(sum / n);
  v.support = n;
  return v;
}

void SpeedEstimator::push(float dx, double dt, double t_s) {
  if (dt <= 0) return;
  s_[head_] = Sample{t_s, -dx / dt, -dx, dt};
  head_ = (head_ + 1) % kMaxFrames;
  n_ = std::min(n_ + 1, kMaxFrames);
}

void SpeedEstimator::scale(double factor) {
  for (Sample& x : s_) {
    x.speed *= factor;
    x.dx *= factor;
  }
}

static double median_of(double* v, int n) {
  if (n <= 0) return 0;
  double* mid = v + n / 2;
  std::nth_element(v, mid, v + n);
  if (n % 2 == 1) return *mid;
  const double hi = *mid;
  const double lo = *std::max_element(v, mid);
  return 0.5 * (lo + hi);
}

double SpeedEstimator::level(double* t_level) const {
  const int n = std::min(n_, frames_);
  for (int i = 0; i < n; ++i) scratch_[i] = back(i).speed;
  double m = 0;
  if (middle_share > 0) {
    std::sort(scratch_.begin(), scratch_.begin() + n);
    const int drop = std::clamp(static_cast<int>(n * (1 - middle_share) / 2), 0, (n - 1) / 2);
    for (int i = drop; i < n - drop; ++i) m += scratch_[i];
    m /= n - 2 * drop;
  } else {
    m = median_of(scratch_.data(), n);
  }
  *t_level = 0.5 * (back(0).t + back(n - 1).t);  // the median's time, for a steady trend
  const int k = recent;
  if (k < 1 || n < std::max(k + 1, 3)) return m;
  bool above = true, below = true;
  double d = 0, dt = 0, t = 0;
  for (int i = 0; i < k; ++i) {
    const Sample& x = back(i);
    above &= x.speed > m + change_px_s;
    below &= x.speed < m - change_px_s;
    d += x.dx;
    dt += x.dt;
    t += x.t;
  }
  if (!(above || below) || dt <= 0) return m;
  *t_level = t / k;
  return d / dt;  // the recent frames' mean speed
}

double SpeedEstimator::trend() const {
  // Theil-Sen: the median of the pairwise slopes over the whole history.
  int m = 0;
  for (int i = 0; i < n_; ++i)
    for (int j = i + 1; j < n_; ++j) {
      const Sample &a = back(j), &b = back(i);  // a older
      if (b.t - a.t > 1e-6) slopes_[m++] = (b.speed - a.speed) / (b.t - a.t);
    }
  const double lo = std::isnan(min_trend_px_s2) ? -max_trend_px_s2 : std::clamp(min_trend_px_s2, -max_trend_px_s2, max_trend_px_s2);
  if (m == 0) return lo > 0 ? lo : 0;
  return std::clamp(median_of(slopes_.data(), m), lo, max_trend_px_s2);
}

double SpeedEstimator::speed_px_s() const { return n_ == 0 ? 0 : speed_at(back(0).t); }

double SpeedEstimator::speed_at(double now_s) const {
  if (n_ == 0) return 0;
  double t_level = now_s;
  const double v = level(&t_level);
  if (max_trend_px_s2 <= 0) return v;  // no trend: skip the O(n^2) slopes
  return v + trend() * (now_s - t_level);
}

void SpeedTracker::relock(double v, const SpeedTrackDef& def) {
  locked_ = true;
  speed_ = std::min(v, def.max_px_s);
  lag_ = 0;
  lost_ = 0;
  ring_n_ = ring_head_ = 0;
}

bool parse_accel_steps(const std::string& text, SpeedTrackDef& def) {
  def.accel_steps = 0;
  std::istringstream in(text);
  std::string item;
  double prev = -1;
  while (in >> item) {
    const size_t colon = item.find(':');
    if (colon == std::string::npos || def.accel_steps >= SpeedTrackDef::kMaxAccelSteps) return false;
    char* end = nullptr;
    const std::string b = item.substr(0, colon), v = item.substr(colon + 1);
    const double below = b == "inf" ? std::numeric_limits<double>::infinity() : std::strtod(b.c_str(), &end);
    if (b != "inf" && (end == b.c_str() || *end)) return false;
    const double acc = std::strtod(v.c_str(), &end);
    if (v.empty() || *end || !(below > prev) || !std::isfinite(acc)) return false;
    def.accel[def.accel_steps++] = {below, acc};
    prev = below;
  }
  return true;
}

int SpeedTracker::measure(const std::vector<float>& candidates, double e, const SpeedTrackDef& def, double* move) {
  const double lo = e * (1 - def.window_share) - def.window_px, hi = e * (1 + def.window_share) + def.window_px;
  window_.clear();
  for (float d : candidates)
    if (-d >= lo && -d <= hi) window_.push_back(-d);
  // Its densest 1 px group (the nearer to the prediction on a tie).
  int best_n = 0;
  float best = 0;
  for (float d : window_) {
    int n = 0;
    for (float x : window_) n += std::fabs(x - d) <= 1.0f;
    if (n > best_n || (n == best_n && std::fabs(d - e) < std::fabs(best - e))) { best_n = n; best = d; }
  }
  double sum = 0;
  int n = 0;
  for (float x : window_)
    if (std::fabs(x - best) <= 1.0f) { sum += x; ++n; }
  if (n > 0) *move = sum / n;
  return n;
}

void SpeedTracker::update(const std::vector<float>& candidates, double dt, const DisplacementVote& vote,
                          const SpeedEstimator& median, const SpeedTrackDef& def, const SpeedBaseline& longer) {
  support_ = 0;
  baseline_frames_ = 0;
  if (!def.enabled || dt <= 0) return;
  since_slow_ = std::min(since_slow_ + 1, kMaxBaseline);
  if (!locked_) {
    if (median.valid() && median.samples() >= median.frames()) relock(median.speed_px_s(), def);
    return;
  }
  // The runner's speed predicted: it accelerates by the game's law.
  speed_ = std::min(speed_ + def.accel_at(speed_) * dt, def.max_px_s);
  // The camera's lag over this frame (its mean over the interval), then decayed.
  double lag_px = lag_ * dt;
  if (def.camera_settle_per_s > 0 && lag_ != 0) {
    const double k = def.camera_settle_per_s * dt, decay = std::exp(-k);
    lag_px = lag_ * (1 - decay) / def.camera_settle_per_s;
    lag_ *= decay;
    if (std::fabs(lag_) < 1e-3) lag_ = 0;
  } else {
    lag_ = 0;
  }
  for (int i = kMaxBaseline - 1; i > 0; --i) lag_px_[i] = lag_px_[i - 1];
  lag_px_[0] = lag_px;
  // The longer baseline first: the runner's speed over its span, plus the
  // camera's lag in those frames, predicts its move.
  double move = 0, run_speed = 0;
  if (longer.candidates && longer.frames > 1 && longer.frames <= std::min(since_slow_, kMaxBaseline) && longer.span_s > 0) {
    double lag_sum = 0;
    for (int i = 0; i < longer.frames; ++i) lag_sum += lag_px_[i];
    const double e = speed_ * longer.span_s + lag_sum;
    support_ = measure(*longer.candidates, e, def, &move);
    if (support_ > 0) {
      run_speed = (move - lag_sum) / longer.span_s;
      baseline_frames_ = longer.frames;
    }
  }
  if (support_ == 0) {
    support_ = measure(candidates, speed_ * dt + lag_px, def, &move);
    if (support_ > 0) {
      run_speed = (move - lag_px) / dt;
      baseline_frames_ = 1;
    }
  }
  if (support_ > 0) {
    speed_ = std::min(speed_ + def.gain * (run_speed - speed_), def.max_px_s);
    lost_ = 0;
  } else if (vote.valid || (longer.candidates && longer.vote.valid)) {
    ++lost_;  // something moved in view, but not the playfield as predicted (frames where nothing moves do not count)
  }
  // Locked on something slower than the playfield?
  const int k = std::clamp(def.challenge_frames, 1, kMaxChallenge);
  // The longer baseline's vote where it has one: its speed is the more precise.
  const bool use_longer = longer.candidates && longer.vote.valid && longer.span_s > 0;
  const DisplacementVote& cv = use_longer ? longer.vote : vote;
  const double vote_speed = cv.valid ? -cv.dx / (use_longer ? longer.span_s : dt) : 0;
  ring_[ring_head_] = cv.valid && vote_speed > speed_ * def.challenge_ratio && vote_speed <= def.max_px_s &&
                      cv.support >= support_;  // a tie goes to the faster: the playfield is the fastest real motion
  ring_head_ = (ring_head_ + 1) % k;
  ring_n_ = std::min(ring_n_ + 1, k);
  int faster = 0;
  for (int i = 0; i < ring_n_; ++i) faster += ring_[i];
  const double m = median.speed_px_s();
  if (ring_n_ == k && faster >= 0.75 * k && median.valid() && m > speed_ * def.challenge_ratio && m <= def.max_px_s)
    relock(m, def);
  else if (lost_ >= def.lost_frames && median.valid())
    relock(m, def);
}

void match_objects(std::vector<memory::TrackedObject>& tracks, int& next_id, const std::vector<vision::Detection>& dets,
                   float dx, const MatchDef& def) {
  for (auto& t : tracks) {
    t.x += dx;
    t.matched_now = false;
  }
  // Greedy: each detection takes the nearest unmatched track of its class. Few objects per frame, so O(n*m) is fine.
  for (const auto& d : dets) {
    if (d.class_id == def.exclude_class) continue;
    if (d.class_id >= 0 && d.class_id < MatchDef::kMaxClasses && d.confidence < def.min_confidence[d.class_id]) continue;
    int best = -1;
    float best_d2 = def.tol_px * def.tol_px;
    for (size_t i = 0; i < tracks.size(); ++i) {
      const auto& t = tracks[i];
      if (t.matched_now || t.class_id != d.class_id) continue;
      const float d2 = (t.x - d.x) * (t.x - d.x) + (t.y - d.y) * (t.y - d.y);
      if (d2 <= best_d2) { best_d2 = d2; best = static_cast<int>(i); }
    }
    if (best >= 0) {
      auto& t = tracks[best];
      t.x = d.x;
      t.y = d.y;
      t.seen++;
      t.missed = 0;
      t.matched_now = true;
    } else if (tracks.size() < tracks.capacity() || tracks.capacity() == 0) {
      memory::TrackedObject t;
      t.id = next_id++;
      t.class_id = d.class_id;
      t.x = d.x;
      t.y = d.y;
      t.first_x = d.x;
      t.seen = 1;
      t.matched_now = true;
      tracks.push_back(t);
    }
  }
  for (auto& t : tracks)
    if (!t.matched_now) t.missed++;
  tracks.erase(std::remove_if(tracks.begin(), tracks.end(),
                              [&](const memory::TrackedObject& t) { return t.missed > def.max_missed || t.x < -64; }),
               tracks.end());
}

namespace {
// This frame's detection is the runner (or player): its place is known now.
void adopt_runner(memory::SceneEstimate& s, const vision::Detection& d) {
  s.runner_known = true;
  s.runner_x = d.x;
  s.runner_y = d.y;
  s.frames_since_runner = 0;
}
}  // namespace

void update_runner(memory::SceneEstimate& s, const std::vector<vision::Detection>& dets, int runner_class, float max_x,
                   float track_px, int track_frames, float track_dx_px) {
  // While the runner was seen recently it is the detection nearest to where it
  // was (it moves little on screen: the camera follows it); a runner-like
  // patch elsewhere (a door, a walker) is not it. Otherwise the most confident.
  const bool tracking = s.runner_known && s.frames_since_runner <= track_frames;
  const vision::Detection* best = nullptr;
  float best_d2 = track_px * track_px;
  const float max_dx = std::min(track_px, track_dx_px * static_cast<float>(s.frames_since_runner + 1));
  for (const auto& d : dets) {
    if (d.class_id != runner_class || d.x > max_x) continue;
    if (tracking) {
      if (std::fabs(d.x - s.runner_x) > max_dx) continue;
      const float d2 = (d.x - s.runner_x) * (d.x - s.runner_x) + (d.y - s.runner_y) * (d.y - s.runner_y);
      if (d2 <= best_d2) { best_d2 = d2; best = &d; }
    } else if (!best || d.confidence > best->confidence) {
      best = &d;
    }
  }
  s.runner_detected = best != nullptr;
  if (best)
    adopt_runner(s, *best);
  else
    s.frames_since_runner++;
}

namespace {
void remember_x(memory::PlayerMotion& m, float x, double t);
void carry_player(memory::SceneEstimate& s, const PlayerTrackDef& def, double now_s, double dt_s);
}  // namespace

void track_player(memory::SceneEstimate& s, const std::vector<vision::Detection>& dets, const PlayerTrackDef& def,
                  double now_s, double dt_s) {
  memory::PlayerMotion& m = s.runner_motion;
  const bool near_only = s.runner_known && s.frames_since_runner < def.takeover_frames;
  const vision::Detection* best = nullptr;
  float best_strength = 0;
  for (const auto& d : dets) {
    if (d.class_id != def.player_class || d.x > def.max_x) continue;
    const float strength = static_cast<float>(d.votes) * d.confidence;
    if (strength < def.min_strength) continue;
    if (near_only && std::hypot(d.x - s.runner_x, d.y - s.runner_y) > def.track_px) continue;
    if (!best || strength > best_strength) { best = &d; best_strength = strength; }
  }
  s.runner_detected = best != nullptr;
  if (best) {
    adopt_runner(s, *best);
    m.x[m.head] = best->x;
    m.t[m.head] = now_s;
    m.head = (m.head + 1) % memory::PlayerMotion::kRing;
    m.n = std::min(m.n + 1, memory::PlayerMotion::kRing);
    const float at_home = best->x - def.push_offset_px;
    m.home_x = m.home_valid ? m.home_x + static_cast<float>(def.home_rate) * (at_home - m.home_x) : at_home;
    m.home_valid = true;
    remember_x(m, s.runner_x, now_s);
    return;
  }
  if (!s.runner_known) return;
  carry_player(s, def, now_s, dt_s);
  remember_x(m, s.runner_x, now_s);
}

double player_home_offset(const memory::PlayerMotion& m, double t0, double t1) {
  if (!m.home_valid) return 0;
  double sum = 0;
  int n = 0;
  for (int i = 0; i < m.frame_n; ++i)
    if (m.frame_t[i] > t0 && m.frame_t[i] <= t1) { sum += m.frame_x[i] - m.home_x; ++n; }
  return n > 0 ? sum / n : 0;
}

namespace {
void remember_x(memory::PlayerMotion& m, float x, double t) {
  m.frame_x[m.frame_head] = x;
  m.frame_t[m.frame_head] = t;
  m.frame_head = (m.frame_head + 1) % memory::PlayerMotion::kFrames;
  m.frame_n = std::min(m.frame_n + 1, memory::PlayerMotion::kFrames);
}

// No detection this frame: the carry (track_player's comment).
void carry_player(memory::SceneEstimate& s, const PlayerTrackDef& def, double now_s, double dt_s) {
  memory::PlayerMotion& m = s.runner_motion;
  if (++s.frames_since_runner == 1) {
    // The loss: was a push moving the player ahead? Its screen velocity now is
    // push - k (x - home) (the camera's pull), so push = v + k (x - home), and
    // it began t_d ago where v = push exp(-k t_d).
    m.push_px_s = 0;
    m.push_left_s = 0;
    if (m.n >= 2) {
      const int span = std::clamp(def.velocity_frames, 1, m.n - 1);
      const int i1 = (m.head - 1 + memory::PlayerMotion::kRing) % memory::PlayerMotion::kRing;
      const int i0 = (m.head - 1 - span + 2 * memory::PlayerMotion::kRing) % memory::PlayerMotion::kRing;
      const double t = m.t[i1] - m.t[i0];
      const double v = t > 0 ? (m.x[i1] - m.x[i0]) / t : 0;
      const double k = def.return_per_s;
      const double push = v + k * (s.runner_x - m.home_x);
      if (v > def.min_push_px_s && push > 0 && t < 0.5) {
        const double since = k > 0 ? std::log(push / v) / k : 0;
        m.push_px_s = static_cast<float>(push);
        m.push_left_s = static_cast<float>(std::max(0.0, def.push_s - since - (now_s - m.t[i1])));
      }
    }
  }
  const double push = m.push_left_s > 0 ? m.push_px_s : 0;
  if (m.home_valid) s.runner_x += static_cast<float>((push - def.return_per_s * (s.runner_x - m.home_x)) * dt_s);
  m.push_left_s = std::max(0.0f, m.push_left_s - static_cast<float>(dt_s));
}
}  // namespace

void find_platforms(memory::SceneEstimate& s, const std::vector<vision::LineSegment>& lines, float feet,
                    const PlatformDef& def) {
  s.current = memory::PlatformEstimate{};
  s.next = memory::PlatformEstimate{};
  if (!s.runner_known) return;
  const float rx = s.runner_x;
  auto flat = [&](const vision::LineSegment& l) {
    const float dx = l.x2 - l.x1;
    return dx >= def.min_length_px && std::fabs(l.y2 - l.y1) <= def.max_slope * dx;
  };
  auto y_at = [](const vision::LineSegment& l, float x) {
    const float dx = l.x2 - l.x1;
    return dx > 0 ? l.y1 + (l.y2 - l.y1) * std::clamp((x - l.x1) / dx, 0.0f, 1.0f) : l.y1;
  };
  const vision::LineSegment* at_feet = nullptr;
  const vision::LineSegment* longest = nullptr;
  auto ground = [&](const vision::LineSegment& l) { return def.skip_ground && l.surface < 0; };
  auto background = [&](const vision::LineSegment& l) {
    const size_t i = static_cast<size_t>(&l - lines.data());
    return def.background && i < def.background->size() && (*def.background)[i] != 0;
  };
  auto prop = [&](const vision::LineSegment& l) {
    if (def.prop_px <= 0) return false;
    for (const auto& m : lines) {
      if (&m == &l || !flat(m) || ground(m) || background(m) || m.length() < 2 * l.length() || m.x1 > l.x1 + 4.0f ||
          m.x2 < l.x2 - 4.0f)
        continue;
      const float below = y_at(m, 0.5f * (l.x1 + l.x2)) - y_at(l, 0.5f * (l.x1 + l.x2));
      if (below >= 12.0f && below <= def.prop_px) return true;
    }
    return false;
  };
  for (const auto& l : lines) {
    if (!flat(l) || ground(l) || rx < l.x1 - def.ledge_px || rx > l.x2 + def.ledge_px || prop(l)) continue;
    const float y = y_at(l, rx);
    if (y < feet - def.feet_tol_px || y > feet + def.max_below_px) continue;
    if (std::fabs(y - feet) <= def.feet_tol_px && (!at_feet || std::fabs(y - feet) < std::fabs(y_at(*at_feet, rx) - feet)))
      at_feet = &l;
    if (!longest || l.length() > longest->length()) longest = &l;
  }
  const vision::LineSegment* cur = at_feet ? at_feet : longest;
  if (!cur) return;
  s.current.found = true;
  s.current.edge = *cur;
  // Over breaks too short to be gaps: each piece carries the end on.
  for (bool more = def.bridge_px > 0; more;) {
    more = false;
    auto& e = s.current.edge;
    for (const auto& l : lines) {
      if (&l == cur || !flat(l) || ground(l) || background(l) || l.x2 <= e.x2 || l.x1 < e.x2 - 2.0f ||
          l.x1 > e.x2 + def.bridge_px || std::fabs(l.y1 - e.y2) > 4.0f)
        continue;
      e.x2 = l.x2;
      e.y2 = l.y2;
      more = true;
    }
  }
  const float cur_x2 = s.current.edge.x2;
  const float right = static_cast<float>(def.frame_width) - def.border_px;
  s.current.extends_past_right = cur_x2 >= right;
  if (s.current.extends_past_right) return;
  const vision::LineSegment* next = nullptr;
  const float ceiling = feet - def.max_rise_px;
  auto reachable = [&](const vision::LineSegment& l) { return std::min(l.y1, l.y2) >= ceiling; };
  // The edge just above `l` over most of its extent, if any (l's ceiling).
  auto ceiling_of = [&](const vision::LineSegment& l) -> const vision::LineSegment* {
    const vision::LineSegment* best = nullptr;
    for (const auto& m : lines) {
      // A hallway's ceiling has the dark interior under it: figure, never ground (the city behind).
      if (&m == &l || !flat(m) || ground(m)) continue;
      const float overlap = std::min(l.x2, m.x2) - std::max(l.x1, m.x1);
      const float above = y_at(l, l.x1) - y_at(m, std::max(l.x1, m.x1));
      if (overlap < 0.5f * std::min(l.length(), m.length()) || above < def.ceiling_min_px || above > def.ceiling_max_px)
        continue;
      if (!best || above < y_at(l, l.x1) - y_at(*best, std::max(l.x1, best->x1))) best = &m;
    }
    return best;
  };
  auto is_ceiling = [&](const vision::LineSegment& m) {
    for (const auto& l : lines)
      if (&l != &m && flat(l) && ceiling_of(l) == &m) return true;
    return false;
  };
  auto walled = [&](const vision::LineSegment& l) {
    return !std::isnan(wall_near(lines, l.x1, l.y1, l.x1 - 6.0f, std::min(l.x1 + def.walled_px, l.x2 - 16.0f)));
  };
  const float rise_top = s.current.edge.y2 - def.max_next_rise_px;
  for (const auto& l : lines) {
    if (&l == cur || !flat(l) || ground(l) || l.x1 <= cur_x2 + 2.0f || background(l) || is_ceiling(l) || prop(l))
      continue;
    const float top = std::min(l.y1, l.y2);
    if (top < rise_top) continue;
    if (!next) { next = &l; continue; }
    const float next_top = std::min(next->y1, next->y2);
    const bool r = reachable(l), rn = reachable(*next);
    if (def.walled_px > 0 && r && rn) {
      const bool w = walled(l), wn = walled(*next);
      if (w != wn) {
        if (w) next = &l;
        continue;
      }
    }
    // Prefer a reachable edge; among reachable ones the highest (a roof above a
    // lower ledge), among unreachable ones the lowest. (The reachable edge
    // starting nearest after the gap instead: 60 pixel games, seeds
    // 2000-2059, mean 757 -> 678 m.)
    if ((r && !rn) || (r == rn && (r ? top < next_top : top > next_top))) next = &l;
  }
  if (next) {
    s.next.found = true;
    s.next.edge = *next;
    s.next.extends_past_right = next->x2 >= right;
    if (const vision::LineSegment* c = ceiling_of(*next)) {
      s.next.has_ceiling = true;
      s.next.ceiling_y = y_at(*c, next->x1);
    }
    if (def.windows) s.next.window_top_y = window_above(lines, next->x1, next->y1);
  }
}

void find_obstacle(memory::SceneEstimate& s, const std::vector<memory::TrackedObject>& tracks, const int* classes,
                   int n_classes, float lookahead_px, float first_ahead_px) {
  s.obstacle_found = false;
  s.obstacle_class = -1;
  if (!s.runner_known) return;
  const memory::TrackedObject* best = nullptr;
  for (const auto& t : tracks) {
    if (!consistent(t) || t.x <= s.runner_x || t.x > s.runner_x + lookahead_px) continue;
    if (t.first_x <= s.runner_x + first_ahead_px) continue;  // appeared on the runner: its own pixels
    bool wanted = false;
    for (int i = 0; i < n_classes; ++i) wanted |= t.class_id == classes[i];
    if (!wanted) continue;
    // On the current platform: above its top edge and within its extent.
    if (s.current.found) {
      const auto& e = s.current.edge;
      if (t.x > e.x2 + 16.0f || t.y > std::max(e.y1, e.y2) + 4.0f) continue;
    }
    if (!best || t.x < best->x) best = &t;
  }
  if (best) {
    s.obstacle_found = true;
    s.obstacle_class = best->class_id;
    s.obstacle_x = best->x;
    s.obstacle_y = best->y;
  }
}

int objects_on_edge(const vision::LineSegment& e, const std::vector<memory::TrackedObject>& tracks, int class_id,
                    float above_px, float after_x, float* xs, int max) {
  int n = 0;
  if (max <= 0) return 0;
  for (const auto& t : tracks) {
    if (!consistent(t) || t.class_id != class_id || t.x < e.x1 || t.x > e.x2 || t.x <= after_x) continue;
    const float top = edge_y_at(e, t.x);
    if (t.y > top + 4.0f || t.y < top - above_px) continue;
    // Insertion into the sorted prefix, keeping the nearest max.
    if (n == max && t.x >= xs[max - 1]) continue;
    int i = n < max ? n++ : max - 1;
    while (i > 0 && xs[i - 1] > t.x) {
      xs[i] = xs[i - 1];
      --i;
    }
    xs[i] = t.x;
  }
  return n;
}

int objects_on_next(const memory::SceneEstimate& s, const std::vector<memory::TrackedObject>& tracks, int class_id,
                    float above_px, float* xs, int max) {
  if (!s.next.found) return 0;
  return objects_on_edge(s.next.edge, tracks, class_id, above_px, -std::numeric_limits<float>::infinity(), xs, max);
}

float object_on_next(const memory::SceneEstimate& s, const std::vector<memory::TrackedObject>& tracks, int class_id,
                     float above_px) {
  float x = 0;
  return objects_on_next(s, tracks, class_id, above_px, &x, 1) > 0 ? x : std::numeric_limits<float>::quiet_NaN();
}

}  // namespace star::executive
