// Per-game geometry of the agent's vision: the prepared-frame size, the jump
// model's frame, the mean-shift bandwidth and the lines stage's lengths. Every
// side that prepares frames for the agent (the agent itself, the oracle's
// truth vision, patch collection, perceive) takes them from here, so the
// classifier is trained on the pixels the agent sees.
//
// rooftop keeps the defaults (1024x256, the paper's Canabalt numbers). dino
// keeps the frame (its classifier was trained on it) but samples far less of
// it (see game_vision.cpp). unicorn is the paper's square 512x512 window, kept square (no
// resize), with a 50 px bandwidth "to fit larger objects" (paper) and
// shorter lines (curved tops break into short straight runs).
#pragma once
#include <string>

#include "executive/program.h"
#include "vision/feed_forward.h"

namespace star::executive {

struct GameVision {
  cv::Size prepared{1024, 256};
  int model_frame_w = 960, model_frame_h = 320;  // the frame the jump model is learned in
  float bandwidth_px = 20;                        // mean-shift h, prepared px
  float min_line_px = 100;
  int max_lines = 10;
  // Platform tops by curve tracing (vision/curves.h) instead of Hough lines:
  // each traced top becomes a chain of segments on the blackboard.
  bool curves = false;
  // The refinement's vote floor for objects (vision/feed_forward.h).
  int refine_min_votes = vision::FeedForwardParams{}.refine_min_votes;
  float min_class_confidence = vision::FeedForwardParams{}.min_class_confidence;
  // Classes whose side-by-side objects are split apart (vision/cluster.h),
  // widths in prepared px by class id.
  std::vector<float> split_width_px;
  // How much of the frame the CNN reads: salient maxima kept, patch centres
  // drawn around each maximum and each attended point, the refinement's
  // looks (the defaults are the VH's, vision/feed_forward.h).
  int max_maxima = vision::MaximaParams{}.max_points;
  int samples_per_maximum = vision::FeedForwardParams{}.samples_per_maximum;
  int samples_per_attended = vision::FeedForwardParams{}.samples_per_attended;
  int refine_iterations = vision::FeedForwardParams{}.refine_iterations;
  int refine_samples = vision::FeedForwardParams{}.refine_samples;
  // Grey levels mapped onto a fixed palette before anything reads the frame
  // (vision/frame_prep.h): off by default.
  vision::LevelNormalisation levels;
  // Lines cut into figure and ground by the ink at and under them
  // (vision/line_surface.h): off by default.
  vision::SurfaceParams surface;
  bool operator==(const GameVision&) const = default;
};

// The game's geometry; the defaults for games without their own.
GameVision game_vision(const std::string& game);

// Writes it into the VH's parameters and the task's parameters (may be null).
void apply_game_vision(const GameVision& g, vision::FeedForwardParams& vision, StarParameters* params);

// The VH's default parameters with the game's geometry written in (for the
// defaults' games, the defaults): what collect and perceive run the pass with.
vision::FeedForwardParams game_vision_params(const std::string& game);

}  // namespace star::executive
