#include "tools/debug_view.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "agent/star_rt.h"
#include "vision/foveate.h"

namespace star::tools {

namespace {

constexpr std::array<OverlayInfo, static_cast<size_t>(Overlay::Count)> kOverlays{{
    {Overlay::Saliency, "saliency", 's', "AIM self-information heat map"},
    {Overlay::History, "history", 'h', "fixation history map (inhibition of return)"},
    {Overlay::Fovea, "fovea", 'f', "fovea and blur-level rings; dashed: the CP's fovea radius"},
    {Overlay::Lines, "lines", 'l', "line segments"},
    {Overlay::Maxima, "maxima", 'm', "salient local maxima"},
    {Overlay::Samples, "samples", 'p', "sampled patch centres, coloured by class"},
    {Overlay::Scene, "scene", 'c', "current and next platform, runner and obstacle estimates"},
    {Overlay::Jump, "jump", 'j', "planned jump parabola; dim: the longest press while waiting"},
    {Overlay::Gaze, "gaze", 'g', "gaze path and next fixation"},
    {Overlay::Objects, "objects", 'o', "mean-shift centroids with class labels"},
    {Overlay::Truth, "truth", 'u', "ground-truth boxes (off by default)"},
    {Overlay::Panel, "panel", 't', "CP node path, notepad, keys, per-stage timings"},
}};

cv::Scalar sc(Rgb c) { return cv::Scalar(c.r, c.g, c.b); }  // the canvas is RGB

double now_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

float edge_y_at(const vision::LineSegment& l, float x) {
  const float dx = l.x2 - l.x1;
  if (dx <= 0) return l.y1;
  return l.y1 + (l.y2 - l.y1) * std::clamp((x - l.x1) / dx, 0.0f, 1.0f);
}

cv::Point ipt(cv::Point2f p) { return {static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))}; }

// Text with a dark outline, so that labels read on any background.
void outlined_text(cv::Mat& img, const std::string& s, cv::Point org, Rgb c, double size, int scale) {
  cv::putText(img, s, org, cv::FONT_HERSHEY_SIMPLEX, size, cv::Scalar(0, 0, 0), 2 * scale + 1, cv::LINE_AA);
  cv::putText(img, s, org, cv::FONT_HERSHEY_SIMPLEX, size, sc(c), scale, cv::LINE_AA);
}

// A dashed ellipse: every other piece of the polygon OpenCV would draw.
void dashed_ellipse(cv::Mat& img, cv::Point c, cv::Size axes, Rgb col, int thickness, std::vector<cv::Point>& pts) {
  pts.clear();
  cv::ellipse2Poly(c, axes, 0, 0, 360, 6, pts);
  for (size_t i = 0; i + 1 < pts.size(); i += 2) cv::line(img, pts[i], pts[i + 1], sc(col), thickness, cv::LINE_8);
}

void dashed_rect(cv::Mat& img, cv::Point a, cv::Point b, Rgb col, int thickness, int dash) {
  auto seg = [&](cv::Point p, cv::Point q) {
    const double len = std::hypot(q.x - p.x, q.y - p.y);
    const int n = std::max(1, static_cast<int>(len / dash));
    for (int i = 0; i < n; i += 2) {
      cv::Point u(p.x + (q.x - p.x) * i / n, p.y + (q.y - p.y) * i / n);
      cv::Point v(p.x + (q.x - p.x) * (i + 1) / n, p.y + (q.y - p.y) * (i + 1) / n);
      cv::line(img, u, v, sc(col), thickness, cv::LINE_8);
    }
  };
  seg(a, {b.x, a.y});
  seg({b.x, a.y}, b);
  seg(b, {a.x, b.y});
  seg({a.x, b.y}, a);
}

}  // namespace

// ---- overlays ------------------------------------------------------------------

const std::array<OverlayInfo, static_cast<size_t>(Overlay::Count)>& overlay_table() { return kOverlays; }

OverlaySet OverlaySet::all() {
  OverlaySet s;
  for (const auto& o : kOverlays) s.set(o.id, true);
  return s;
}

OverlaySet OverlaySet::defaults() {
  OverlaySet s = all();
  s.set(Overlay::Truth, false);
  return s;
}

std::string OverlaySet::names() const {
  std::string s;
  for (const auto& o : kOverlays)
    if (on(o.id)) s += (s.empty() ? "" : ",") + std::string(o.name);
  return s.empty() ? "none" : s;
}

Result<OverlaySet> parse_overlays(std::string_view list) {
  if (list == "default" || list.empty()) return OverlaySet::defaults();
  if (list == "all") return OverlaySet::all();
  if (list == "none") return OverlaySet::none();
  std::string known;
  for (const auto& o : kOverlays) known += (known.empty() ? "" : ", ") + std::string(o.name);
  OverlaySet s;
  bool removing = list.front() == '-';
  if (removing) s = OverlaySet::defaults();
  size_t at = 0;
  while (at <= list.size()) {
    size_t end = list.find(',', at);
    if (end == std::string_view::npos) end = list.size();
    std::string_view name = list.substr(at, end - at);
    at = end + 1;
    const bool minus = !name.empty() && name.front() == '-';
    if (minus != removing)
      return Status::error("--overlays: '" + std::string(list) +
                           "' mixes added and removed names (expected a list of names, or of -names)");
    if (minus) name.remove_prefix(1);
    auto it = std::find_if(kOverlays.begin(), kOverlays.end(), [&](const OverlayInfo& o) { return name == o.name; });
    if (it == kOverlays.end())
      return Status::error("--overlays: unknown overlay '" + std::string(name) + "' (expected all, none, default or " +
                           known + ")");
    s.set(it->id, !minus);
  }
  return s;
}

Overlay overlay_for_key(char key) {
  for (const auto& o : kOverlays)
    if (o.key == key) return o.id;
  return Overlay::Count;
}

Result<Background> parse_background(std::string_view name) {
  if (name == "game") return Background::Game;
  if (name == "prepared") return Background::Prepared;
  if (name == "foveated") return Background::Foveated;
  return Status::error("--background: '" + std::string(name) + "' (expected game, prepared or foveated)");
}

Rgb class_colour(int class_id, int other_class) {
  if (class_id < 0 || class_id == other_class) return {160, 160, 160};
  static constexpr Rgb kPalette[] = {{0, 255, 70}, {255, 150, 0}, {255, 30, 30}, {60, 140, 255}, {255, 0, 200},
                                     {0, 255, 220}, {200, 255, 0}, {160, 80, 255}};
  return kPalette[class_id % 8];
}

// ---- the view ------------------------------------------------------------------

Status DebugView::init(const DebugViewDef& def, int frame_w, int frame_h, int prepared_w, int prepared_h) {
  if (def.scale < 1 || def.scale > 4)
    return Status::error("debug view: scale " + std::to_string(def.scale) + " (expected an integer 1 to 4)");
  if (frame_w <= 0 || frame_h <= 0 || prepared_w <= 0 || prepared_h <= 0)
    return Status::error("debug view: frame " + std::to_string(frame_w) + "x" + std::to_string(frame_h) +
                         ", prepared " + std::to_string(prepared_w) + "x" + std::to_string(prepared_h) +
                         " (expected positive sizes)");
  if (def.panel_width < 0 || def.gaze_trail < 1)
    return Status::error("debug view: panel width " + std::to_string(def.panel_width) + ", gaze trail " +
                         std::to_string(def.gaze_trail) + " (expected >= 0 and >= 1)");
  def_ = def;
  frame_w_ = frame_w;
  frame_h_ = frame_h;
  prep_w_ = prepared_w;
  prep_h_ = prepared_h;
  const int s = def.scale;
  const bool game_bg = def.background == Background::Game;
  area_w_ = (game_bg ? frame_w : prepared_w) * s;
  area_h_ = (game_bg ? frame_h : prepared_h) * s;
  // The whole frame is prepared (FramePrepParams' default crop); x' = x * w / W.
  kx_ = game_bg ? static_cast<float>(frame_w) * s / prepared_w : static_cast<float>(s);
  ky_ = game_bg ? static_cast<float>(frame_h) * s / prepared_h : static_cast<float>(s);
  ox_ = oy_ = 0;
  fx_ = game_bg ? static_cast<float>(s) : static_cast<float>(prepared_w) * s / frame_w;
  fy_ = game_bg ? static_cast<float>(s) : static_cast<float>(prepared_h) * s / frame_h;
  // Even sizes: an H.264 stream in yuv420p needs them.
  int w = area_w_ + def.panel_width * s, h = area_h_;
  w += w & 1;
  h += h & 1;
  image_ = RgbImage(w, h);
  canvas_ = cv::Mat(h, w, CV_8UC3, image_.pixels.data(), static_cast<size_t>(w) * 3);
  trail_.assign(static_cast<size_t>(def.gaze_trail), GazePoint{});
  poly_.reserve(512);
  text_.reserve(256);
  reset();
  return Status::ok();
}

void DebugView::reset() {
  trail_head_ = trail_n_ = 0;
  flight_ = Flight{};
  render_ms_ = 0;
}

cv::Point2f DebugView::frame_to_view(cv::Point2f p) const { return {p.x * fx_, p.y * fy_}; }

void DebugView::update(const Frame& frame, const agent::StarRt& agent) {
  const auto& mem = agent.executive_memory();
  const auto& bb = mem.blackboard;
  if (!bb.empty()) {
    trail_[static_cast<size_t>(trail_head_)] = {bb.gaze_x, bb.gaze_y};
    trail_head_ = (trail_head_ + 1) % static_cast<int>(trail_.size());
    trail_n_ = std::min(trail_n_ + 1, static_cast<int>(trail_.size()));
  }
  const auto& d = agent.last_frame_decision();
  const auto& sc = mem.notepad.scene;
  if (d.jumped && sc.runner_known) {
    Flight f;
    f.active = true;
    f.t0 = frame.time_s;
    f.x0 = sc.runner_x;
    f.ground_y = sc.current.found ? edge_y_at(sc.current.edge, sc.runner_x) : sc.runner_y + 14;
    f.speed = sc.speed_valid ? sc.speed_px_s : 0;
    f.press_s = d.press_s;
    f.hold_s = agent.jump_model().effective_hold(d.press_s, f.speed);
    // Shown until the model has it back at take-off height (at most 2 s).
    f.t_end = 2.0;
    for (double t = 1.0 / 120; t < 2.0; t += 1.0 / 120)
      if (agent.jump_model().height(t, f.hold_s) <= 0) {
        f.t_end = t;
        break;
      }
    flight_ = f;
  } else if (flight_.active && frame.time_s - flight_.t0 > flight_.t_end) {
    flight_.active = false;
  }
}

void DebugView::blend_over_area(const cv::Mat& rgba_small, int interpolation) {
  // The small map covers the prepared frame; its view rectangle:
  const cv::Point a = ipt(to_view({0, 0})), b = ipt(to_view({static_cast<float>(prep_w_), static_cast<float>(prep_h_)}));
  const cv::Rect r = cv::Rect(a, b) & cv::Rect(0, 0, area_w_, area_h_);
  if (r.empty()) return;
  cv::resize(rgba_small, big_rgba_, r.size(), 0, 0, interpolation);
  for (int y = 0; y < r.height; ++y) {
    uint8_t* o = canvas_.ptr<uint8_t>(r.y + y) + 3 * r.x;
    const uint8_t* m = big_rgba_.ptr<uint8_t>(y);
    for (int x = 0; x < r.width; ++x, o += 3, m += 4) {
      const int al = m[3];
      if (al == 0) continue;
      for (int c = 0; c < 3; ++c) o[c] = static_cast<uint8_t>(o[c] + ((m[c] - o[c]) * al + 127) / 255);
    }
  }
}

void DebugView::draw_background(const Frame& frame, const agent::StarRt& agent) {
  cv::Mat area = canvas_(cv::Rect(0, 0, area_w_, area_h_));
  cv::Mat src;
  if (def_.background == Background::Game) {
    src = cv::Mat(frame.image.height, frame.image.width, CV_8UC3, frame.image.data, static_cast<size_t>(frame.image.stride));
  } else {
    src = def_.background == Background::Prepared ? agent.prepared() : agent.foveated();
  }
  if (src.empty() || src.type() != CV_8UC3) {
    area.setTo(cv::Scalar(0, 0, 0));
    return;
  }
  if (src.size() == area.size()) src.copyTo(area);
  else cv::resize(src, area, area.size(), 0, 0, cv::INTER_NEAREST);
}

void DebugView::draw_saliency(const agent::StarRt& agent) {
  const cv::Mat& s = agent.vision_output().saliency;
  if (s.empty() || s.type() != CV_32F) return;
  double lo = 0, hi = 0;
  cv::minMaxLoc(s, &lo, &hi);
  if (hi <= 0) return;
  small_rgba_.create(s.rows, s.cols, CV_8UC4);
  // Self-information relative to this frame's maximum: below a quarter of it
  // the map stays transparent (0.4 of it), above it runs red-yellow-white ("hot").
  for (int y = 0; y < s.rows; ++y) {
    const float* in = s.ptr<float>(y);
    uint8_t* o = small_rgba_.ptr<uint8_t>(y);
    for (int x = 0; x < s.cols; ++x, o += 4) {
      const float v = std::clamp(in[x] / static_cast<float>(hi), 0.0f, 1.0f);
      const float u = std::clamp((v - 0.4f) / 0.6f, 0.0f, 1.0f);
      o[0] = static_cast<uint8_t>(255 * std::clamp(3 * u + 0.2f, 0.0f, 1.0f));
      o[1] = static_cast<uint8_t>(255 * std::clamp(3 * u - 1, 0.0f, 1.0f));
      o[2] = static_cast<uint8_t>(255 * std::clamp(3 * u - 2, 0.0f, 1.0f));
      o[3] = static_cast<uint8_t>(u > 0 ? 30 + 90 * u : 0);
    }
  }
  // The map's cells cover saliency_scale prepared px each; it spans the prepared frame.
  blend_over_area(small_rgba_, cv::INTER_LINEAR);
}

void DebugView::draw_history(const agent::StarRt& agent) {
  const auto& fhm = agent.executive_memory().fhm;
  if (fhm.cols() <= 0 || fhm.rows() <= 0) return;
  // The grid may overhang the frame by part of a cell: crop to the frame's cells.
  const int cols = std::min(fhm.cols(), (prep_w_ + fhm.cell_px() - 1) / fhm.cell_px());
  const int rows = std::min(fhm.rows(), (prep_h_ + fhm.cell_px() - 1) / fhm.cell_px());
  small_rgba_.create(rows, cols, CV_8UC4);
  const Rgb c = colours::kHistory;
  for (int r = 0; r < rows; ++r) {
    uint8_t* o = small_rgba_.ptr<uint8_t>(r);
    for (int q = 0; q < cols; ++q, o += 4) {
      const float v = std::clamp(fhm.cell(q, r), 0.0f, 1.0f);
      o[0] = c.r;
      o[1] = c.g;
      o[2] = c.b;
      o[3] = static_cast<uint8_t>(v < 0.02f ? 0 : 25 + 75 * v);
    }
  }
  blend_over_area(small_rgba_, cv::INTER_NEAREST);
}

void DebugView::draw_fovea(const agent::StarRt& agent) {
  const auto& bb = agent.executive_memory().blackboard;
  if (bb.empty()) return;
  const int s = def_.scale;
  const auto& fp = agent.config().vision.foveation;
  const double r = vision::fovea_radius_px(fp);
  const cv::Point c = ipt(to_view({bb.gaze_x, bb.gaze_y}));
  // Blur levels: a pixel at distance d takes level log2(d / r), so level k is reached at 2^k r.
  for (int k = 1; k <= fp.max_level; ++k) {
    const double d = r * std::pow(2.0, k);
    const cv::Size axes(static_cast<int>(std::lround(d * kx_)), static_cast<int>(std::lround(d * ky_)));
    cv::ellipse(canvas_, c, axes, 0, 0, 360, sc(colours::kBlurRing), 1, cv::LINE_8);
    const cv::Point lab(c.x + axes.width + 2 * s, c.y - 2 * s);
    if (lab.x + 14 * s < area_w_) outlined_text(canvas_, "L" + std::to_string(k), lab, colours::kBlurRing, 0.3 * s, 1);
  }
  const double cp = agent.config().parameters.fovea_radius_px();
  dashed_ellipse(canvas_, c, cv::Size(static_cast<int>(std::lround(cp * kx_)), static_cast<int>(std::lround(cp * ky_))),
                 colours::kCpFovea, s, poly_);
  cv::ellipse(canvas_, c, cv::Size(static_cast<int>(std::lround(r * kx_)), static_cast<int>(std::lround(r * ky_))), 0, 0,
              360, sc(colours::kFovea), s + 1, cv::LINE_8);
}

void DebugView::draw_lines(const agent::StarRt& agent) {
  for (const auto& l : agent.executive_memory().blackboard.lines)
    cv::line(canvas_, ipt(to_view({l.x1, l.y1})), ipt(to_view({l.x2, l.y2})),
             sc(l.surface < 0 ? colours::kGroundLine : colours::kLine), def_.scale + 1, cv::LINE_8);
}

void DebugView::draw_maxima(const agent::StarRt& agent) {
  const int s = def_.scale, a = 4 * s;
  for (const auto& m : agent.executive_memory().blackboard.maxima) {
    const cv::Point p = ipt(to_view({m.x, m.y}));
    cv::line(canvas_, {p.x - a, p.y - a}, {p.x + a, p.y + a}, sc(colours::kMaximum), s, cv::LINE_8);
    cv::line(canvas_, {p.x - a, p.y + a}, {p.x + a, p.y - a}, sc(colours::kMaximum), s, cv::LINE_8);
  }
}

void DebugView::draw_samples(const agent::StarRt& agent) {
  const int other = agent.classifier().other_class();
  const int s = def_.scale;
  // "other" (most of them) as single dots, so that the class votes stand out.
  for (const auto& p : agent.vision_output().samples) {
    const cv::Point q = ipt(to_view({p.x, p.y}));
    const int r = p.class_id == other || p.class_id < 0 ? s / 2 : s;
    cv::rectangle(canvas_, {q.x - r, q.y - r}, {q.x + r, q.y + r}, sc(class_colour(p.class_id, other)), cv::FILLED);
  }
}

void DebugView::draw_scene(const agent::StarRt& agent) {
  const auto& sc_ = agent.executive_memory().notepad.scene;
  const int s = def_.scale;
  auto platform = [&](const memory::PlatformEstimate& p, Rgb c, const char* label) {
    if (!p.found) return;
    const cv::Point a = ipt(to_view({p.edge.x1, p.edge.y1})), b = ipt(to_view({p.edge.x2, p.edge.y2}));
    cv::line(canvas_, a, b, sc(c), 3 * s, cv::LINE_8);
    for (cv::Point e : {a, b}) cv::line(canvas_, {e.x, e.y - 6 * s}, {e.x, e.y + 6 * s}, sc(c), 2 * s, cv::LINE_8);
    outlined_text(canvas_, label, {std::max(a.x, 2), a.y + 16 * s}, c, 0.4 * s, s);
  };
  platform(sc_.current, colours::kCurrentPlatform, "current");
  platform(sc_.next, colours::kNextPlatform, "next");
  if (sc_.runner_known) {
    // The runner's hitbox as the primitives assume it (24x28, prepared px).
    const cv::Point a = ipt(to_view({sc_.runner_x - 12, sc_.runner_y - 14})),
                    b = ipt(to_view({sc_.runner_x + 12, sc_.runner_y + 14}));
    if (sc_.runner_detected) cv::rectangle(canvas_, a, b, sc(colours::kRunnerEstimate), s, cv::LINE_8);
    else dashed_rect(canvas_, a, b, colours::kRunnerEstimate, s, 4 * s);
  }
  if (sc_.obstacle_found) {
    const cv::Point a = ipt(to_view({sc_.obstacle_x - 16, sc_.obstacle_y - 16})),
                    b = ipt(to_view({sc_.obstacle_x + 16, sc_.obstacle_y + 16}));
    cv::rectangle(canvas_, a, b, sc(colours::kObstacle), 2 * s, cv::LINE_8);
    outlined_text(canvas_, "obstacle", {a.x, a.y - 4 * s}, colours::kObstacle, 0.4 * s, s);
  }
}

void DebugView::draw_jump(const agent::StarRt& agent, double now_s) {
  const auto& m = agent.jump_model();
  const auto& np = agent.executive_memory().notepad;
  const auto& scene = np.scene;
  const int s = def_.scale;
  // The parabola in world coordinates: x = x0 + v t; it scrolls left with the
  // world by v (now - t0), so the runner itself stays on it at x0.
  auto curve = [&](double t0, double x0, double ground, double v, double hold, Rgb c, int thick) {
    poly_.clear();
    const double shift = v * (now_s - t0);
    double prev_h = 0;
    for (int i = 0; i <= 180; ++i) {
      const double t = i / 120.0;
      const double h = m.height(t, hold);
      const double y = ground - h;
      poly_.push_back(ipt(to_view({static_cast<float>(x0 + v * t - shift), static_cast<float>(y)})));
      if (i > 0 && h < prev_h && h <= 0) break;  // back down at take-off height
      if (y > prep_h_) break;
      prev_h = h;
    }
    cv::polylines(canvas_, poly_, false, sc(c), thick, cv::LINE_8);
  };
  if (flight_.active) {
    curve(flight_.t0, flight_.x0, flight_.ground_y, flight_.speed, flight_.hold_s, colours::kJump, 2 * s);
    const cv::Point p = ipt(to_view({static_cast<float>(flight_.x0), static_cast<float>(flight_.ground_y)}));
    char b[48];
    std::snprintf(b, sizeof b, "press %.0f ms", flight_.press_s * 1000);
    outlined_text(canvas_, b, {p.x - 20 * s, p.y + 16 * s}, colours::kJump, 0.4 * s, s);
  } else if (np.plan_valid && np.planned_press_s <= 0 && scene.runner_known && scene.current.found &&
             scene.speed_valid) {
    // The planner waits: what the longest press would do from here.
    const double v = scene.speed_px_s;
    curve(now_s, scene.runner_x, edge_y_at(scene.current.edge, scene.runner_x), v, m.effective_hold(m.press_cap_s, v),
          colours::kJumpReach, s);
  }
}

void DebugView::draw_gaze(const agent::StarRt& agent) {
  const int s = def_.scale;
  poly_.clear();
  const int n = static_cast<int>(trail_.size());
  for (int i = trail_n_; i >= 1; --i) {  // oldest first
    const GazePoint& g = trail_[static_cast<size_t>((trail_head_ - i + n) % n)];
    poly_.push_back(ipt(to_view({g.x, g.y})));
  }
  // Older fixations fade towards a third of the colour.
  const size_t m = poly_.size();
  for (size_t i = 0; i < m; ++i) {
    const double k = 0.35 + 0.65 * static_cast<double>(i + 1) / static_cast<double>(m);
    const cv::Scalar c(colours::kGaze.r * k, colours::kGaze.g * k, colours::kGaze.b * k);
    if (i > 0) cv::line(canvas_, poly_[i - 1], poly_[i], c, 1, cv::LINE_AA);
    cv::circle(canvas_, poly_[i], 2 * s, c, cv::FILLED, cv::LINE_8);
  }
  const auto& bb = agent.executive_memory().blackboard;
  const auto& d = agent.last_frame_decision();
  if (bb.empty()) return;
  const cv::Point now = ipt(to_view({bb.gaze_x, bb.gaze_y})), next = ipt(to_view({d.gaze_x, d.gaze_y}));
  if (now != next) cv::arrowedLine(canvas_, now, next, sc(colours::kNextGaze), s, cv::LINE_AA, 0, 0.15);
  const int a = 6 * s;
  cv::line(canvas_, {next.x - a, next.y}, {next.x + a, next.y}, sc(colours::kNextGaze), s, cv::LINE_8);
  cv::line(canvas_, {next.x, next.y - a}, {next.x, next.y + a}, sc(colours::kNextGaze), s, cv::LINE_8);
}

void DebugView::draw_objects(const agent::StarRt& agent) {
  const auto& names = agent.classifier().class_names();
  const int other = agent.classifier().other_class();
  const int s = def_.scale;
  const auto& dets = agent.executive_memory().blackboard.detections;
  // Labels first, then every anchor's outline, then every anchor: a label or
  // outline of one object (two crates side by side are 28 px apart) never
  // covers another's centroid.
  for (const auto& d : dets) {
    const cv::Point p = ipt(to_view({d.x, d.y}));
    char b[64];
    const char* name = d.class_id >= 0 && d.class_id < static_cast<int>(names.size()) ? names[d.class_id].c_str() : "?";
    std::snprintf(b, sizeof b, "%s %.2f", name, d.confidence);
    outlined_text(canvas_, b, {p.x + 6 * s, p.y - 6 * s}, class_colour(d.class_id, other), 0.42 * s, s);
  }
  for (const auto& d : dets) cv::circle(canvas_, ipt(to_view({d.x, d.y})), 4 * s + 1, cv::Scalar(0, 0, 0), cv::FILLED, cv::LINE_8);
  // The label's anchor: a dot of the class colour exactly at the centroid.
  for (const auto& d : dets)
    cv::circle(canvas_, ipt(to_view({d.x, d.y})), 3 * s, sc(class_colour(d.class_id, other)), cv::FILLED, cv::LINE_8);
}

void DebugView::draw_truth(const GroundTruth& t) {
  const int s = def_.scale;
  auto box = [&](const Box& b) {
    const cv::Point a = ipt(frame_to_view({static_cast<float>(b.x), static_cast<float>(b.y)})),
                    c = ipt(frame_to_view({static_cast<float>(b.x + b.w), static_cast<float>(b.y + b.h)}));
    dashed_rect(canvas_, a, c, colours::kTruth, s, 3 * s);
  };
  if (t.player_visible) box(t.player);
  for (const auto& o : t.objects)
    if (o.active) box(o.box);
}

void DebugView::draw_panel(const agent::StarRt& agent, const Frame& frame, OverlaySet overlays) {
  const int s = def_.scale;
  const int x0 = area_w_, pw = image_.width - area_w_;
  if (pw <= 0) return;
  cv::Mat panel = canvas_(cv::Rect(x0, 0, pw, image_.height));
  panel.setTo(sc(colours::kPanelBg));
  if (!overlays.on(Overlay::Panel)) return;
  const double fs = 0.36 * s;
  const int lh = 12 * s, left = x0 + 6 * s, max_chars = std::max(10, (pw - 12 * s) / (6 * s));
  int y = 12 * s;
  auto line = [&](const std::string& t, Rgb c = colours::kText) {
    if (y > image_.height - 2 * s) return;
    cv::putText(canvas_, t, {left, y}, cv::FONT_HERSHEY_SIMPLEX, fs, sc(c), 1, cv::LINE_AA);
    y += lh;
  };
  // Long text wraps at spaces over at most `max_lines` lines.
  auto wrapped = [&](const std::string& head, const std::string& body, int max_lines) {
    std::string t = head;
    size_t at = 0;
    int lines = 0;
    while (at < body.size() && lines < max_lines) {
      size_t end = body.find(' ', at);
      if (end == std::string::npos) end = body.size();
      std::string word = body.substr(at, end - at);
      if (t.size() + word.size() + 1 > static_cast<size_t>(max_chars) && t.size() > 2) {
        line(t);
        ++lines;
        t = "  ";
      }
      t += (t.empty() || t.back() == ' ' ? "" : " ") + word;
      at = end + 1;
    }
    if (lines < max_lines && !t.empty() && t != "  ") line(t);
  };
  char b[160];
  const auto& mem = agent.executive_memory();
  const auto& np = mem.notepad;
  const auto& scn = np.scene;
  const auto& tm = agent.step_timings();
  std::snprintf(b, sizeof b, "frame %lld  t %.2f s  step %lld", static_cast<long long>(frame.index), frame.time_s,
                static_cast<long long>(np.frames));
  line(b, {255, 255, 160});

  // Keys: held now (the agent's own events), with the planned press.
  const KeySet held = agent.held_keys();
  int kx = left;
  for (auto [k, name] : {std::pair{Key::Jump, "JUMP"}, std::pair{Key::Dash, "DASH"}, std::pair{Key::Down, "DOWN"}}) {
    const bool on = held.has(k);
    const cv::Rect r(kx, y - 9 * s, 40 * s, 12 * s);
    cv::rectangle(canvas_, r, on ? cv::Scalar(40, 200, 60) : cv::Scalar(70, 70, 80), cv::FILLED);
    cv::putText(canvas_, name, {kx + 4 * s, y}, cv::FONT_HERSHEY_SIMPLEX, fs, on ? cv::Scalar(0, 0, 0) : sc(colours::kText),
                1, cv::LINE_AA);
    kx += 44 * s;
  }
  const auto& d = agent.last_frame_decision();
  std::snprintf(b, sizeof b, "%s  presses %d", d.jumped ? "PRESS NOW" : "", np.key.presses);
  cv::putText(canvas_, b, {kx + 2 * s, y}, cv::FONT_HERSHEY_SIMPLEX, fs, sc(d.jumped ? colours::kJump : colours::kText), 1,
              cv::LINE_AA);
  y += lh + 2 * s;

  wrapped("CP:", agent.vte_path(), 3);
  if (!agent.last_status()) wrapped("error:", agent.last_status().message(), 2);
  if (np.plan_valid) std::snprintf(b, sizeof b, "plan: %s", np.planned_press_s > 0 ? "jump" : "wait");
  else std::snprintf(b, sizeof b, "plan: -");
  std::string t = b;
  if (d.jumped) {
    std::snprintf(b, sizeof b, " press %.0f ms", d.press_s * 1000);
    t += b;
  }
  std::snprintf(b, sizeof b, "  expect met %d failed %d%s", np.expectations_met, np.expectations_failed,
                np.expectation.predicate >= 0 ? " (pending)" : "");
  line(t + b);

  if (scn.runner_known) std::snprintf(b, sizeof b, "runner %.0f,%.0f %s", scn.runner_x, scn.runner_y,
                                      scn.runner_detected ? "seen" : "assumed");
  else std::snprintf(b, sizeof b, "runner: not found");
  t = b;
  if (scn.speed_valid) std::snprintf(b, sizeof b, "  speed %.0f px/s", scn.speed_px_s);
  else std::snprintf(b, sizeof b, "  speed -");
  line(t + b);
  auto plat = [&](const char* name, const memory::PlatformEstimate& p) {
    if (!p.found) return std::string(name) + " -";
    std::snprintf(b, sizeof b, "%s %.0f..%.0f@%.0f%s", name, p.edge.x1, p.edge.x2, edge_y_at(p.edge, p.edge.x1),
                  p.extends_past_right ? "+" : "");
    return std::string(b);
  };
  line(plat("current", scn.current) + "  " + plat("next", scn.next));
  if (scn.obstacle_found) {
    const auto& names = agent.classifier().class_names();
    std::snprintf(b, sizeof b, "obstacle %s at %.0f,%.0f",
                  scn.obstacle_class >= 0 && scn.obstacle_class < static_cast<int>(names.size())
                      ? names[scn.obstacle_class].c_str() : "?",
                  scn.obstacle_x, scn.obstacle_y);
    line(b);
  } else {
    line("obstacle -");
  }
  // Notepad variables.
  std::string vars;
  for (int i = 0; i < np.variables(); ++i) vars += (vars.empty() ? "" : " ") + np.var_name(i) + "=" + np.var(i).to_string();
  int tracked = 0;
  for (const auto& o : np.objects) tracked += o.seen >= 2 && o.missed == 0;
  std::snprintf(b, sizeof b, "tracks %zu (%d consistent) inhibition %s", np.objects.size(), tracked,
                mem.fhm.inhibition_on() ? "on" : "off");
  line(b);
  if (!vars.empty()) wrapped("notepad:", vars, 2);

  // Per-stage timings with bars against one 60 Hz tick (16.7 ms).
  y += 2 * s;
  const auto& v = agent.vision_output();
  std::snprintf(b, sizeof b, "lines %zu  maxima %zu  patches %d  objects %zu", v.lines.size(), v.maxima.size(),
                tm.patches, v.detections.size());
  line(b);
  const std::pair<const char*, double> stages[] = {{"prep", tm.prep},       {"foveate", tm.foveate},
                                                   {"lines", tm.lines},     {"saliency", tm.saliency},
                                                   {"maxima", tm.maxima},   {"classify", tm.classify},
                                                   {"cluster", tm.cluster}, {"executive", tm.executive},
                                                   {"total", tm.total},     {"view", render_ms_}};
  const int col_w = (pw - 12 * s) / 2, bar_w = col_w - 100 * s;
  for (size_t i = 0; i < std::size(stages); ++i) {
    const int cx = left + static_cast<int>(i % 2) * col_w;
    const int cy = y + static_cast<int>(i / 2) * lh;
    if (cy > image_.height - 2 * s) break;
    std::snprintf(b, sizeof b, "%-9s %5.1f", stages[i].first, stages[i].second);
    cv::putText(canvas_, b, {cx, cy}, cv::FONT_HERSHEY_SIMPLEX, fs, sc(colours::kText), 1, cv::LINE_AA);
    if (bar_w > 4) {
      const double share = std::clamp(stages[i].second / (1000.0 / 60), 0.0, 1.0);
      const cv::Rect r(cx + 94 * s, cy - 7 * s, std::max(1, static_cast<int>(bar_w * share)), 7 * s);
      cv::rectangle(canvas_, r, stages[i].second > 1000.0 / 60 ? cv::Scalar(230, 60, 60) : cv::Scalar(80, 150, 230),
                    cv::FILLED);
    }
  }
  y += static_cast<int>((std::size(stages) + 1) / 2) * lh + 2 * s;
  // Overlay keys: lit when on.
  int ox = left;
  for (const auto& o : kOverlays) {
    const char k[2] = {o.key, 0};
    cv::putText(canvas_, k, {ox, image_.height - 5 * s}, cv::FONT_HERSHEY_SIMPLEX, fs,
                overlays.on(o.id) ? cv::Scalar(255, 255, 255) : cv::Scalar(90, 90, 100), 1, cv::LINE_AA);
    ox += 11 * s;
  }
  cv::putText(canvas_, "keys toggle overlays", {ox + 4 * s, image_.height - 5 * s}, cv::FONT_HERSHEY_SIMPLEX, fs * 0.9,
              cv::Scalar(120, 120, 130), 1, cv::LINE_AA);
}

Status DebugView::render(const Frame& frame, const agent::StarRt& agent, OverlaySet ov, const GroundTruth* truth) {
  if (image_.width == 0) return Status::error("debug view: render before init");
  if (frame.image.width != frame_w_ || frame.image.height != frame_h_ || !frame.image.data)
    return Status::error("debug view: frame " + std::to_string(frame.image.width) + "x" +
                         std::to_string(frame.image.height) + " (expected " + std::to_string(frame_w_) + "x" +
                         std::to_string(frame_h_) + ")");
  const double t0 = now_ms();
  const double now_s = frame.time_s;
  draw_background(frame, agent);
  if (image_.height > area_h_) canvas_(cv::Rect(0, area_h_, area_w_, image_.height - area_h_)).setTo(cv::Scalar(0, 0, 0));
  if (ov.on(Overlay::Saliency)) draw_saliency(agent);
  if (ov.on(Overlay::History)) draw_history(agent);
  if (ov.on(Overlay::Truth) && truth) draw_truth(*truth);
  if (ov.on(Overlay::Fovea)) draw_fovea(agent);
  if (ov.on(Overlay::Lines)) draw_lines(agent);
  if (ov.on(Overlay::Scene)) draw_scene(agent);
  if (ov.on(Overlay::Maxima)) draw_maxima(agent);
  if (ov.on(Overlay::Samples)) draw_samples(agent);
  if (ov.on(Overlay::Jump)) draw_jump(agent, now_s);
  if (ov.on(Overlay::Gaze)) draw_gaze(agent);
  if (ov.on(Overlay::Objects)) draw_objects(agent);
  draw_panel(agent, frame, ov);
  render_ms_ = now_ms() - t0;
  return Status::ok();
}

}  // namespace star::tools
