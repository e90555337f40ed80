// `star-rt collect patches`: labelled 30x30 grey patches for the patch CNN, cut
// from frames our game renders, prepared (960x320 -> 1024x256) and foveated at a
// random gaze exactly as the agent sees them, labelled by the ground truth.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/json.h"
#include "core/status.h"
#include "games/ground_truth.h"
#include "run/episode.h"
#include "vision/classify.h"
#include "vision/frame_prep.h"

namespace star::run {

// The game's classifier classes in class-id order, "other" last
// (rooftop: runner, crate, bomb, other, as its ground truth numbers them).
Result<std::vector<std::string>> classifier_classes(const std::string& game);

// An object's labelled area in prepared-frame pixels.
struct LabelBox {
  int class_id = 0;
  cv::Rect2f box;
  // Where the player is measured from (GroundTruth::player_torso's centre)
  // when the game gives it; otherwise the box's centre.
  bool has_ref = false;
  cv::Point2f ref{0, 0};
  cv::Point2f centre() const { return has_ref ? ref : cv::Point2f(box.x + box.width / 2, box.y + box.height / 2); }
};

// Truth boxes (runner when visible, active objects with a classifier class) mapped
// from frame pixels to prepared-frame pixels. Inactive objects (knocked crates) and
// class `other` objects get no box: points on them are "other".
void prepared_label_boxes(const GroundTruth& truth, const vision::FramePrep& prep, const ImageView& frame,
                          int other_class, std::vector<LabelBox>& out);

// The label of a point: the class of the smallest box containing it, else
// `other_class`; -1 (skip) when the point lies within `margin` px of a box edge,
// where the patch is half object and half not. With `player_core` > 0 the
// player's class (0) is given only within player_core x its height of its box
// centre; elsewhere in its box (or its margin) the point is skipped too.
int label_point(const std::vector<LabelBox>& boxes, cv::Point2f p, int other_class, float margin,
                float player_core = 0);

// The player for collection and evaluation: the rooftop oracle (it survives
// long, so every phase appears), or the scripted jumper when `oracle` is false.
std::unique_ptr<TruthPlayer> make_truth_player(const std::string& game, bool oracle);

struct CollectOptions {
  std::string game = "rooftop";
  uint32_t seed_first = 1000, seed_last = 1059;  // training seeds; perceive uses others
  int per_class = 6000;     // patches wanted per object class (runner, crate, bomb)
  int other = 18000;        // patches wanted of "other"
  double sigma_px = 10;     // spread of points around an object's centre, prepared px (as around a maximum)
  float margin_px = 2;      // skip points this close to a box edge
  // The player is labelled only near its centre (the paper's criterion: within
  // 1/4 of its height), so that the runner votes of the CNN cluster on the
  // centre: with its whole 51x38 box labelled, mean-shift centroids sat 10-17
  // px off and missed the criterion in a third of the frames.
  float player_core = 0.25f;
  // Hard negatives: with a classifier file here the sampling pass also
  // classifies, and each of its detections that the truth calls something
  // else adds a cloud of hard_negative_points (labelled by the truth, so
  // mostly "other": the facade rows, props and doors a previous net mistook).
  std::string hard_negative_model;
  int hard_negative_points = 8;
  int frame_stride = 12;    // sample every Nth tick (3x as often while a bomb is on screen)
  double max_game_seconds = 150;
  bool oracle = true;       // the oracle player, else the scripted jumper
  // Points around AIM maxima, as the agent samples them, when the game's basis
  // loads (data/models/<game>/aim_basis.bin); else around strong edges.
  std::string basis_path;   // default: vision::default_basis_path(game)
  int maxima_points = 12;   // of the pass's sampled points, per frame
  // Cut patches from the foveated frame (random gaze) rather than the prepared
  // one. Off by default, as the agent's CNN reads the prepared frame (see
  // FeedForwardParams::classify_foveated for why).
  bool foveated = false;
  // Called after each game: games done, games total, patches per class so far.
  std::function<void(int, int, const std::vector<int>&)> progress;
};

struct CollectReport {
  vision::PatchSet patches;
  std::vector<int> class_counts;
  std::vector<std::string> class_names;
  Json stats;  // games, frames, phase frame counts, player...
};

Result<CollectReport> collect_patches(const CollectOptions& options);

}  // namespace star::run
