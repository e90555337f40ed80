#include "vision/curves.h"

#include <algorithm>

#include <opencv2/imgproc.hpp>

namespace star::vision {

bool TracedCurve::top_at(float x, float* y) const {
  for (size_t i = 0; i + 1 < top.size(); ++i) {
    const cv::Point2f& a = top[i];
    const cv::Point2f& b = top[i + 1];
    if (x < std::min(a.x, b.x) || x > std::max(a.x, b.x)) continue;
    const float span = b.x - a.x;
    *y = std::abs(span) < 1e-6f ? std::min(a.y, b.y) : a.y + (x - a.x) / span * (b.y - a.y);
    return true;
  }
  return false;
}

std::vector<cv::Point2f> top_chain(const std::vector<cv::Point2f>& poly) {
  const int n = static_cast<int>(poly.size());
  if (n < 2) return poly;
  int l = 0, r = 0;
  for (int i = 1; i < n; ++i) {
    if (poly[i].x < poly[l].x || (poly[i].x == poly[l].x && poly[i].y < poly[l].y)) l = i;
    if (poly[i].x > poly[r].x || (poly[i].x == poly[r].x && poly[i].y < poly[r].y)) r = i;
  }
  // The two ways round from l to r.
  std::vector<cv::Point2f> a, b;
  for (int i = l;; i = (i + 1) % n) { a.push_back(poly[i]); if (i == r) break; }
  for (int i = l;; i = (i - 1 + n) % n) { b.push_back(poly[i]); if (i == r) break; }
  auto mean_y = [](const std::vector<cv::Point2f>& c) {
    double s = 0;
    for (const auto& p : c) s += p.y;
    return s / static_cast<double>(c.size());
  };
  // A chain of only the two ends is the straight top of a polygon whose other side bulges.
  const double ya = mean_y(a), yb = mean_y(b);
  return ya <= yb ? a : b;
}

void CurveTracer::trace(const ImageView& frame, std::vector<TracedCurve>& out) {
  out.clear();
  if (frame.data == nullptr || frame.width <= 0 || frame.height <= 0) return;
  const cv::Mat rgb(frame.height, frame.width, CV_8UC3, frame.data, static_cast<size_t>(frame.stride));
  cv::cvtColor(rgb, grey_, cv::COLOR_RGB2GRAY);
  // 1. The background is bright: keep what is darker than 60% of full intensity.
  cv::threshold(grey_, grey_, p_.threshold * 255.0, 255, cv::THRESH_BINARY_INV);
  // 2. Shrink to the grid; a cell is foreground when most of it is.
  cv::resize(grey_, small_, cv::Size(p_.grid, p_.grid), 0, 0, cv::INTER_AREA);
  cv::threshold(small_, mask_, 127, 255, cv::THRESH_BINARY);
  // 3. Connected components.
  const int n = cv::connectedComponentsWithStats(mask_, labels_, stats_, centroids_, 8, CV_32S);
  const float sx = static_cast<float>(frame.width) / p_.grid, sy = static_cast<float>(frame.height) / p_.grid;
  // Grid cell -> frame: centred in x; the cell's top edge in y (the top of a
  // foreground cell is where the surface crosses it, give or take half a cell).
  auto to_frame = [&](const cv::Point& q) { return cv::Point2f((q.x + 0.5f) * sx, q.y * sy); };
  for (int i = 1; i < n; ++i) {
    const int area = stats_.at<int>(i, cv::CC_STAT_AREA);
    if (area <= p_.min_area) continue;
    // 4. The blob's outer contour.
    cv::compare(labels_, i, blob_, cv::CMP_EQ);
    cv::findContours(blob_, contours_, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    if (contours_.empty()) continue;
    size_t best = 0;
    for (size_t k = 1; k < contours_.size(); ++k)
      if (contours_[k].size() > contours_[best].size()) best = k;
    // 5. Douglas-Peucker.
    cv::approxPolyDP(contours_[best], approx_, p_.dp_epsilon, true);
    TracedCurve c;
    c.area = area;
    c.contour.reserve(approx_.size());
    for (const cv::Point& q : approx_) c.contour.push_back(to_frame(q));
    // 6. The path along the top from the leftmost to the rightmost point.
    c.top = top_chain(c.contour);
    // The ends: the blob's outer columns, not the middles of its end cells.
    if (!c.top.empty()) {
      c.top.front().x -= 0.5f * sx;
      c.top.back().x += 0.5f * sx;
    }
    const int bx = stats_.at<int>(i, cv::CC_STAT_LEFT), by = stats_.at<int>(i, cv::CC_STAT_TOP);
    const int bw = stats_.at<int>(i, cv::CC_STAT_WIDTH), bh = stats_.at<int>(i, cv::CC_STAT_HEIGHT);
    c.box = cv::Rect2f(bx * sx, by * sy, bw * sx, bh * sy);
    out.push_back(std::move(c));
  }
  auto first_x = [](const TracedCurve& c) { return c.top.empty() ? -1e9f : c.top.front().x; };
  std::sort(out.begin(), out.end(), [&](const TracedCurve& a, const TracedCurve& b) { return first_x(a) < first_x(b); });
}

}  // namespace star::vision
