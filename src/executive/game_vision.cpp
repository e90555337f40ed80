#include "executive/game_vision.h"

namespace star::executive {

GameVision game_vision(const std::string& game) {
  GameVision g;
  // Rooftop's crates (class 1) come in rows: 28 frame px wide, 30 prepared.
  // Seeds 5000-5002, 5000 frames: 18 of the 53 objects missed were the
  // second crate of a pair found as one.
  if (game == "rooftop") {
    g.split_width_px = {0, 30, 0};
    // Every surface one runs on has dark ink on its top, the city behind
    // has none: a roof top that runs on into a skyline top at its height is
    // cut where its ink ends (vision/line_surface.h).
    g.surface.on = true;
  }
  if (game == "unicorn") {
    g.prepared = {512, 512};
    g.model_frame_w = g.model_frame_h = 512;
    g.bandwidth_px = 50;
    g.min_line_px = 30;
    g.max_lines = 24;
    g.curves = true;
    // Stars and fairies keep the looser floor: at 16 votes the seeded unicorn
    // game scored 4,186 instead of 5,671 (not yet studied why).
    g.refine_min_votes = 8;
    g.min_class_confidence = 0;
  }
  if (game == "dino") {
    // The dino's scene holds the dino, one to three obstacles and a few
    // clouds on white: 20 maxima cover it, and the tracked objects are
    // attended anyway. With the VH's 100 maxima x 50 patches and two
    // refinements the step took 17-27 ms (classify 5-11, cluster and
    // refinement 2-3) and the loop ran at 25-36 fps; the game runs at 60.
    // Now ~3.6 ms when not preempted (classify 0.7, cluster 0.5). 12 maxima
    // found a new obstacle later (median x 723-845 against 899 of 1024).
    g.max_maxima = 20;
    g.samples_per_maximum = 30;
    g.samples_per_attended = 30;
    g.refine_iterations = 1;
    // Night mode inverts the page every 700 points (through 1.5 s of greys):
    // the classifier was trained on day frames (white, sprites #535353).
    g.levels.on = true;
  }
  return g;
}

void apply_game_vision(const GameVision& g, vision::FeedForwardParams& v, StarParameters* p) {
  v.prep.output = g.prepared;
  v.prep.levels = g.levels;
  v.surface = g.surface;
  v.cluster.mean_shift.bandwidth = g.bandwidth_px;
  v.lines.min_length = g.min_line_px;
  v.lines.max_lines = g.max_lines;
  v.trace_curves = g.curves;
  v.refine_min_votes = g.refine_min_votes;
  v.min_class_confidence = g.min_class_confidence;
  v.cluster.split_width_px = g.split_width_px;
  v.maxima.max_points = g.max_maxima;
  v.samples_per_maximum = g.samples_per_maximum;
  v.samples_per_attended = g.samples_per_attended;
  v.refine_iterations = g.refine_iterations;
  v.refine_samples = g.refine_samples;
  if (p) {
    p->meanshift_bandwidth_px = g.bandwidth_px;
    p->min_line_px = g.min_line_px;
    p->max_lines = g.max_lines;
  }
}

vision::FeedForwardParams game_vision_params(const std::string& game) {
  vision::FeedForwardParams v;
  apply_game_vision(game_vision(game), v, nullptr);
  return v;
}

}  // namespace star::executive
