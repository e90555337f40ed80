#include "vision/dense_cnn.h"

#include "vision/simd.h"

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include <algorithm>
#include <filesystem>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace star::vision {

namespace {
using namespace simd;
constexpr int kBlock1 = 6;   // conv1 maps per register block (x 2 output rows = 12 accumulators)
constexpr int kBlock2 = 12;  // conv2 maps per register block (12 accumulators)
constexpr int kMaxKv = 4;    // up to 16 classes, 4 per vector

// conv1 + ReLU of one block of 6 maps over two output rows, 4 outputs at a
// time: out[2m + dy][x] (rows out_step apart) for x in [0, len) rounded up to
// 4, from input rows in0 + iy * in_step, iy in [0, k1]; wt: [ky][kx][6] vectors.
void conv1_kernel(const float* in0, size_t in_step, int len, int k1, const v4* wt, const v4* bias, float* out,
                  size_t out_step) {
  for (int xc = 0; xc < len; xc += 4) {
    v4 a0[kBlock1], a1[kBlock1];  // output rows 0 and 1
    for (int m = 0; m < kBlock1; ++m) a0[m] = a1[m] = bias[m];
    // Input row iy feeds kernel row iy of output row 0 and kernel row iy-1 of output row 1.
    for (int iy = 0; iy <= k1; ++iy) {
      const float* src = in0 + iy * in_step + xc;
      for (int kx = 0; kx < k1; ++kx) {
        const v4 v = load(src + kx);
        if (iy < k1) {
          const v4* w = wt + (iy * k1 + kx) * kBlock1;
          for (int m = 0; m < kBlock1; ++m) a0[m] += w[m] * v;
        }
        if (iy > 0) {
          const v4* w = wt + ((iy - 1) * k1 + kx) * kBlock1;
          for (int m = 0; m < kBlock1; ++m) a1[m] += w[m] * v;
        }
      }
    }
    for (int m = 0; m < kBlock1; ++m) {
      store(out + 2 * m * out_step + xc, relu(a0[m]));
      store(out + (2 * m + 1) * out_step + xc, relu(a1[m]));
    }
  }
}

// conv2 + ReLU of one block of 12 maps over one output row, 4 outputs at a
// time: out[o][x] (rows out_step apart) for x in [0, len), from c1m planes
// (plane i at in0 + i * plane_step); wt: [in][ky][kx][12] vectors.
void conv2_kernel(const float* in0, size_t plane_step, size_t row_step, int c1m, int len, int k2, const v4* wt,
                  const v4* bias, float* out, size_t out_step) {
  for (int xc = 0; xc < len; xc += 4) {
    v4 a[kBlock2];
    for (int o = 0; o < kBlock2; ++o) a[o] = bias[o];
    for (int i = 0; i < c1m; ++i) {
      const float* plane = in0 + i * plane_step + xc;
      const v4* wi = wt + static_cast<size_t>(i) * k2 * k2 * kBlock2;
      for (int ky = 0; ky < k2; ++ky) {
        const float* src = plane + ky * row_step;
        for (int kx = 0; kx < k2; ++kx) {
          const v4 v = load(src + kx);
          const v4* w = wi + (ky * k2 + kx) * kBlock2;
          for (int o = 0; o < kBlock2; ++o) a[o] += w[o] * v;
        }
      }
    }
    for (int o = 0; o < kBlock2; ++o) store(out + o * out_step + xc, relu(a[o]));
  }
}
#if defined(__x86_64__)
// The same two kernels 8 outputs at a time with fused multiply-adds (AVX2):
// each weight is the first lane of its broadcast 4-lane vector. Each lane's
// sum runs in the same order as above, rounded once per multiply-add.
__attribute__((target("avx2"))) void conv1_kernel8(const float* in0, size_t in_step, int len, int k1,
                                                       const v4* wt, const v4* bias, float* out, size_t out_step) {
  const float* wf = reinterpret_cast<const float*>(wt);
  const float* bf = reinterpret_cast<const float*>(bias);
  const __m256 zero = _mm256_setzero_ps();
  for (int xc = 0; xc < len; xc += 8) {
    __m256 a0[kBlock1], a1[kBlock1];
    for (int m = 0; m < kBlock1; ++m) a0[m] = a1[m] = _mm256_broadcast_ss(bf + 4 * m);
    for (int iy = 0; iy <= k1; ++iy) {
      const float* src = in0 + iy * in_step + xc;
      for (int kx = 0; kx < k1; ++kx) {
        const __m256 v = _mm256_loadu_ps(src + kx);
        if (iy < k1) {
          const float* w = wf + 4 * (iy * k1 + kx) * kBlock1;
          for (int m = 0; m < kBlock1; ++m) a0[m] = _mm256_add_ps(a0[m], _mm256_mul_ps(_mm256_broadcast_ss(w + 4 * m), v));
        }
        if (iy > 0) {
          const float* w = wf + 4 * ((iy - 1) * k1 + kx) * kBlock1;
          for (int m = 0; m < kBlock1; ++m) a1[m] = _mm256_add_ps(a1[m], _mm256_mul_ps(_mm256_broadcast_ss(w + 4 * m), v));
        }
      }
    }
    for (int m = 0; m < kBlock1; ++m) {
      _mm256_storeu_ps(out + 2 * m * out_step + xc, _mm256_max_ps(a0[m], zero));
      _mm256_storeu_ps(out + (2 * m + 1) * out_step + xc, _mm256_max_ps(a1[m], zero));
    }
  }
}

__attribute__((target("avx2"))) void conv2_kernel8(const float* in0, size_t plane_step, size_t row_step, int c1m,
                                                       int len, int k2, const v4* wt, const v4* bias, float* out,
                                                       size_t out_step) {
  const float* wf = reinterpret_cast<const float*>(wt);
  const float* bf = reinterpret_cast<const float*>(bias);
  const __m256 zero = _mm256_setzero_ps();
  for (int xc = 0; xc < len; xc += 8) {
    __m256 a[kBlock2];
    for (int o = 0; o < kBlock2; ++o) a[o] = _mm256_broadcast_ss(bf + 4 * o);
    for (int i = 0; i < c1m; ++i) {
      const float* plane = in0 + i * plane_step + xc;
      const float* wi = wf + 4 * static_cast<size_t>(i) * k2 * k2 * kBlock2;
      for (int ky = 0; ky < k2; ++ky) {
        const float* src = plane + ky * row_step;
        for (int kx = 0; kx < k2; ++kx) {
          const __m256 v = _mm256_loadu_ps(src + kx);
          const float* w = wi + 4 * (ky * k2 + kx) * kBlock2;
          for (int o = 0; o < kBlock2; ++o) a[o] = _mm256_add_ps(a[o], _mm256_mul_ps(_mm256_broadcast_ss(w + 4 * o), v));
        }
      }
    }
    for (int o = 0; o < kBlock2; ++o) _mm256_storeu_ps(out + o * out_step + xc, _mm256_max_ps(a[o], zero));
  }
}
#endif
}  // namespace

Result<std::unique_ptr<DensePatchClassifier>> DensePatchClassifier::create(const PatchNetConfig& c,
                                                                           const PatchNetWeights& w) {
  if (Status s = c.validate(); !s) return s;
  if (c.pool != 2) return Status::error("dense classifier: pool " + std::to_string(c.pool) + " (expected 2)");
  const size_t k = c.class_names.size();
  if (k > 4 * kMaxKv) return Status::error("dense classifier: " + std::to_string(k) + " classes (expected at most 16)");
  const size_t f = static_cast<size_t>(c.features());
  if (w.conv1_w.size() != static_cast<size_t>(c.conv1_maps * c.conv1_kernel * c.conv1_kernel) ||
      w.conv1_b.size() != static_cast<size_t>(c.conv1_maps) ||
      w.conv2_w.size() != static_cast<size_t>(c.conv2_maps * c.conv1_maps * c.conv2_kernel * c.conv2_kernel) ||
      w.conv2_b.size() != static_cast<size_t>(c.conv2_maps) || w.fc_w.size() != k * f || w.fc_b.size() != k)
    return Status::error("dense classifier: weight sizes do not match the network's configuration");
  return std::unique_ptr<DensePatchClassifier>(new DensePatchClassifier(c, w));
}

DensePatchClassifier::DensePatchClassifier(PatchNetConfig c, PatchNetWeights w)
    : config_(std::move(c)), w_(std::move(w)) {
  const int c1m = config_.conv1_maps, k1 = config_.conv1_kernel;
  const int c2m = config_.conv2_maps, k2 = config_.conv2_kernel;
  const int k = static_cast<int>(config_.class_names.size()), nf = config_.features();
  c1_pad_ = round_up(c1m, kBlock1);
  c2_pad_ = round_up(c2m, kBlock2);
  kv_ = (k + 3) / 4;
  // Broadcast weights; maps past the real ones get zero weights (computed, never read).
  make_table(w1v_, static_cast<size_t>(c1_pad_) * k1 * k1);  // maps past the real ones: zero weights, computed, never read
  make_table(b1_, static_cast<size_t>(c1_pad_));
  make_table(w2v_, static_cast<size_t>(c2_pad_) * c1m * k2 * k2);
  make_table(b2_, static_cast<size_t>(c2_pad_));
  make_table(fcv_, static_cast<size_t>(nf) * kv_);
  make_table(fcb_, static_cast<size_t>(kv_));
  v4* w1 = aligned(w1v_);
  v4* b1 = aligned(b1_);
  for (int m = 0; m < c1m; ++m) {
    b1[m] = splat(w_.conv1_b[m]);
    const int blk = m / kBlock1, mm = m % kBlock1;
    for (int ky = 0; ky < k1; ++ky)
      for (int kx = 0; kx < k1; ++kx)
        w1[((static_cast<size_t>(blk) * k1 + ky) * k1 + kx) * kBlock1 + mm] =
            splat(w_.conv1_w[(static_cast<size_t>(m) * k1 + ky) * k1 + kx]);
  }
  v4* w2 = aligned(w2v_);
  v4* b2 = aligned(b2_);
  for (int o = 0; o < c2m; ++o) {
    b2[o] = splat(w_.conv2_b[o]);
    const int blk = o / kBlock2, oo = o % kBlock2;
    for (int i = 0; i < c1m; ++i)
      for (int ky = 0; ky < k2; ++ky)
        for (int kx = 0; kx < k2; ++kx)
          w2[(((static_cast<size_t>(blk) * c1m + i) * k2 + ky) * k2 + kx) * kBlock2 + oo] =
              splat(w_.conv2_w[((static_cast<size_t>(o) * c1m + i) * k2 + ky) * k2 + kx]);
  }
  // fc: lane j of vector (feature, jv) is class 4 jv + j (padding classes get 0).
  float* fc = reinterpret_cast<float*>(aligned(fcv_));
  float* fb = reinterpret_cast<float*>(aligned(fcb_));
  for (int j = 0; j < k; ++j) {
    fb[j] = w_.fc_b[j];
    for (int ft = 0; ft < nf; ++ft)
      fc[(static_cast<size_t>(ft) * kv_ + j / 4) * 4 + j % 4] = w_.fc_w[static_cast<size_t>(j) * nf + ft];
  }
  features_.assign(static_cast<size_t>(nf), 0.f);
  for (int s = 0; s < 768; ++s) {
    const uint8_t g = static_cast<uint8_t>(std::min(255, (s + 1) / 3));  // grey_of(): (r + g + b + 1) / 3
    grey_lut_[s] = g * (1.0f / 255.0f) - 0.5f;                           // the network's input scaling
  }
}

cv::Point DensePatchClassifier::quantised_origin(cv::Point2f centre, int width, int height) const {
  const int q = config_.pool * config_.pool;
  cv::Point o = patch_origin(centre, config_.patch_size, width, height);
  return {o.x / q * q, o.y / q * q};
}

// Grids: pool2 cell c (4 px) reads conv2 outputs 2c, 2c+1, which read pool1
// cells 2c .. 2c+k2, which read conv1 outputs 2(2c) .. 2(2c+k2)+1, which read
// pixels 4c .. 4c+2k2+k1. A patch at corner 4q reads pool2 cells q .. q+p2-1,
// hence pixels up to 4q+patch-1: inside the image. The grids carry slack past
// that for the kernels' last 4-wide chunk, whose extra lanes are discarded.
void DensePatchClassifier::resize_for(int width, int height) {
  img_w_ = width;
  img_h_ = height;
  const int k1 = config_.conv1_kernel, k2 = config_.conv2_kernel;
  cells_w_ = (img_w_ + 3) / 4;
  cells_h_ = (img_h_ + 3) / 4;
  p1_w_ = 2 * cells_w_ + k2 + 8;
  p1_h_ = 2 * cells_h_ + k2 + 1;
  grey_w_ = 2 * p1_w_ + k1 + 8;
  grey_h_ = 2 * p1_h_ + k1 + 1;
  grey_.assign(static_cast<size_t>(grey_w_) * grey_h_, 0.f);  // zeros: every read is finite
  pool1_.assign(static_cast<size_t>(c1_pad_) * p1_h_ * p1_w_, 0.f);
  pool2_.assign(static_cast<size_t>(config_.conv2_maps) * cells_h_ * cells_w_, 0.f);
  need2_.assign(static_cast<size_t>(cells_w_) * cells_h_, 0);
  need1_.assign(static_cast<size_t>(p1_w_) * p1_h_, 0);
  have2_.assign(need2_.size(), 0);
  have1_.assign(need1_.size(), 0);
  frame_fresh_ = true;
  grey_lo_.assign(static_cast<size_t>(grey_h_), 0);
  grey_hi_.assign(static_cast<size_t>(grey_h_), 0);
  scratch_w_ = round_up(2 * p1_w_, 8) + 8;
  scratch1_.assign(static_cast<size_t>(c1_pad_) * 2 * scratch_w_, 0.f);
  scratch2_.assign(static_cast<size_t>(c2_pad_) * 2 * scratch_w_, 0.f);
  stamp_.assign(static_cast<size_t>(cells_w_) * cells_h_, 0);
  slot_.assign(static_cast<size_t>(cells_w_) * cells_h_, 0);
  generation_ = 0;
}

void DensePatchClassifier::find_runs(const std::vector<uint8_t>& mask, int rows, int cols, std::vector<Run>& runs) {
  runs.clear();
  for (int y = 0; y < rows; ++y) {
    const uint8_t* m = &mask[static_cast<size_t>(y) * cols];
    int x = 0;
    while (x < cols) {
      while (x < cols && !m[x]) ++x;
      if (x == cols) break;
      const int b = x;
      while (x < cols && m[x]) ++x;
      runs.push_back({y, b, x});
    }
  }
}

// The grey input values of the pixels some needed pool1 cell reads.
void DensePatchClassifier::convert_grey(const cv::Mat& image) {
  const int ch = image.channels();
  for (int y = 0; y < img_h_; ++y) {
    const int lo = grey_lo_[static_cast<size_t>(y)], hi = std::min(img_w_, grey_hi_[static_cast<size_t>(y)]);
    if (hi <= lo) continue;
    const uint8_t* src = image.ptr<uint8_t>(y);
    float* dst = &grey_[static_cast<size_t>(y) * grey_w_];
    if (ch == 1) {
      for (int x = lo; x < hi; ++x) dst[x] = grey_lut_[std::min(765, 3 * src[x])];
    } else {
      for (int x = lo; x < hi; ++x) {
        const uint8_t* p = src + static_cast<size_t>(x) * ch;
        dst[x] = grey_lut_[p[0] + p[1] + p[2]];
      }
    }
  }
}

// conv1 + ReLU on the two conv1 rows under pool1 row r.row, columns
// 2 r.begin .. 2 r.end - 1, then the 2x2 mean into pool1.
void DensePatchClassifier::conv1_pool1(const Run& r) {
  const int c1m = config_.conv1_maps, k1 = config_.conv1_kernel;
  const int x0 = 2 * r.begin, len = 2 * (r.end - r.begin);
  const float* in0 = &grey_[static_cast<size_t>(2 * r.row) * grey_w_ + x0];
  for (int blk = 0; blk < c1_pad_ / kBlock1; ++blk) {
    const size_t w0 = static_cast<size_t>(blk) * k1 * k1 * kBlock1;
    float* out = &scratch1_[static_cast<size_t>(blk) * kBlock1 * 2 * scratch_w_];
#if defined(__x86_64__)
    if (wide_) {
      conv1_kernel8(in0, grey_w_, len, k1, aligned(w1v_) + w0, aligned(b1_) + blk * kBlock1, out, scratch_w_);
      continue;
    }
#endif
    conv1_kernel(in0, grey_w_, len, k1, aligned(w1v_) + w0, aligned(b1_) + blk * kBlock1, out, scratch_w_);
  }
  const int n = r.end - r.begin;
  for (int m = 0; m < c1m; ++m) {
    const float* s0 = &scratch1_[static_cast<size_t>(2 * m) * scratch_w_];
    const float* s1 = s0 + scratch_w_;
    float* p = &pool1_[(static_cast<size_t>(m) * p1_h_ + r.row) * p1_w_ + r.begin];
    for (int j = 0; j < n; ++j) p[j] = 0.25f * (s0[2 * j] + s0[2 * j + 1] + s1[2 * j] + s1[2 * j + 1]);
  }
}

// conv2 + ReLU on the two conv2 rows under pool2 row r.row, columns
// 2 r.begin .. 2 r.end - 1, then the 2x2 mean into pool2.
void DensePatchClassifier::conv2_pool2(const Run& r) {
  const int c1m = config_.conv1_maps, c2m = config_.conv2_maps, k2 = config_.conv2_kernel;
  const int x0 = 2 * r.begin, len = 2 * (r.end - r.begin);
  const size_t plane_step = static_cast<size_t>(p1_h_) * p1_w_;
  for (int blk = 0; blk < c2_pad_ / kBlock2; ++blk) {
    const size_t w0 = static_cast<size_t>(blk) * c1m * k2 * k2 * kBlock2;
    for (int dy = 0; dy < 2; ++dy) {
      const int row = 2 * r.row + dy;  // conv2 row = its top pool1 row
      const float* in0 = &pool1_[static_cast<size_t>(row) * p1_w_ + x0];
      float* out = &scratch2_[static_cast<size_t>(blk * kBlock2 * 2 + dy) * scratch_w_];
#if defined(__x86_64__)
      if (wide_) {
        conv2_kernel8(in0, plane_step, p1_w_, c1m, len, k2, aligned(w2v_) + w0, aligned(b2_) + blk * kBlock2, out,
                      2 * scratch_w_);
        continue;
      }
#endif
      conv2_kernel(in0, plane_step, p1_w_, c1m, len, k2, aligned(w2v_) + w0, aligned(b2_) + blk * kBlock2, out,
                   2 * scratch_w_);
    }
  }
  const int n = r.end - r.begin;
  for (int o = 0; o < c2m; ++o) {
    const float* s0 = &scratch2_[static_cast<size_t>(2 * o) * scratch_w_];
    const float* s1 = s0 + scratch_w_;
    float* p = &pool2_[(static_cast<size_t>(o) * cells_h_ + r.row) * cells_w_ + r.begin];
    for (int j = 0; j < n; ++j) p[j] = 0.25f * (s0[2 * j] + s0[2 * j + 1] + s1[2 * j] + s1[2 * j + 1]);
  }
}

// Logits of the patch whose pool2 cells start at (cx0, cy0), features in the
// network's flatten order [map][row][col], gathered first so that the dot
// products run over one contiguous array; four partial sums hide the adds' latency.
void DensePatchClassifier::read_out(int cx0, int cy0, int& cls, float& conf) {
  const int k = static_cast<int>(config_.class_names.size()), p2 = config_.pool2_size(), nf = config_.features();
  const v4* fc = aligned(fcv_);
  const v4* fb = aligned(fcb_);
  float* feat = features_.data();
  for (int m = 0, f = 0; m < config_.conv2_maps; ++m)
    for (int a = 0; a < p2; ++a, f += p2)
      std::memcpy(feat + f, &pool2_[(static_cast<size_t>(m) * cells_h_ + cy0 + a) * cells_w_ + cx0], sizeof(float) * p2);
  v4 sums[kMaxKv];
  for (int j = 0; j < kv_; ++j) {
    v4 s0 = {}, s1 = {}, s2 = {}, s3 = {};
    int f = 0;
    for (; f + 4 <= nf; f += 4) {
      s0 += fc[static_cast<size_t>(f) * kv_ + j] * feat[f];
      s1 += fc[static_cast<size_t>(f + 1) * kv_ + j] * feat[f + 1];
      s2 += fc[static_cast<size_t>(f + 2) * kv_ + j] * feat[f + 2];
      s3 += fc[static_cast<size_t>(f + 3) * kv_ + j] * feat[f + 3];
    }
    for (; f < nf; ++f) s0 += fc[static_cast<size_t>(f) * kv_ + j] * feat[f];
    sums[j] = fb[j] + ((s0 + s1) + (s2 + s3));
  }
  float logits[4 * kMaxKv];
  for (int j = 0; j < kv_; ++j) std::memcpy(logits + 4 * j, &sums[j], sizeof(v4));
  int best = 0;
  for (int j = 1; j < k; ++j)
    if (logits[j] > logits[best]) best = j;
  double z = 0;
  for (int j = 0; j < k; ++j) z += std::exp(static_cast<double>(logits[j] - logits[best]));
  cls = best;
  conf = static_cast<float>(1.0 / z);
}

void DensePatchClassifier::classify(const cv::Mat& image, const std::vector<cv::Point2f>& centres,
                                    std::vector<int>& classes, std::vector<float>& confidences) {
  const size_t n = centres.size();
  classes.resize(n);
  confidences.resize(n);
  cells2_computed_ = cells1_computed_ = 0;
  uniq_.clear();
  if (n == 0) return;
  if (image.cols < config_.patch_size || image.rows < config_.patch_size) {  // no patch fits: nothing seen
    std::fill(classes.begin(), classes.end(), config_.other_class);
    std::fill(confidences.begin(), confidences.end(), 0.f);
    return;
  }
  CV_Assert(image.depth() == CV_8U && (image.channels() == 1 || image.channels() == 3));
  if (image.cols != img_w_ || image.rows != img_h_) resize_for(image.cols, image.rows);
  // Cells of earlier calls are valid only within a frame, on the same buffer.
  if (!frame_open_ || frame_fresh_ || image.data != last_data_) {
    std::fill(have2_.begin(), have2_.end(), 0);
    std::fill(have1_.begin(), have1_.end(), 0);
    frame_fresh_ = false;
  }
  last_data_ = image.data;
  if (++generation_ == 0) {  // wrapped: forget every stamp
    std::fill(stamp_.begin(), stamp_.end(), 0);
    generation_ = 1;
  }
  // Distinct corners, and the pool2 cells they read.
  const int p2 = config_.pool2_size(), k2 = config_.conv2_kernel, k1 = config_.conv1_kernel;
  std::fill(need2_.begin(), need2_.end(), 0);
  patch_slot_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const cv::Point o = quantised_origin(centres[i], img_w_, img_h_);
    const int cx0 = o.x / 4, cy0 = o.y / 4;
    const size_t cell = static_cast<size_t>(cy0) * cells_w_ + cx0;
    if (stamp_[cell] != generation_) {
      stamp_[cell] = generation_;
      slot_[cell] = static_cast<int>(uniq_.size());
      uniq_.emplace_back(cx0, cy0);
      for (int a = 0; a < p2; ++a) std::memset(&need2_[cell + static_cast<size_t>(a) * cells_w_], 1, p2);
    }
    patch_slot_[i] = slot_[cell];
  }
  // Only cells not computed yet in this frame; then the pool1 cells under
  // them, and the input pixels under those.
  for (size_t i = 0; i < need2_.size(); ++i) {
    need2_[i] &= static_cast<uint8_t>(!have2_[i]);
    have2_[i] |= need2_[i];
  }
  find_runs(need2_, cells_h_, cells_w_, runs2_);
  std::fill(need1_.begin(), need1_.end(), 0);
  for (const Run& r : runs2_) {
    cells2_computed_ += r.end - r.begin;
    const int b = 2 * r.begin, e = 2 * (r.end - 1) + k2 + 1;
    for (int y = 2 * r.row; y <= 2 * r.row + k2; ++y) std::memset(&need1_[static_cast<size_t>(y) * p1_w_ + b], 1, e - b);
  }
  for (size_t i = 0; i < need1_.size(); ++i) {
    need1_[i] &= static_cast<uint8_t>(!have1_[i]);
    have1_[i] |= need1_[i];
  }
  find_runs(need1_, p1_h_, p1_w_, runs1_);
  std::fill(grey_lo_.begin(), grey_lo_.end(), img_w_);
  std::fill(grey_hi_.begin(), grey_hi_.end(), 0);
  for (const Run& r : runs1_) {
    cells1_computed_ += r.end - r.begin;
    // Columns read, with the last chunk's overhang (converted when inside the image, so every lane is finite).
    const int b = 2 * r.begin, e = 2 * r.begin + round_up(2 * (r.end - r.begin), 8) + k1 - 1;
    for (int y = 2 * r.row; y <= 2 * r.row + k1 && y < img_h_; ++y) {
      grey_lo_[static_cast<size_t>(y)] = std::min(grey_lo_[static_cast<size_t>(y)], b);
      grey_hi_[static_cast<size_t>(y)] = std::max(grey_hi_[static_cast<size_t>(y)], e);
    }
  }
  convert_grey(image);
  for (const Run& r : runs1_) conv1_pool1(r);
  for (const Run& r : runs2_) conv2_pool2(r);
  uniq_class_.resize(uniq_.size());
  uniq_conf_.resize(uniq_.size());
  for (size_t u = 0; u < uniq_.size(); ++u) read_out(uniq_[u].x, uniq_[u].y, uniq_class_[u], uniq_conf_[u]);
  ++work_.calls;
  work_.patches += static_cast<long>(n);
  work_.distinct += static_cast<long>(uniq_.size());
  work_.cells2 += cells2_computed_;
  work_.cells1 += cells1_computed_;
  for (size_t i = 0; i < n; ++i) {
    classes[i] = uniq_class_[static_cast<size_t>(patch_slot_[i])];
    confidences[i] = uniq_conf_[static_cast<size_t>(patch_slot_[i])];
  }
}

Result<std::unique_ptr<PatchClassifier>> load_dense_patch_classifier(const std::string& path) {
  auto net = CnnPatchClassifier::load(path);
  if (!net) return net.status();
  auto dense = DensePatchClassifier::create((*net)->config(), (*net)->weights());
  if (!dense) return Status::error(path + ": " + dense.message());
  return std::unique_ptr<PatchClassifier>(std::move(dense.value()));
}

Result<std::unique_ptr<PatchClassifier>> load_verifier(const std::string& path, const std::vector<std::string>& classes) {
  auto v = load_dense_patch_classifier(path);
  if (!v) return v.status();
  if (v.value()->class_names() != classes)
    return Status::error(path + ": verifier classes differ from the classifier's (expected the same classes)");
  return v;
}

std::string default_verifier_path(const std::string& game) {
  const auto p = std::filesystem::path(default_classifier_path(game)).parent_path() / "verifier.bin";
  return std::filesystem::exists(p) ? p.string() : std::string();
}

}  // namespace star::vision
