#include "vision/lines.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace star::vision {

float gap_fraction(const cv::Mat& mask, const LineSegment& s) {
  const float dx = s.x2 - s.x1, dy = s.y2 - s.y1;
  const int steps = static_cast<int>(std::ceil(std::max(std::abs(dx), std::abs(dy))));
  if (steps == 0) return 0.f;
  const bool horizontal = std::abs(dx) >= std::abs(dy);
  int missing = 0;
  for (int i = 0; i <= steps; ++i) {
    const float t = static_cast<float>(i) / steps;
    const int x = static_cast<int>(std::lround(s.x1 + t * dx));
    const int y = static_cast<int>(std::lround(s.y1 + t * dy));
    bool hit = false;
    for (int o = -1; o <= 1 && !hit; ++o) {
      const int px = horizontal ? x : x + o, py = horizontal ? y + o : y;
      if (px >= 0 && py >= 0 && px < mask.cols && py < mask.rows && mask.at<uint8_t>(py, px)) hit = true;
    }
    if (!hit) ++missing;
  }
  return static_cast<float>(missing) / (steps + 1);
}

namespace {
// Distance from a point to the infinite line through s.
float line_distance(const LineSegment& s, float x, float y) {
  const float dx = s.x2 - s.x1, dy = s.y2 - s.y1, len = std::hypot(dx, dy);
  return std::abs(dy * (x - s.x1) - dx * (y - s.y1)) / std::max(len, 1e-6f);
}

bool duplicates(const LineSegment& kept, const LineSegment& s, float dist) {
  const float ka = std::atan2(kept.y2 - kept.y1, kept.x2 - kept.x1);
  const float sa = std::atan2(s.y2 - s.y1, s.x2 - s.x1);
  float da = std::abs(ka - sa);
  if (da > static_cast<float>(M_PI) / 2) da = static_cast<float>(M_PI) - da;
  if (da > 0.05f) return false;  // about 3 degrees
  if (line_distance(kept, s.x1, s.y1) > dist || line_distance(kept, s.x2, s.y2) > dist) return false;
  // overlap along the kept segment's direction
  const float ux = (kept.x2 - kept.x1) / kept.length(), uy = (kept.y2 - kept.y1) / kept.length();
  const float t1 = (s.x1 - kept.x1) * ux + (s.y1 - kept.y1) * uy;
  const float t2 = (s.x2 - kept.x1) * ux + (s.y2 - kept.y1) * uy;
  return std::max(t1, t2) > 0 && std::min(t1, t2) < kept.length();
}
}  // namespace

void LineFinder::find(const cv::Mat& mask, std::vector<LineSegment>& out) {
  out.clear();
  raw_.clear();
  const cv::Mat* src = &mask;
  if (params_.min_component_extent > 0) {
    const int n = cv::connectedComponentsWithStats(mask, labels_, stats_, centroids_, 8, CV_32S);
    keep_.assign(static_cast<size_t>(n), 0);
    for (int i = 1; i < n; ++i)
      keep_[static_cast<size_t>(i)] = std::max(stats_.at<int>(i, cv::CC_STAT_WIDTH), stats_.at<int>(i, cv::CC_STAT_HEIGHT)) >=
                                      params_.min_component_extent;
    filtered_.create(mask.size(), CV_8U);
    for (int y = 0; y < mask.rows; ++y) {
      const int* l = labels_.ptr<int>(y);
      uint8_t* o = filtered_.ptr<uint8_t>(y);
      for (int x = 0; x < mask.cols; ++x) o[x] = keep_[static_cast<size_t>(l[x])] ? 255 : 0;
    }
    src = &filtered_;
  }
  cv::HoughLinesP(*src, raw_, 1.0, params_.theta_step_deg * M_PI / 180.0, params_.hough_threshold,
                  params_.min_length * 0.7, params_.max_line_gap);
  candidates_.clear();
  for (const auto& r : raw_) {
    LineSegment s{float(r[0]), float(r[1]), float(r[2]), float(r[3])};
    if (s.x1 > s.x2) { std::swap(s.x1, s.x2); std::swap(s.y1, s.y2); }
    if (s.length() < params_.min_length) continue;
    if (gap_fraction(*src, s) > params_.max_gap_fraction) continue;
    candidates_.push_back(s);
  }
  std::sort(candidates_.begin(), candidates_.end(),
            [](const LineSegment& a, const LineSegment& b) { return a.length() > b.length(); });
  for (const auto& s : candidates_) {
    if (static_cast<int>(out.size()) >= params_.max_lines) break;
    bool dup = false;
    for (const auto& k : out) dup = dup || duplicates(k, s, params_.duplicate_distance);
    if (!dup) out.push_back(s);
  }
}

}  // namespace star::vision
