// The visual debugger's view (`star-rt watch`, docs/watch.md): one agent step
// of StarRt drawn into an RGB image: the frame it saw with the VH's and the
// executive's state on top, and a text panel on the right. Rendering into an
// image (not a window) is what lets the same view go to an SDL window, an MP4
// (tools/recorder.h), a PNG and the tests.
//
//   DebugView view; view.init(def, game.frame_width(), game.frame_height());
//   each agent step: view.update(frame, agent);                // trails, once per step
//                    view.render(frame, agent, overlays);      // any number of times
//                    view.image()                              // the picture
//
// Coordinates: the agent works in prepared-frame pixels (1024x256). With the
// Game background the view shows the game frame it saw (960x320) and maps
// every agent coordinate back through FramePrep::to_frame, so circles of the
// agent become ellipses (the prepared frame is squeezed vertically and
// stretched horizontally); with Prepared or Foveated the view shows the
// agent's own 1024x256 image and maps nothing. Then everything is multiplied
// by the integer scale. Overlays are drawn in a fixed order, objects last, so
// that a centroid's marker is never hidden by another overlay.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>

#include "core/image.h"
#include "core/status.h"
#include "games/ground_truth.h"

namespace star::agent {
class StarRt;
}

namespace star::tools {

// Each overlay has a name (for --overlays) and a window key that toggles it.
enum class Overlay : uint8_t {
  Saliency,    // AIM self-information as a heat map (blended)
  History,     // fixation history map (inhibition of return)
  Fovea,       // fovea ellipse, the blur-level rings, the CP's fovea radius
  Lines,       // line segments of the VH
  Maxima,      // salient local maxima
  Samples,     // sampled patch centres, coloured by the CNN's class
  Scene,       // external functions: current and next platform, runner, obstacle
  Jump,        // the planned jump's parabola (and the longest press while waiting)
  Gaze,        // gaze path of the last steps and the next fixation
  Objects,     // mean-shift centroids with class labels
  Truth,       // ground-truth boxes of the game (tools only; off by default)
  Panel,       // CP node path, notepad values, keys, per-stage timings
  Count
};

struct OverlayInfo {
  Overlay id;
  const char* name;
  char key;
  const char* what;
};
const std::array<OverlayInfo, static_cast<size_t>(Overlay::Count)>& overlay_table();

struct OverlaySet {
  uint32_t bits = 0;
  bool on(Overlay o) const { return bits >> static_cast<int>(o) & 1u; }
  void set(Overlay o, bool v) {
    if (v) bits |= 1u << static_cast<int>(o); else bits &= ~(1u << static_cast<int>(o));
  }
  void toggle(Overlay o) { set(o, !on(o)); }
  static OverlaySet all();       // every overlay
  static OverlaySet defaults();  // all but Truth
  static OverlaySet none() { return {}; }
  std::string names() const;     // "fovea,lines,..." (for --json and the panel)
};
// "default", "all", "none", or a comma-separated list of names ("fovea,lines");
// a leading '-' removes a name from the defaults ("-saliency,-history").
Result<OverlaySet> parse_overlays(std::string_view list);
// The overlay whose window key is `key` (lower case), or Overlay::Count.
Overlay overlay_for_key(char key);

enum class Background : uint8_t { Game, Prepared, Foveated };
Result<Background> parse_background(std::string_view name);

// Colours (RGB), documented in docs/watch.md; the tests read them here.
struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};
namespace colours {
inline constexpr Rgb kFovea{255, 255, 255}, kBlurRing{150, 150, 150}, kCpFovea{255, 255, 120};
inline constexpr Rgb kLine{0, 220, 255}, kGroundLine{0, 110, 128}, kMaximum{255, 0, 255};
inline constexpr Rgb kCurrentPlatform{255, 230, 0}, kNextPlatform{255, 120, 200};
inline constexpr Rgb kRunnerEstimate{255, 255, 255}, kObstacle{255, 90, 0};
inline constexpr Rgb kJump{120, 255, 120}, kJumpReach{60, 160, 60};
inline constexpr Rgb kGaze{255, 255, 0}, kNextGaze{255, 60, 60}, kTruth{200, 200, 255};
inline constexpr Rgb kHistory{0, 160, 255};
inline constexpr Rgb kPanelBg{24, 24, 32}, kText{230, 230, 230};
}  // namespace colours
// A class's colour: runner green, crate orange, bomb red, other grey, more classes from a palette.
Rgb class_colour(int class_id, int other_class);

struct DebugViewDef {
  int scale = 1;                        // view pixels per background pixel (1 to 4)
  Background background = Background::Game;
  int panel_width = 360;                // text panel, at scale 1 (multiplied by scale)
  int gaze_trail = 12;                  // agent steps of gaze path kept
};

class DebugView {
 public:
  // frame_w x frame_h: the game frame the agent is shown; prepared_w x prepared_h: the agent's working size.
  Status init(const DebugViewDef& def, int frame_w, int frame_h, int prepared_w = 1024, int prepared_h = 256);
  void reset();  // a new game: clears the trails

  // Once per agent step, after agent.step(frame): the gaze trail and the jump in flight.
  void update(const Frame& frame, const agent::StarRt& agent);
  // Draws the view of the agent's last step. `truth` (optional) for the Truth overlay.
  // Allocates nothing after the first call.
  Status render(const Frame& frame, const agent::StarRt& agent, OverlaySet overlays,
                const GroundTruth* truth = nullptr);

  const RgbImage& image() const { return image_; }
  ImageView view() { return image_.view(); }
  int width() const { return image_.width; }
  int height() const { return image_.height; }
  // The game area's size in the view (the panel lies to the right of it).
  int area_width() const { return area_w_; }
  int area_height() const { return area_h_; }
  // Where a prepared-frame point (agent coordinates) lands in the view.
  cv::Point2f to_view(cv::Point2f prepared) const { return {ox_ + prepared.x * kx_, oy_ + prepared.y * ky_}; }
  // Where a game-frame point (ground truth) lands in the view.
  cv::Point2f frame_to_view(cv::Point2f p) const;
  // View pixels per prepared pixel, horizontally and vertically.
  float kx() const { return kx_; }
  float ky() const { return ky_; }
  double last_render_ms() const { return render_ms_; }

 private:
  void draw_background(const Frame& frame, const agent::StarRt& agent);
  void draw_saliency(const agent::StarRt& agent);
  void draw_history(const agent::StarRt& agent);
  void draw_fovea(const agent::StarRt& agent);
  void draw_lines(const agent::StarRt& agent);
  void draw_maxima(const agent::StarRt& agent);
  void draw_samples(const agent::StarRt& agent);
  void draw_scene(const agent::StarRt& agent);
  void draw_jump(const agent::StarRt& agent, double now_s);
  void draw_gaze(const agent::StarRt& agent);
  void draw_objects(const agent::StarRt& agent);
  void draw_truth(const GroundTruth& truth);
  void draw_panel(const agent::StarRt& agent, const Frame& frame, OverlaySet overlays);
  // Blends a small CV_8UC4 (RGB + alpha) map, stretched over the prepared frame's area.
  void blend_over_area(const cv::Mat& rgba_small, int interpolation);

  DebugViewDef def_;
  int frame_w_ = 0, frame_h_ = 0, prep_w_ = 0, prep_h_ = 0;
  int area_w_ = 0, area_h_ = 0;
  float ox_ = 0, oy_ = 0, kx_ = 1, ky_ = 1;  // prepared -> view
  float fx_ = 1, fy_ = 1;                    // game frame -> view (Game background: the scale)
  RgbImage image_;
  cv::Mat canvas_;                            // wraps image_'s pixels
  cv::Mat small_rgba_, big_rgba_;             // heat map / history scratch
  std::vector<cv::Point> poly_;               // scratch for polylines

  struct GazePoint {
    float x = 0, y = 0;
  };
  std::vector<GazePoint> trail_;  // ring of the last gaze_trail fixations (prepared px)
  int trail_head_ = 0, trail_n_ = 0;
  // The last jump: where it took off (prepared px), when, and how it flies.
  struct Flight {
    bool active = false;
    double t0 = 0, x0 = 0, ground_y = 0, speed = 0, hold_s = 0, press_s = 0, t_end = 0;
  } flight_;
  double render_ms_ = 0;
  std::string text_;  // panel scratch
};

}  // namespace star::tools
