// A PatchClassifier in front of another that classifies each distinct patch
// once per frame: centres that round to the same cell (cell_px, default 2 px)
// are one patch, cut at the cell's centre. The pass samples 50 centres around
// each of up to 100 maxima, and neighbouring maxima (20 px apart) overlap, so
// many centres fall in the same 2 px cell; a 30 px patch shifted by at most
// 1 px is the same patch to a CNN trained on jittered crops.
// Nothing is kept between calls (each call is a new image); buffers are reused,
// so after the first frame nothing allocates.
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "vision/classify.h"

namespace star::agent {

class CachingPatchClassifier final : public vision::PatchClassifier {
 public:
  // `inner` must outlive this; cell_px >= 1 (1: only identical rounded pixels merge).
  CachingPatchClassifier(vision::PatchClassifier& inner, int cell_px);
  const std::vector<std::string>& class_names() const override { return inner_->class_names(); }
  int other_class() const override { return inner_->other_class(); }
  int patch_size() const override { return inner_->patch_size(); }
  void classify(const cv::Mat& image, const std::vector<cv::Point2f>& centres, std::vector<int>& classes,
                std::vector<float>& confidences) override;
  // Of the last call: centres asked for, distinct patches sent to the inner classifier.
  int last_requested() const { return requested_; }
  int last_classified() const { return classified_; }

 private:
  vision::PatchClassifier* inner_;
  int cell_;
  std::vector<std::pair<uint32_t, uint32_t>> keyed_;  // (cell key, centre index), sorted
  std::vector<uint32_t> slot_;                        // centre index -> distinct patch index
  std::vector<cv::Point2f> unique_;
  std::vector<int> ucls_;
  std::vector<float> uconf_;
  int requested_ = 0, classified_ = 0;
};

}  // namespace star::agent
