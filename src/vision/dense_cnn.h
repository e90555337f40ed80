// The patch CNN evaluated densely: the paper's network (2 convolutions, 2
// mean subsamplings, a linear read-out), with the convolutions computed once
// per frame over the 32x32-pixel tiles that some patch needs, then read out per
// patch. Overlapping patches (50 per maximum, sigma 10 px) share almost all of
// their convolution work, which is what makes the CNN fit a CPU frame budget:
// a patch costs ~217k multiply-adds alone, a tile ~0.5M for up to 64 patch origins.
//
// Exactness: a patch's output equals the per-patch network's when the patch's
// top-left corner is a multiple of pool^2 (4 px): the subsampling grids then
// line up with the tile grid. Patch corners are rounded down to that lattice
// (4 px is well inside the sigma-10 px spread of the sampled points).
#pragma once
#include <memory>
#include <vector>

#include "vision/classify.h"

namespace star::vision {

class DensePatchClassifier final : public PatchClassifier {
 public:
  // Fails unless pool == 2 and the sizes line up (as PatchNetConfig::validate checks).
  static Result<std::unique_ptr<DensePatchClassifier>> create(const PatchNetConfig& config,
                                                              const PatchNetWeights& weights);
  const std::vector<std::string>& class_names() const override { return config_.class_names; }
  int other_class() const override { return config_.other_class; }
  int patch_size() const override { return config_.patch_size; }
  void classify(const cv::Mat& image, const std::vector<cv::Point2f>& centres, std::vector<int>& classes,
                std::vector<float>& confidences) override;
  // The top-left corner the dense read-out uses for a centre (on the 4-px lattice).
  cv::Point quantised_origin(cv::Point2f centre, int width, int height) const;
  int tiles_computed() const { return tiles_computed_; }  // in the last classify()

 private:
  DensePatchClassifier(PatchNetConfig c, PatchNetWeights w) : config_(std::move(c)), w_(std::move(w)) {}
  void compute_tile(const cv::Mat& image, int tx, int ty);

  PatchNetConfig config_;
  PatchNetWeights w_;
  int img_w_ = 0, img_h_ = 0, cells_w_ = 0, cells_h_ = 0, tiles_w_ = 0, tiles_h_ = 0;
  std::vector<float> pool2_;         // [map][cells_h][cells_w], valid where its tile is done
  std::vector<uint8_t> tile_needed_;
  std::vector<float> in_, c1_, p1_, c2_;  // one tile's scratch
  int tiles_computed_ = 0;
};

// Loads a classifier file (see classify.h) and returns its dense evaluator.
Result<std::unique_ptr<PatchClassifier>> load_dense_patch_classifier(const std::string& path);

}  // namespace star::vision
