#include "agent/patch_cache.h"

#include <algorithm>
#include <cmath>

namespace star::agent {

CachingPatchClassifier::CachingPatchClassifier(vision::PatchClassifier& inner, int cell_px)
    : inner_(&inner), cell_(std::max(1, cell_px)) {}

void CachingPatchClassifier::classify(const cv::Mat& image, const std::vector<cv::Point2f>& centres,
                                      std::vector<int>& classes, std::vector<float>& confidences) {
  const size_t n = centres.size();
  requested_ = static_cast<int>(n);
  keyed_.resize(n);
  slot_.resize(n);
  const float inv = 1.0f / static_cast<float>(cell_);
  for (size_t i = 0; i < n; ++i) {
    // Cells of cell_ px, centred on multiples of cell_ (round, not floor). Prepared
    // frames are far smaller than 65536 px, and negative centres clamp to cell 0.
    const auto cx = static_cast<uint32_t>(std::max(0.0f, std::round(centres[i].x * inv)));
    const auto cy = static_cast<uint32_t>(std::max(0.0f, std::round(centres[i].y * inv)));
    keyed_[i] = {(cy << 16) | (cx & 0xffffu), static_cast<uint32_t>(i)};
  }
  std::sort(keyed_.begin(), keyed_.end());  // total order on (key, index): deterministic
  unique_.clear();
  for (size_t i = 0; i < n; ++i) {
    if (i == 0 || keyed_[i].first != keyed_[i - 1].first) {
      const uint32_t k = keyed_[i].first;
      unique_.emplace_back(static_cast<float>((k & 0xffffu) * cell_), static_cast<float>((k >> 16) * cell_));
    }
    slot_[keyed_[i].second] = static_cast<uint32_t>(unique_.size() - 1);
  }
  classified_ = static_cast<int>(unique_.size());
  if (!unique_.empty()) inner_->classify(image, unique_, ucls_, uconf_);
  classes.resize(n);
  confidences.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const uint32_t s = slot_[i];
    classes[i] = s < ucls_.size() ? ucls_[s] : inner_->other_class();
    confidences[i] = s < uconf_.size() ? uconf_[s] : 0.0f;
  }
}

}  // namespace star::agent
