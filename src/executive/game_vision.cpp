#include "executive/game_vision.h"

namespace star::executive {

GameVision game_vision(const std::string& game) {
  GameVision g;
  // Rooftop's crates (class 1) come in rows: 28 frame px wide, 30 prepared.
  // Seeds 5000-5002, 5000 frames: 18 of the 53 objects missed were the
  // second crate of a pair found as one.
  if (game == "rooftop") g.split_width_px = {0, 30, 0};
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
  return g;
}

void apply_game_vision(const GameVision& g, vision::FeedForwardParams& v, StarParameters* p) {
  v.prep.output = g.prepared;
  v.cluster.mean_shift.bandwidth = g.bandwidth_px;
  v.lines.min_length = g.min_line_px;
  v.lines.max_lines = g.max_lines;
  v.trace_curves = g.curves;
  v.refine_min_votes = g.refine_min_votes;
  v.min_class_confidence = g.min_class_confidence;
  v.cluster.split_width_px = g.split_width_px;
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
