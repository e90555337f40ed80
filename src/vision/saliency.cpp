#include "vision/saliency.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "vision/simd.h"

#if defined(__x86_64__)
#include <immintrin.h>
#endif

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

namespace {
using namespace simd;
constexpr int kBlock = 12;  // filters per register block (12 accumulators)

// One block of 12 filters over one valid row, 4 positions at a time:
// out[o][x] (maps out_step apart) for x in [0, len) rounded up to 4, from c
// planes of p rows; wt: [channel][row][col][12] vectors.
void correlate_kernel(const float* in0, size_t plane_step, size_t row_step, int c, int p, int len, const v4* wt,
                      float* out, size_t out_step) {
  for (int x = 0; x < len; x += 4) {
    v4 a[kBlock] = {};
    for (int ch = 0; ch < c; ++ch)
      for (int i = 0; i < p; ++i) {
        const float* src = in0 + ch * plane_step + i * row_step + x;
        const v4* w = wt + static_cast<size_t>(ch * p + i) * p * kBlock;
        for (int j = 0; j < p; ++j, w += kBlock) {
          const v4 v = load(src + j);
          for (int o = 0; o < kBlock; ++o) a[o] += w[o] * v;
        }
      }
    for (int o = 0; o < kBlock; ++o) store(out + o * out_step + x, a[o]);
  }
}
#if defined(__x86_64__)
// The same, 8 positions at a time with fused multiply-adds (AVX2); each
// weight is the first lane of its broadcast 4-lane vector.
__attribute__((target("avx2"))) void correlate_kernel8(const float* in0, size_t plane_step, size_t row_step,
                                                           int c, int p, int len, const v4* wt, float* out,
                                                           size_t out_step) {
  const float* wf = reinterpret_cast<const float*>(wt);
  for (int x = 0; x < len; x += 8) {
    __m256 a[kBlock];
    for (int o = 0; o < kBlock; ++o) a[o] = _mm256_setzero_ps();
    for (int ch = 0; ch < c; ++ch)
      for (int i = 0; i < p; ++i) {
        const float* src = in0 + ch * plane_step + i * row_step + x;
        const float* w = wf + 4 * static_cast<size_t>(ch * p + i) * p * kBlock;
        for (int j = 0; j < p; ++j, w += 4 * kBlock) {
          const __m256 v = _mm256_loadu_ps(src + j);
          for (int o = 0; o < kBlock; ++o) a[o] = _mm256_add_ps(a[o], _mm256_mul_ps(_mm256_broadcast_ss(w + 4 * o), v));
        }
      }
    for (int o = 0; o < kBlock; ++o) _mm256_storeu_ps(out + o * out_step + x, a[o]);
  }
}
#endif
}  // namespace

AimSaliency::AimSaliency(AimBasis basis, SaliencyParams params)
    : basis_(std::move(basis)), params_(params) {
  params_.bins = std::clamp(params_.bins, 2, 65535);
  const int kk = basis_.count, p = basis_.patch, c = basis_.channels;
  k_pad_ = round_up(std::max(kk, 1), kBlock);
  make_table(wv_, static_cast<size_t>(k_pad_) * c * p * p);  // filters past K stay 0
  v4* w = aligned(wv_);
  for (int k = 0; k < kk; ++k)
    for (int ch = 0; ch < c; ++ch)
      for (int i = 0; i < p; ++i)
        for (int j = 0; j < p; ++j)
          w[((((static_cast<size_t>(k) / kBlock) * c + ch) * p + i) * p + j) * kBlock + k % kBlock] =
              splat(basis_.filter(k)[(ch * p + i) * p + j]);
  wide_ = wide_kernels();
  counts_.assign(static_cast<size_t>(params_.bins), 0);
  table_.assign(static_cast<size_t>(params_.bins), 0.f);
}

void AimSaliency::set_wide(bool on) { wide_ = on && wide_kernels(); }

float AimSaliency::coefficient(int k, int row, int col) const {
  return coef_[(static_cast<size_t>(k) * valid_h_ + row) * coef_w_ + col];
}

// coef[k][r][x] = sum over channel, i, j of filter k [ch][i][j] * plane ch [r+i][x+j],
// 4 positions x 12 filters at a time; the last chunk's extra lanes read the
// planes' zero padding and are never read back.
void AimSaliency::correlate() {
  const int p = basis_.patch, c = basis_.channels;
  const size_t plane_step = static_cast<size_t>(plane_h_) * plane_w_, map_step = static_cast<size_t>(valid_h_) * coef_w_;
  for (int blk = 0; blk < k_pad_ / kBlock; ++blk) {
    const size_t w0 = static_cast<size_t>(blk) * c * p * p * kBlock;
    for (int r = 0; r < valid_h_; ++r) {
      const float* in0 = &planes_[static_cast<size_t>(r) * plane_w_];
      float* out = &coef_[(static_cast<size_t>(blk) * kBlock * valid_h_ + r) * coef_w_];
#if defined(__x86_64__)
      if (wide_) {
        correlate_kernel8(in0, plane_step, plane_w_, c, p, valid_w_, aligned(wv_) + w0, out, map_step);
        continue;
      }
#endif
      correlate_kernel(in0, plane_step, plane_w_, c, p, valid_w_, aligned(wv_) + w0, out, map_step);
    }
  }
}

void AimSaliency::compute(const cv::Mat& rgb, cv::Mat& info) {
  const int p = basis_.patch, c = basis_.channels, kk = basis_.count;
  input_.make(rgb, c, basis_.downscale);
  const cv::Mat& in = input_.value;
  cell_w_ = static_cast<float>(rgb.cols) / in.cols;
  cell_h_ = static_cast<float>(rgb.rows) / in.rows;
  valid_w_ = std::max(0, in.cols - p + 1);
  valid_h_ = std::max(0, in.rows - p + 1);
  const long m = static_cast<long>(valid_w_) * valid_h_;
  info.create(in.size(), CV_32F);
  if (m == 0) { info.setTo(0); return; }

  // The input planes, zero-padded on the right for the last chunk.
  coef_w_ = round_up(valid_w_, 8);  // whole 8-lane chunks: a row's last one must not spill into the next map
  const int pw = coef_w_ + p + 4, ph = in.rows;
  if (pw != plane_w_ || ph != plane_h_) {
    plane_w_ = pw;
    plane_h_ = ph;
    planes_.assign(static_cast<size_t>(c) * ph * pw, 0.f);
    coef_.assign(static_cast<size_t>(k_pad_) * valid_h_ * coef_w_, 0.f);
  }
  for (int ch = 0; ch < c; ++ch)
    for (int y = 0; y < in.rows; ++y) {
      const float* src = in.ptr<float>(y) + ch;
      float* dst = &planes_[(static_cast<size_t>(ch) * ph + y) * pw];
      for (int x = 0; x < in.cols; ++x) dst[x] = src[static_cast<size_t>(x) * c];
    }
  // Correlation with every filter (the centring of the training data only
  // shifts each map by a constant, which the min/max scaling removes).
  correlate();

  raw_.create(valid_h_, valid_w_, CV_32F);
  raw_.setTo(0);
  float* acc = raw_.ptr<float>(0);  // continuous: created with its own size
  bin_of_.resize(static_cast<size_t>(m));
  const int bins = params_.bins;
  for (int k = 0; k < kk; ++k) {
    const float* map = &coef_[static_cast<size_t>(k) * valid_h_ * coef_w_];
    v4 lo4 = splat(map[0]), hi4 = lo4;
    float lo = map[0], hi = lo;
    for (int r = 0; r < valid_h_; ++r) {
      const float* row = map + static_cast<size_t>(r) * coef_w_;
      int x = 0;
      for (; x + 4 <= valid_w_; x += 4) {
        const v4 v = load(row + x);
        lo4 = v < lo4 ? v : lo4;
        hi4 = v > hi4 ? v : hi4;
      }
      for (; x < valid_w_; ++x) { lo = std::min(lo, row[x]); hi = std::max(hi, row[x]); }
    }
    for (int l = 0; l < 4; ++l) { lo = std::min(lo, lo4[l]); hi = std::max(hi, hi4[l]); }
    if (!(hi > lo)) continue;  // a constant map: every patch equally likely, -log 1 = 0
    const float scale = bins / (hi - lo);
    std::fill(counts_.begin(), counts_.end(), 0);
    uint16_t* bin = bin_of_.data();
    for (int r = 0; r < valid_h_; ++r) {
      const float* row = map + static_cast<size_t>(r) * coef_w_;
      uint16_t* b = bin + static_cast<size_t>(r) * valid_w_;
      for (int x = 0; x < valid_w_; ++x) b[x] = static_cast<uint16_t>(std::min(bins - 1, static_cast<int>((row[x] - lo) * scale)));
      for (int x = 0; x < valid_w_; ++x) ++counts_[b[x]];
    }
    for (int b = 0; b < bins; ++b)
      table_[static_cast<size_t>(b)] = counts_[static_cast<size_t>(b)] > 0
          ? -std::log(static_cast<float>(counts_[static_cast<size_t>(b)]) / static_cast<float>(m)) : 0.f;
    for (long i = 0; i < m; ++i) acc[i] += table_[bin[i]];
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
