// The visual debugger's view, rendered for a seeded rooftop game played by the
// real STAR-RT agent (shipped models), checked against what the blackboard and
// the notepad say: each overlay draws at the blackboard's coordinates mapped to
// the view (a centroid's label anchor has its class colour and lies inside that
// object's ground-truth box; the fovea ellipse is centred on the gaze with the
// foveator's radius; a line's midpoint has the line colour...), each overlay
// alone changes pixels and switching it off gives the bare frame back exactly.
// No display needed: the view is an image.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <functional>

#include "agent/star_rt.h"
#include "core/stats.h"
#include "games/game.h"
#include "games/ground_truth.h"
#include "run/agent_runner.h"
#include "tools/debug_view.h"
#include "tools/recorder.h"
#include "vision/foveate.h"

namespace star::tools {
namespace {

Rgb pixel(const RgbImage& img, int x, int y) {
  const uint8_t* p = &img.pixels[(static_cast<size_t>(y) * img.width + x) * 3];
  return {p[0], p[1], p[2]};
}
Rgb pixel(const RgbImage& img, cv::Point2f p) {
  return pixel(img, static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
}
// Does the 3x3 neighbourhood of p hold colour c?
bool near_colour(const RgbImage& img, cv::Point2f p, Rgb c) {
  const int x0 = static_cast<int>(std::lround(p.x)), y0 = static_cast<int>(std::lround(p.y));
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int x = x0 + dx, y = y0 + dy;
      if (x >= 0 && y >= 0 && x < img.width && y < img.height && pixel(img, x, y) == c) return true;
    }
  return false;
}
bool inside(const RgbImage& img, cv::Point2f p, int area_w, int area_h) {
  (void)img;
  return p.x >= 0 && p.y >= 0 && p.x < area_w - 0.5f && p.y < area_h - 0.5f;
}

OverlaySet only(Overlay o) {
  OverlaySet s;
  s.set(o, true);
  return s;
}

// Pixels of the game area that differ between two renders.
int64_t differing(const RgbImage& a, const RgbImage& b, int area_w, int area_h) {
  int64_t n = 0;
  for (int y = 0; y < area_h; ++y)
    for (int x = 0; x < area_w; ++x) n += !(pixel(a, x, y) == pixel(b, x, y));
  return n;
}

// Reports the game over once the test has seen what it needed, so the episode ends there.
class StoppableGame final : public Game {
 public:
  explicit StoppableGame(std::unique_ptr<Game> g) : g_(std::move(g)) {}
  bool stop = false;
  std::string_view name() const override { return g_->name(); }
  int frame_width() const override { return g_->frame_width(); }
  int frame_height() const override { return g_->frame_height(); }
  void reset(uint64_t seed) override { g_->reset(seed); }
  void step(KeySet keys) override { g_->step(keys); }
  void render(ImageView out) const override { g_->render(out); }
  double score() const override { return g_->score(); }
  bool over() const override { return stop || g_->over(); }
  std::string cause() const override { return g_->cause(); }
  int64_t ticks() const override { return g_->ticks(); }
  std::vector<uint8_t> save() const override { return g_->save(); }
  Status restore(const std::vector<uint8_t>& b) override { return g_->restore(b); }
  void truth(GroundTruth& out) const override { g_->truth(out); }

 private:
  std::unique_ptr<Game> g_;
};

struct Fixture {
  std::unique_ptr<StoppableGame> game;
  std::unique_ptr<agent::StarRt> agent;
};

Fixture make() {
  Fixture f;
  auto g = make_game("rooftop");
  EXPECT_TRUE(g) << g.message();
  if (g) f.game = std::make_unique<StoppableGame>(std::move(g.value()));
  agent::StarRtConfig cfg;
  auto a = agent::make_star_rt(cfg);
  EXPECT_TRUE(a) << a.message();
  if (a) f.agent = std::move(a.value());
  return f;
}

// Plays seed `seed` at a fixed 8 ms latency (the agent sees every tick) and
// calls `check` at every step once the view is updated; `check` returns true when done.
void play(Fixture& f, uint64_t seed, double seconds, DebugView& view,
          const std::function<bool(const Frame&, const agent::StarRt&)>& check) {
  run::AgentRunOptions ro;
  ro.seed = seed;
  ro.timing = run::Timing::Fixed;
  ro.fixed_latency_s = 0.008;
  ro.max_seconds = seconds;
  bool done = false;
  ro.on_frame = [&](const Game&, const Frame& fr, const AgentDecision&) {
    view.update(fr, *f.agent);
    if (!done) done = check(fr, *f.agent);
    f.game->stop = done;
  };
  run::run_agent_episode(*f.game, *f.agent, ro);
  EXPECT_TRUE(done) << "no step of seed " << seed << " met the test's conditions within " << seconds << " s";
}

// A runner detection whose centroid lies inside the runner's truth box, by the
// agent's own frame preparation (not the view's mapping), if any.
const vision::Detection* runner_in_box(const agent::StarRt& a, const GroundTruth& t, const Frame& fr) {
  const vision::FramePrep prep(a.config().vision.prep);
  const cv::Point2f lo = prep.to_prepared({float(t.player.x), float(t.player.y)}, fr.image),
                    hi = prep.to_prepared({float(t.player.x + t.player.w), float(t.player.y + t.player.h)}, fr.image);
  for (const auto& d : a.executive_memory().blackboard.detections)
    if (d.class_id == 0 && d.x >= lo.x && d.x < hi.x && d.y >= lo.y && d.y < hi.y) return &d;
  return nullptr;
}

TEST(DebugView, OverlaysLandWhereTheBlackboardSays) {
  Fixture f = make();
  ASSERT_TRUE(f.game && f.agent);
  DebugView view;
  ASSERT_TRUE(view.init(DebugViewDef{}, f.game->frame_width(), f.game->frame_height()));
  EXPECT_EQ(view.area_width(), 960);
  EXPECT_EQ(view.area_height(), 320);
  EXPECT_EQ(view.width() % 2, 0);
  EXPECT_EQ(view.height() % 2, 0);
  const double r_fovea = vision::fovea_radius_px(f.agent->config().vision.foveation);
  GroundTruth truth;
  play(f, 3, 12, view, [&](const Frame& fr, const agent::StarRt& a) -> bool {
    const auto& bb = a.executive_memory().blackboard;
    const auto& scene = a.executive_memory().notepad.scene;
    if (fr.index < 30 || bb.lines.empty() || !scene.current.found || bb.maxima.empty()) return false;
    f.game->truth(truth);
    const vision::Detection* runner = runner_in_box(a, truth, fr);
    if (!runner) return false;
    // The fovea must fit in the frame, so that its pixels' mean is its centre.
    const cv::Point2f g = view.to_view({bb.gaze_x, bb.gaze_y});
    const float rx = static_cast<float>(r_fovea) * view.kx(), ry = static_cast<float>(r_fovea) * view.ky();
    if (g.x - rx < 2 || g.y - ry < 2 || g.x + rx > view.area_width() - 3 || g.y + ry > view.area_height() - 3)
      return false;

    // The mapping agrees with the agent's own frame preparation.
    const vision::FramePrep prep(a.config().vision.prep);
    const cv::Point2f back = prep.to_frame({bb.gaze_x, bb.gaze_y}, fr.image);
    EXPECT_NEAR(g.x, back.x, 1e-3);
    EXPECT_NEAR(g.y, back.y, 1e-3);

    // No overlay: exactly the frame the agent saw.
    EXPECT_TRUE(view.render(fr, a, OverlaySet::none()));
    const RgbImage bare = view.image();
    int rows_differing = 0;
    for (int y = 0; y < fr.image.height; ++y)
      rows_differing += std::memcmp(fr.image.row(y), &bare.pixels[static_cast<size_t>(y) * bare.width * 3],
                                    static_cast<size_t>(fr.image.width) * 3) != 0;
    EXPECT_EQ(rows_differing, 0);
    // Panel off: a plain panel.
    EXPECT_EQ(pixel(bare, view.area_width() + 50, 50), colours::kPanelBg);

    const int aw = view.area_width(), ah = view.area_height();
    // Each overlay alone draws something; off again, the bare frame is back.
    for (Overlay o : {Overlay::Saliency, Overlay::History, Overlay::Fovea, Overlay::Lines, Overlay::Maxima,
                      Overlay::Samples, Overlay::Scene, Overlay::Gaze, Overlay::Objects}) {
      EXPECT_TRUE(view.render(fr, a, only(o)));
      EXPECT_GT(differing(view.image(), bare, aw, ah), 20) << overlay_table()[static_cast<int>(o)].name;
    }
    EXPECT_TRUE(view.render(fr, a, OverlaySet::all(), &truth));
    EXPECT_GT(differing(view.image(), bare, aw, ah), 2000);
    EXPECT_TRUE(view.render(fr, a, OverlaySet::none()));
    EXPECT_EQ(differing(view.image(), bare, aw, ah), 0);
    EXPECT_EQ(view.image().pixels, bare.pixels);

    // Objects: every centroid's anchor pixel has its class colour; the runner's lies in its truth box.
    const int other = a.classifier().other_class();
    for (OverlaySet s : {only(Overlay::Objects), OverlaySet::all()}) {
      EXPECT_TRUE(view.render(fr, a, s, &truth));
      for (const auto& d : bb.detections) {
        const cv::Point2f p = view.to_view({d.x, d.y});
        if (!inside(view.image(), p, aw, ah)) continue;
        EXPECT_EQ(pixel(view.image(), p), class_colour(d.class_id, other)) << "detection at " << d.x << "," << d.y;
      }
      const cv::Point2f p = view.to_view({runner->x, runner->y});
      EXPECT_TRUE(truth.player.contains(p.x, p.y));  // scale 1: view px = frame px
      EXPECT_EQ(pixel(view.image(), p), class_colour(0, other));
    }
    // Turning Objects off (all else but the class-coloured samples on) takes the
    // anchor's colour away. (A refined centroid is where the runner's samples
    // are densest, so one of their dots may cover it.)
    OverlaySet no_objects = OverlaySet::all();
    no_objects.set(Overlay::Objects, false);
    no_objects.set(Overlay::Samples, false);
    EXPECT_TRUE(view.render(fr, a, no_objects, &truth));
    EXPECT_NE(pixel(view.image(), view.to_view({runner->x, runner->y})), class_colour(0, other));

    // Fovea: the foveator's circle (an ellipse in the game frame) centred on the gaze.
    EXPECT_TRUE(view.render(fr, a, only(Overlay::Fovea)));
    double sx = 0, sy = 0, n = 0, worst = 0;
    for (int y = 0; y < ah; ++y)
      for (int x = 0; x < aw; ++x) {
        if (!(pixel(view.image(), x, y) == colours::kFovea) || pixel(bare, x, y) == colours::kFovea) continue;
        const double u = (x - g.x) / rx, v = (y - g.y) / ry;
        const double d = std::sqrt(u * u + v * v);
        if (d > 1.5) continue;  // the ring labels and outer rings are other colours anyway
        worst = std::max(worst, std::fabs(d - 1) * std::min(rx, ry));
        sx += x;
        sy += y;
        ++n;
      }
    EXPECT_GT(n, 100);
    EXPECT_NEAR(sx / n, g.x, 1.0);
    EXPECT_NEAR(sy / n, g.y, 1.0);
    EXPECT_LT(worst, 2.5) << "fovea ring off its radius by px";

    // Lines: each segment's midpoint has the line colour.
    EXPECT_TRUE(view.render(fr, a, only(Overlay::Lines)));
    for (const auto& l : bb.lines)
      EXPECT_TRUE(near_colour(view.image(), view.to_view({(l.x1 + l.x2) / 2, (l.y1 + l.y2) / 2}), colours::kLine))
          << "line " << l.x1 << "," << l.y1 << " - " << l.x2 << "," << l.y2;

    // Maxima: an X centred on each.
    EXPECT_TRUE(view.render(fr, a, only(Overlay::Maxima)));
    for (const auto& m : bb.maxima)
      EXPECT_TRUE(near_colour(view.image(), view.to_view({m.x, m.y}), colours::kMaximum));

    // Samples: each centre has a class colour, the last drawn its own.
    const auto& samples = a.vision_output().samples;
    EXPECT_FALSE(samples.empty());
    EXPECT_TRUE(view.render(fr, a, only(Overlay::Samples)));
    if (!samples.empty()) {
      const auto& last = samples.back();
      EXPECT_EQ(pixel(view.image(), view.to_view({last.x, last.y})), class_colour(last.class_id, other));
    }

    // Scene: the current platform's midpoint has the platform colour.
    EXPECT_TRUE(view.render(fr, a, only(Overlay::Scene)));
    const auto& e = scene.current.edge;
    EXPECT_TRUE(near_colour(view.image(), view.to_view({(e.x1 + e.x2) / 2, (e.y1 + e.y2) / 2}),
                            colours::kCurrentPlatform));

    // Gaze: the next fixation's cross.
    EXPECT_TRUE(view.render(fr, a, only(Overlay::Gaze)));
    const auto& dec = a.last_frame_decision();
    EXPECT_EQ(pixel(view.image(), view.to_view({dec.gaze_x, dec.gaze_y})), colours::kNextGaze);

    // Saliency: hot where AIM peaks, untouched where it is low.
    EXPECT_TRUE(view.render(fr, a, only(Overlay::Saliency)));
    const cv::Mat& sal = a.vision_output().saliency;
    const float cell = a.vision_output().saliency_scale;
    cv::Point peak;
    double lo, hi;
    cv::minMaxLoc(sal, &lo, &hi, nullptr, &peak);
    const cv::Point2f pv = view.to_view({(peak.x + 0.5f) * cell, (peak.y + 0.5f) * cell});
    EXPECT_FALSE(pixel(view.image(), pv) == pixel(bare, pv));
    int cold_checked = 0;
    for (int y = 1; y + 1 < sal.rows && cold_checked < 20; y += 3)
      for (int x = 1; x + 1 < sal.cols && cold_checked < 20; x += 3) {
        double m = 0;
        cv::minMaxLoc(sal(cv::Rect(x - 1, y - 1, 3, 3)), nullptr, &m);
        if (m >= 0.2 * hi) continue;
        const cv::Point2f q = view.to_view({(x + 0.5f) * cell, (y + 0.5f) * cell});
        EXPECT_EQ(pixel(view.image(), q), pixel(bare, q));
        ++cold_checked;
      }
    EXPECT_GT(cold_checked, 0);

    // Fixation history: tinted where the gaze has been, untouched where never.
    const auto& fhm = a.executive_memory().fhm;
    EXPECT_TRUE(view.render(fr, a, only(Overlay::History)));
    int hot = 0, cold = 0;
    for (int r = 0; r < fhm.rows(); ++r)
      for (int c = 0; c < fhm.cols(); ++c) {
        const cv::Point2f q = view.to_view({(c + 0.5f) * fhm.cell_px(), (r + 0.5f) * fhm.cell_px()});
        if (!inside(view.image(), q, aw, ah)) continue;
        const bool changed = !(pixel(view.image(), q) == pixel(bare, q));
        if (fhm.cell(c, r) > 0.3f) { EXPECT_TRUE(changed); ++hot; }
        if (fhm.cell(c, r) == 0.0f) { EXPECT_FALSE(changed); ++cold; }
      }
    EXPECT_GT(hot, 0);
    EXPECT_GT(cold, 0);

    // The panel: text on it when on.
    EXPECT_TRUE(view.render(fr, a, only(Overlay::Panel)));
    int64_t text_px = 0;
    for (int y = 0; y < view.height(); ++y)
      for (int x = aw; x < view.width(); ++x) text_px += !(pixel(view.image(), x, y) == colours::kPanelBg);
    EXPECT_GT(text_px, 500);

    // Cheap enough to run live: the whole view well under 10 ms of this thread's CPU.
    std::vector<double> ms;
    for (int i = 0; i < 15; ++i) {
      timespec t0{}, t1{};
      clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t0);
      EXPECT_TRUE(view.render(fr, a, OverlaySet::all(), &truth));
      clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t1);
      ms.push_back((t1.tv_sec - t0.tv_sec) * 1e3 + (t1.tv_nsec - t0.tv_nsec) / 1e6);
    }
    EXPECT_LT(median_of(ms), 10.0);
    if (std::getenv("STAR_VIEW_PROFILE")) {
      for (const auto& o : overlay_table()) {
        std::vector<double> t;
        for (int i = 0; i < 15; ++i) {
          timespec t0{}, t1{};
          clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t0);
          view.render(fr, a, only(o.id), &truth);
          clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t1);
          t.push_back((t1.tv_sec - t0.tv_sec) * 1e3 + (t1.tv_nsec - t0.tv_nsec) / 1e6);
        }
        std::printf("%-10s %.3f ms\n", o.name, median_of(t));
      }
      std::printf("all        %.3f ms\n", median_of(ms));
    }
    return true;
  });
}

// The jump overlay: after a press, the parabola starts at the take-off point and
// goes up by the jump model's apex, scrolling with the world.
TEST(DebugView, JumpParabolaStartsAtTheTakeOffAndPeaksAtTheModelsApex) {
  Fixture f = make();
  ASSERT_TRUE(f.game && f.agent);
  DebugView view;
  ASSERT_TRUE(view.init(DebugViewDef{}, f.game->frame_width(), f.game->frame_height()));
  play(f, 3, 30, view, [&](const Frame& fr, const agent::StarRt& a) -> bool {
    const auto& d = a.last_frame_decision();
    const auto& scene = a.executive_memory().notepad.scene;
    if (!d.jumped || !scene.runner_known || !scene.current.found || !scene.speed_valid) return false;
    const auto& e = scene.current.edge;
    const float t = std::clamp((scene.runner_x - e.x1) / std::max(1e-3f, e.x2 - e.x1), 0.0f, 1.0f);
    const float ground = e.y1 + (e.y2 - e.y1) * t;
    {
      // A big jump's apex may lie above the frame, where no pixel shows it: wait for another.
      const auto& m = a.jump_model();
      const double apex = m.apex(m.effective_hold(d.press_s, scene.speed_px_s));
      if (view.to_view({0, static_cast<float>(ground - apex)}).y < 2) return false;
    }
    EXPECT_TRUE(view.render(fr, a, OverlaySet::none()));
    const RgbImage bare = view.image();
    EXPECT_TRUE(view.render(fr, a, only(Overlay::Jump)));
    EXPECT_TRUE(near_colour(view.image(), view.to_view({scene.runner_x, ground}), colours::kJump));
    // The highest jump-coloured pixel is the apex, in view px.
    int top = view.area_height();
    for (int y = 0; y < view.area_height() && top == view.area_height(); ++y)
      for (int x = 0; x < view.area_width(); ++x)
        if (pixel(view.image(), x, y) == colours::kJump && !(pixel(bare, x, y) == colours::kJump)) {
          top = y;
          break;
        }
    const auto& m = a.jump_model();
    const double apex = m.apex(m.effective_hold(d.press_s, scene.speed_px_s));
    const double expected = view.to_view({0, static_cast<float>(ground - apex)}).y;
    EXPECT_NEAR(top, expected, 3.0) << "press " << d.press_s << " s, apex " << apex << " prepared px";
    return true;
  });
}

// Prepared background at scale 2: the view is the agent's own image, doubled.
TEST(DebugView, PreparedBackgroundAtScaleTwoMapsAgentCoordinatesByTheScale) {
  Fixture f = make();
  ASSERT_TRUE(f.game && f.agent);
  DebugView view;
  DebugViewDef def;
  def.scale = 2;
  def.background = Background::Prepared;
  ASSERT_TRUE(view.init(def, f.game->frame_width(), f.game->frame_height()));
  EXPECT_EQ(view.area_width(), 2048);
  EXPECT_EQ(view.area_height(), 512);
  play(f, 5, 10, view, [&](const Frame& fr, const agent::StarRt& a) -> bool {
    const auto& bb = a.executive_memory().blackboard;
    if (fr.index < 20 || bb.detections.empty()) return false;
    EXPECT_TRUE(view.render(fr, a, OverlaySet::none()));
    const cv::Mat& p = a.prepared();
    for (int y : {0, 100, 255})
      for (int x : {0, 333, 1023}) {
        const cv::Vec3b v = p.at<cv::Vec3b>(y, x);
        EXPECT_EQ(pixel(view.image(), 2 * x + 1, 2 * y + 1), (Rgb{v[0], v[1], v[2]}));
      }
    EXPECT_TRUE(view.render(fr, a, only(Overlay::Objects)));
    for (const auto& d : bb.detections) {
      EXPECT_FLOAT_EQ(view.to_view({d.x, d.y}).x, 2 * d.x);
      const cv::Point2f q = view.to_view({d.x, d.y});
      if (q.x < view.area_width() - 1 && q.y < view.area_height() - 1) {
        EXPECT_EQ(pixel(view.image(), q), class_colour(d.class_id, a.classifier().other_class()));
      }
    }
    return true;
  });
}

TEST(DebugView, OverlayListsAndKeys) {
  auto all = parse_overlays("all");
  ASSERT_TRUE(all);
  EXPECT_TRUE(all->on(Overlay::Truth));
  auto def = parse_overlays("default");
  ASSERT_TRUE(def);
  EXPECT_FALSE(def->on(Overlay::Truth));
  EXPECT_TRUE(def->on(Overlay::Fovea));
  auto some = parse_overlays("fovea,lines");
  ASSERT_TRUE(some);
  EXPECT_EQ(some->names(), "fovea,lines");
  auto drop = parse_overlays("-saliency,-history");
  ASSERT_TRUE(drop);
  EXPECT_FALSE(drop->on(Overlay::Saliency));
  EXPECT_FALSE(drop->on(Overlay::History));
  EXPECT_TRUE(drop->on(Overlay::Objects));
  auto bad = parse_overlays("fovea,lnes");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.message().find("'lnes'"), std::string::npos) << bad.message();
  EXPECT_FALSE(parse_overlays("fovea,-lines"));
  EXPECT_EQ(parse_overlays("none")->bits, 0u);
  // Every overlay has its own key, and the key finds it.
  for (const auto& o : overlay_table()) {
    EXPECT_EQ(overlay_for_key(o.key), o.id) << o.name;
    EXPECT_EQ(static_cast<int>(overlay_table()[static_cast<int>(o.id)].id), static_cast<int>(o.id));
  }
  EXPECT_EQ(overlay_for_key('#'), Overlay::Count);
  EXPECT_FALSE(parse_background("sideways"));
  DebugView v;
  EXPECT_FALSE(v.init(DebugViewDef{5}, 960, 320));
}

// The recorder makes an MP4 ffprobe can count, and refuses what x264 cannot take.
TEST(Recorder, WritesAnMp4WithEveryFrame) {
  const auto dir = std::filesystem::temp_directory_path() / "star_recorder_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "t.mp4").string();
  Recorder rec;
  RecorderDef def{path, 64, 48, 60};
  ASSERT_TRUE(rec.open(def));
  RgbImage img(64, 48);
  for (int k = 0; k < 12; ++k) {
    std::fill(img.pixels.begin(), img.pixels.end(), static_cast<uint8_t>(k * 20));
    ASSERT_TRUE(rec.write(img.view(), k == 11 ? 3 : 1));
  }
  RgbImage wrong(62, 48);
  EXPECT_FALSE(rec.write(wrong.view()));
  ASSERT_TRUE(rec.close());
  EXPECT_EQ(rec.frames(), 14);
  const std::string cmd = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                          "stream=width,height,nb_read_frames -of csv=p=0 '" + path + "'";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[128] = {0};
  ASSERT_NE(fgets(buf, sizeof buf, p), nullptr);
  pclose(p);
  EXPECT_EQ(std::string(buf), "64,48,14\n");
  Recorder odd;
  EXPECT_FALSE(odd.open(RecorderDef{path, 63, 48, 60}));
  Recorder nowhere;
  EXPECT_FALSE(nowhere.open(RecorderDef{(dir / "no" / "such" / "x.mp4").string(), 64, 48, 60}));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace star::tools
