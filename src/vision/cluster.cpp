#include "vision/cluster.h"

#include <algorithm>
#include <cmath>

namespace star::vision {

void MeanShift::build_grid(const float* xy, int n) {
  xy_ = xy;
  const float h = params_.bandwidth;
  float x1 = xy[0], y1 = xy[1];
  x0_ = xy[0];
  y0_ = xy[1];
  for (int i = 1; i < n; ++i) {
    x0_ = std::min(x0_, xy[2 * i]);
    y0_ = std::min(y0_, xy[2 * i + 1]);
    x1 = std::max(x1, xy[2 * i]);
    y1 = std::max(y1, xy[2 * i + 1]);
  }
  gw_ = static_cast<int>((x1 - x0_) / h) + 1;
  gh_ = static_cast<int>((y1 - y0_) / h) + 1;
  cell_start_.assign(static_cast<size_t>(gw_) * gh_ + 1, 0);
  cell_of_.resize(static_cast<size_t>(n));
  sorted_.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const int cx = std::min(gw_ - 1, static_cast<int>((xy[2 * i] - x0_) / h));
    const int cy = std::min(gh_ - 1, static_cast<int>((xy[2 * i + 1] - y0_) / h));
    cell_of_[static_cast<size_t>(i)] = cy * gw_ + cx;
    ++cell_start_[static_cast<size_t>(cy * gw_ + cx) + 1];
  }
  for (size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  // counting sort: each cell's points stay in index order
  next_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (int i = 0; i < n; ++i)
    sorted_[static_cast<size_t>(next_[static_cast<size_t>(cell_of_[static_cast<size_t>(i)])]++)] = i;
}

template <typename F>
void MeanShift::for_neighbours(float x, float y, int reach, F&& f) const {
  const float h = params_.bandwidth;
  const int cx = static_cast<int>(std::floor((x - x0_) / h));
  const int cy = static_cast<int>(std::floor((y - y0_) / h));
  for (int gy = std::max(0, cy - reach); gy <= std::min(gh_ - 1, cy + reach); ++gy)
    for (int gx = std::max(0, cx - reach); gx <= std::min(gw_ - 1, cx + reach); ++gx) {
      const int c = gy * gw_ + gx;
      for (int k = cell_start_[static_cast<size_t>(c)]; k < cell_start_[static_cast<size_t>(c) + 1]; ++k) {
        const int i = sorted_[static_cast<size_t>(k)];
        f(xy_[2 * i], xy_[2 * i + 1]);
      }
    }
}

void MeanShift::fit(const float* xy, int n, std::vector<Mode>& modes) {
  modes.clear();
  if (n <= 0) return;
  const float h = params_.bandwidth, h2 = h * h;
  build_grid(xy, n);
  // Seeds: occupied bins of pitch h (sklearn: round(point / h) * h), or every point.
  seeds_.clear();
  if (params_.bin_seeding) {
    keys_.clear();
    for (int i = 0; i < n; ++i) {
      const int64_t bx = std::lround(xy[2 * i] / h), by = std::lround(xy[2 * i + 1] / h);
      keys_.push_back((bx << 32) ^ (by & 0xffffffff));
    }
    std::sort(keys_.begin(), keys_.end());
    keys_.erase(std::unique(keys_.begin(), keys_.end()), keys_.end());
    for (int64_t k : keys_) {
      seeds_.push_back(static_cast<float>(k >> 32) * h);
      seeds_.push_back(static_cast<float>(static_cast<int32_t>(k & 0xffffffff)) * h);
    }
  } else {
    seeds_.assign(xy, xy + 2 * n);
  }
  const bool gaussian = params_.kernel == MeanShiftKernel::Gaussian;
  const int reach = gaussian ? 3 : 1;
  const float cut2 = gaussian ? 9 * h2 : h2;
  const float stop = params_.stop_fraction * h;
  raw_.clear();
  const int num_seeds = static_cast<int>(seeds_.size() / 2);
  for (int s = 0; s < num_seeds; ++s) {
    float mx = seeds_[2 * s], my = seeds_[2 * s + 1];
    int within = 0;
    for (int it = 0;; ++it) {
      double sx = 0, sy = 0, sw = 0;
      int cnt = 0;
      for_neighbours(mx, my, reach, [&](float px, float py) {
        const float d2 = (px - mx) * (px - mx) + (py - my) * (py - my);
        if (gaussian ? d2 <= cut2 : d2 <= h2) {
          const double wgt = gaussian ? std::exp(-d2 / (2.0 * h2)) : 1.0;
          sx += wgt * px; sy += wgt * py; sw += wgt;
          if (d2 <= h2) ++cnt;
        }
      });
      if (sw == 0) break;
      within = cnt;
      const float nx = static_cast<float>(sx / sw), ny = static_cast<float>(sy / sw);
      const float moved = std::hypot(nx - mx, ny - my);
      mx = nx;
      my = ny;
      if (moved <= stop || it + 1 >= params_.max_iter) break;
    }
    if (within > 0) raw_.push_back({mx, my, within});
  }
  // Strongest first (ties by position, for a fixed order), then drop any mode
  // within h of a stronger kept one.
  std::sort(raw_.begin(), raw_.end(), [](const Mode& a, const Mode& b) {
    if (a.support != b.support) return a.support > b.support;
    if (a.x != b.x) return a.x > b.x;
    return a.y > b.y;
  });
  for (const auto& m : raw_) {
    bool near = false;
    for (const auto& k : modes)
      if ((k.x - m.x) * (k.x - m.x) + (k.y - m.y) * (k.y - m.y) <= h2) { near = true; break; }
    if (!near) modes.push_back(m);
  }
}

void ObjectClusterer::cluster(const std::vector<SampledPoint>& samples, int num_classes, int other_class,
                              std::vector<Detection>& out) {
  out.clear();
  const float h2 = params_.mean_shift.bandwidth * params_.mean_shift.bandwidth;
  for (int c = 0; c < num_classes; ++c) {
    if (c == other_class) continue;
    xy_.clear();
    for (const auto& s : samples)
      if (s.class_id == c) { xy_.push_back(s.x); xy_.push_back(s.y); }
    if (xy_.empty()) continue;
    shift_.fit(xy_.data(), static_cast<int>(xy_.size() / 2), modes_);
    const size_t first = out.size();
    for (const auto& m : modes_) {
      int mine = 0, other = 0, all = 0;
      for (const auto& s : samples) {
        if (s.class_id < 0) continue;
        if ((s.x - m.x) * (s.x - m.x) + (s.y - m.y) * (s.y - m.y) > h2) continue;
        ++all;
        if (s.class_id == c) ++mine;
        else if (s.class_id == other_class) ++other;
      }
      if (all == 0 || mine < params_.min_votes || other > params_.max_other_share * all) continue;
      emit(c, m, static_cast<float>(mine) / all, mine, out);
    }
    suppress_duplicates(c, first, out);
  }
}

void ObjectClusterer::suppress_duplicates(int c, size_t first, std::vector<Detection>& out) const {
  // Two modes of one pair each split into the same two objects: keep one
  // detection per object, the one with more votes (closer than half a width).
  const float w = split_width(c);
  if (w <= 0 || out.size() - first < 2) return;
  std::stable_sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(),
                   [](const Detection& a, const Detection& b) { return a.votes > b.votes; });
  const float r2 = 0.25f * w * w;
  size_t kept = first;
  for (size_t i = first; i < out.size(); ++i) {
    bool dup = false;
    for (size_t k = first; k < kept && !dup; ++k) {
      const float dx = out[i].x - out[k].x, dy = out[i].y - out[k].y;
      dup = dx * dx + dy * dy < r2;
    }
    if (!dup) out[kept++] = out[i];
  }
  out.resize(kept);
}

void ObjectClusterer::emit(int c, const Mode& m, float score, int votes, std::vector<Detection>& out) {
  const float w = split_width(c);
  if (w <= 0) {
    out.push_back({c, m.x, m.y, score, votes});
    return;
  }
  near_x_.clear();
  near_y_.clear();
  const float reach = 1.5f * w, h = params_.mean_shift.bandwidth;
  for (size_t i = 0; i + 1 < xy_.size(); i += 2)
    if (std::fabs(xy_[i] - m.x) <= reach && std::fabs(xy_[i + 1] - m.y) <= h) {
      near_x_.push_back(xy_[i]);
      near_y_.push_back(xy_[i + 1]);
    }
  const size_t n = near_x_.size();
  if (n < 4) {
    out.push_back({c, m.x, m.y, score, votes});
    return;
  }
  // 2-means on x, from the extremes; a few rounds settle it.
  float a = *std::min_element(near_x_.begin(), near_x_.end()), b = *std::max_element(near_x_.begin(), near_x_.end());
  double sxa = 0, sya = 0, sxb = 0, syb = 0;
  size_t na = 0, nb = 0;
  for (int it = 0; it < 8; ++it) {
    sxa = sya = sxb = syb = 0;
    na = nb = 0;
    for (size_t i = 0; i < n; ++i) {
      if (std::fabs(near_x_[i] - a) <= std::fabs(near_x_[i] - b)) { sxa += near_x_[i]; sya += near_y_[i]; ++na; }
      else { sxb += near_x_[i]; syb += near_y_[i]; ++nb; }
    }
    if (na == 0 || nb == 0) break;
    a = static_cast<float>(sxa / na);
    b = static_cast<float>(sxb / nb);
  }
  const float min_n = params_.split_min_share * static_cast<float>(n);
  if (na == 0 || nb == 0 || b - a < params_.split_separation * w || static_cast<float>(na) < min_n ||
      static_cast<float>(nb) < min_n) {
    out.push_back({c, m.x, m.y, score, votes});
    return;
  }
  const float share_a = static_cast<float>(na) / static_cast<float>(n);
  out.push_back({c, a, static_cast<float>(sya / na), score, static_cast<int>(std::lround(votes * share_a))});
  out.push_back({c, b, static_cast<float>(syb / nb), score, static_cast<int>(std::lround(votes * (1 - share_a)))});
}

}  // namespace star::vision
