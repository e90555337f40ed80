#include "vision/saliency.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace star::vision {

cv::Size aim_input_size(cv::Size prepared, float downscale) {
  return {std::max(1, static_cast<int>(std::lround(prepared.width / downscale))),
          std::max(1, static_cast<int>(std::lround(prepared.height / downscale)))};
}

void AimInput::make(const cv::Mat& rgb, int channels, float downscale) {
  CV_Assert(rgb.type() == CV_8UC3);
  cv::resize(rgb, small, aim_input_size(rgb.size(), downscale), 0, 0, cv::INTER_AREA);
  if (channels == 1) {
    cv::cvtColor(small, grey, cv::COLOR_RGB2GRAY);
    grey.convertTo(value, CV_32F, 1.0 / 255.0);
  } else {
    small.convertTo(value, CV_32FC3, 1.0 / 255.0);
  }
}

AimSaliency::AimSaliency(AimBasis basis, SaliencyParams params)
    : basis_(std::move(basis)), params_(params) {
  params_.bins = std::clamp(params_.bins, 2, 65535);
  filters_.resize(basis_.count, basis_.dims());
  std::copy(basis_.filters.begin(), basis_.filters.end(), filters_.data());
  counts_.assign(static_cast<size_t>(params_.bins), 0);
  table_.assign(static_cast<size_t>(params_.bins), 0.f);
}

float AimSaliency::coefficient(int k, int row, int col) const {
  return coef_(static_cast<long>(row) * valid_w_ + col, k);
}

void AimSaliency::compute(const cv::Mat& rgb, cv::Mat& info) {
  const int p = basis_.patch, c = basis_.channels, kk = basis_.count, d = basis_.dims();
  input_.make(rgb, c, basis_.downscale);
  const cv::Mat& in = input_.value;
  cell_w_ = static_cast<float>(rgb.cols) / in.cols;
  cell_h_ = static_cast<float>(rgb.rows) / in.rows;
  valid_w_ = std::max(0, in.cols - p + 1);
  valid_h_ = std::max(0, in.rows - p + 1);
  const long m = static_cast<long>(valid_w_) * valid_h_;
  info.create(in.size(), CV_32F);
  if (m == 0) { info.setTo(0); return; }

  // im2col: one row per valid position, ordered [channel][row][col] like the filters.
  patches_.resize(m, d);  // no-op once the size is known
  for (int r = 0; r < valid_h_; ++r) {
    for (int x = 0; x < valid_w_; ++x) {
      float* dst = patches_.data() + (static_cast<long>(r) * valid_w_ + x) * d;
      for (int ch = 0; ch < c; ++ch)
        for (int i = 0; i < p; ++i) {
          const float* src = in.ptr<float>(r + i) + static_cast<long>(x) * c + ch;
          for (int j = 0; j < p; ++j) dst[(ch * p + i) * p + j] = src[j * c];
        }
    }
  }
  // Correlation with every filter at once (the centring of the training data
  // only shifts each map by a constant, which the min/max scaling removes).
  coef_.resize(m, kk);
  coef_.noalias() = patches_ * filters_.transpose();

  raw_.create(valid_h_, valid_w_, CV_32F);
  raw_.setTo(0);
  float* acc = raw_.ptr<float>(0);  // continuous: created with its own size
  bin_of_.resize(static_cast<size_t>(m));
  const int bins = params_.bins;
  for (int k = 0; k < kk; ++k) {
    float lo = coef_(0, k), hi = lo;
    for (long i = 1; i < m; ++i) { lo = std::min(lo, coef_(i, k)); hi = std::max(hi, coef_(i, k)); }
    if (!(hi > lo)) continue;  // a constant map: every patch equally likely, -log 1 = 0
    const float scale = bins / (hi - lo);
    std::fill(counts_.begin(), counts_.end(), 0);
    for (long i = 0; i < m; ++i) {
      const int b = std::min(bins - 1, static_cast<int>((coef_(i, k) - lo) * scale));
      bin_of_[static_cast<size_t>(i)] = static_cast<uint16_t>(b);
      ++counts_[static_cast<size_t>(b)];
    }
    for (int b = 0; b < bins; ++b)
      table_[static_cast<size_t>(b)] = counts_[static_cast<size_t>(b)] > 0
          ? -std::log(static_cast<float>(counts_[static_cast<size_t>(b)]) / static_cast<float>(m)) : 0.f;
    for (long i = 0; i < m; ++i) acc[i] += table_[bin_of_[static_cast<size_t>(i)]];
  }
  double mn = 0;
  cv::minMaxLoc(raw_, &mn, nullptr);
  info.setTo(static_cast<float>(mn));
  raw_.copyTo(info(cv::Rect((p - 1) / 2, (p - 1) / 2, valid_w_, valid_h_)));
  if (params_.blur_sigma_px > 0) {
    const double sigma = params_.blur_sigma_px / (0.5 * (cell_w_ + cell_h_));
    cv::GaussianBlur(info, info, cv::Size(0, 0), sigma, sigma, cv::BORDER_REPLICATE);
  }
}

}  // namespace star::vision
