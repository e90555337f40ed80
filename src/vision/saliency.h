// AIM, Attention by Information Maximization (Bruce & Tsotsos 2005, 2009):
// saliency is the self-information -log p(patch) of each local patch relative
// to the rest of the same frame, with the patch coded in a sparse (ICA) basis
// whose coefficients are taken as independent, so -log p = sum_k -log p_k(a_k).
//
// How it fits the time budget (the whole feed-forward pass < 8 ms on one core):
// at the paper's 1024x256 with a 21x21x3 basis AIM costs ~8 GMAC (600 ms on
// this CPU). AIM's maps are coarse by nature (AIM.m blurs them with sigma = 8 px
// and resizes its input down), and the maxima only seed the CNN's 50 patches
// drawn with sigma 10 px around each, so we run it on the prepared frame shrunk
// by the basis' `downscale` (8: 128x32) with a small basis learned at that very
// scale (7x7, grey for the grey rooftop game): ~3k patches x K filters x 49
// weights is ~3 MMAC. (The committed rooftop basis: downscale 4, 9x9 grey,
// K = 24: 13.9k patches, 27 MMAC.) The correlation runs directly on the
// input planes, 4 positions x 12 filters per register block, every input
// value loaded once per block (an im2col + GEMM spent as long again copying
// patches and then read the coefficients across a row-major matrix). Density is the
// histogram of each coefficient map over the frame (per-map min/max scaling,
// bins b = min(B-1, floor(v * B))), turned into -log(count / N) by a per-map
// table: no log per pixel.
#pragma once
#include <vector>

#include <opencv2/core.hpp>

#include "vision/aim_basis.h"

namespace star::vision {

struct SaliencyParams {
  int bins = 64;              // histogram bins per coefficient map (~3k samples per map)
  float blur_sigma_px = 8;    // final Gaussian blur, prepared-frame pixels (AIM.m: 8); 0 = none
};

// AIM's input: the prepared CV_8UC3 frame shrunk by `downscale` (area
// averaging), grey if channels == 1, as CV_32F in [0, 1] (C planes
// interleaved). Shared with the basis training so both see the same pixels.
struct AimInput {
  cv::Mat small, grey;  // scratch, reused
  cv::Mat value;        // CV_32FC(channels), [0, 1]
  void make(const cv::Mat& rgb, int channels, float downscale);
};
cv::Size aim_input_size(cv::Size prepared, float downscale);

class AimSaliency {
 public:
  AimSaliency(AimBasis basis, SaliencyParams params = {});
  const AimBasis& basis() const { return basis_; }
  const SaliencyParams& params() const { return params_; }

  // `rgb`: the prepared (foveated) CV_8UC3 frame. Writes the self-information
  // map (CV_32F, nats) on the AIM grid, aim_input_size(rgb.size()) cells; the
  // (p-1)/2 border that has no full patch is padded with the map's minimum.
  void compute(const cv::Mat& rgb, cv::Mat& info);
  // Prepared-frame pixels per map cell along x and y, for the last compute().
  float cell_w() const { return cell_w_; }
  float cell_h() const { return cell_h_; }
  // Coefficient k of the last compute() at valid position (row, col) (tests).
  float coefficient(int k, int row, int col) const;
  int valid_cols() const { return valid_w_; }
  int valid_rows() const { return valid_h_; }
  // 8-lane AVX2 correlation (the default where the CPU has it) or the
  // 4-lane SSE2 one; equal up to float rounding.
  void set_wide(bool on);
  bool wide() const { return wide_; }

 private:
  void correlate();
  AimBasis basis_;
  SaliencyParams params_;
  int k_pad_ = 0;              // K rounded up to the register block (extra filters are 0)
  std::vector<float> wv_;      // filters broadcast to 4 lanes: [block][channel][row][col][12 filters]
  std::vector<float> planes_;  // [channel][rows][plane_w_]: the AIM input, padded for the last chunk
  int plane_w_ = 0, plane_h_ = 0;
  std::vector<float> coef_;    // [k_pad][valid_h][coef_w_]
  int coef_w_ = 0;
  std::vector<int> counts_;
  std::vector<float> table_;
  AimInput input_;
  std::vector<uint16_t> bin_of_;
  cv::Mat raw_;
  int valid_w_ = 0, valid_h_ = 0;
  bool wide_ = false;
  float cell_w_ = 1, cell_h_ = 1;
};

}  // namespace star::vision
