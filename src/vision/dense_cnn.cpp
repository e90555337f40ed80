#include "vision/dense_cnn.h"

#include <algorithm>
#include <cmath>

namespace star::vision {

namespace {
constexpr int kTileCells = 8;  // pool2 cells per tile side: 32 px at pool 2
}

Result<std::unique_ptr<DensePatchClassifier>> DensePatchClassifier::create(const PatchNetConfig& c,
                                                                           const PatchNetWeights& w) {
  if (Status s = c.validate(); !s) return s;
  if (c.pool != 2) return Status::error("dense classifier: pool " + std::to_string(c.pool) + " (expected 2)");
  const size_t k = c.class_names.size();
  if (k > 16) return Status::error("dense classifier: " + std::to_string(k) + " classes (expected at most 16)");
  const size_t f = static_cast<size_t>(c.features());
  if (w.conv1_w.size() != static_cast<size_t>(c.conv1_maps * c.conv1_kernel * c.conv1_kernel) ||
      w.conv1_b.size() != static_cast<size_t>(c.conv1_maps) ||
      w.conv2_w.size() != static_cast<size_t>(c.conv2_maps * c.conv1_maps * c.conv2_kernel * c.conv2_kernel) ||
      w.conv2_b.size() != static_cast<size_t>(c.conv2_maps) || w.fc_w.size() != k * f || w.fc_b.size() != k)
    return Status::error("dense classifier: weight sizes do not match the network's configuration");
  return std::unique_ptr<DensePatchClassifier>(new DensePatchClassifier(c, w));
}

cv::Point DensePatchClassifier::quantised_origin(cv::Point2f centre, int width, int height) const {
  const int q = config_.pool * config_.pool;
  cv::Point o = patch_origin(centre, config_.patch_size, width, height);
  return {o.x / q * q, o.y / q * q};
}

// One tile: the pool2 cells [tx*8, tx*8+8) x [ty*8, ty*8+8), computed from the
// grey input through conv1+ReLU, pool1, conv2+ReLU and pool2. Loops run along
// rows so that the compiler vectorises the inner ones.
void DensePatchClassifier::compute_tile(const cv::Mat& image, int tx, int ty) {
  const int c1m = config_.conv1_maps, k1 = config_.conv1_kernel;
  const int c2m = config_.conv2_maps, k2 = config_.conv2_kernel;
  const int c2n = 2 * kTileCells;          // conv2 outputs per side
  const int p1n = c2n + k2 - 1;            // pool1 cells per side
  const int c1n = 2 * p1n;                 // conv1 outputs per side
  const int inn = c1n + k1 - 1;            // input pixels per side
  const int x0 = tx * kTileCells * 4, y0 = ty * kTileCells * 4;
  in_.resize(static_cast<size_t>(inn) * inn);
  c1_.resize(static_cast<size_t>(c1m) * c1n * c1n);
  p1_.resize(static_cast<size_t>(c1m) * p1n * p1n);
  c2_.resize(static_cast<size_t>(c2n) * c2n);
  const int ch = image.channels();
  for (int y = 0; y < inn; ++y) {
    float* row = &in_[static_cast<size_t>(y) * inn];
    const int iy = y0 + y;
    if (iy >= image.rows) {
      std::fill(row, row + inn, 0.f);
      continue;
    }
    const uint8_t* src = image.ptr<uint8_t>(iy);
    for (int x = 0; x < inn; ++x) {
      const int ix = x0 + x;
      if (ix >= image.cols) {
        row[x] = 0.f;
        continue;
      }
      const uint8_t g = ch == 1 ? src[ix] : grey_of(src + static_cast<size_t>(ix) * ch);
      row[x] = g * (1.0f / 255.0f) - 0.5f;  // the network's input scaling
    }
  }
  // conv1 + ReLU
  for (int m = 0; m < c1m; ++m) {
    float* out = &c1_[static_cast<size_t>(m) * c1n * c1n];
    std::fill(out, out + c1n * c1n, w_.conv1_b[m]);
    for (int ky = 0; ky < k1; ++ky)
      for (int kx = 0; kx < k1; ++kx) {
        const float wv = w_.conv1_w[(static_cast<size_t>(m) * k1 + ky) * k1 + kx];
        for (int y = 0; y < c1n; ++y) {
          const float* src = &in_[static_cast<size_t>(y + ky) * inn + kx];
          float* dst = out + static_cast<size_t>(y) * c1n;
          for (int x = 0; x < c1n; ++x) dst[x] += wv * src[x];
        }
      }
    for (int i = 0; i < c1n * c1n; ++i) out[i] = std::max(out[i], 0.f);
    // pool1 (mean 2x2)
    float* p = &p1_[static_cast<size_t>(m) * p1n * p1n];
    for (int y = 0; y < p1n; ++y)
      for (int x = 0; x < p1n; ++x) {
        const float* a = out + static_cast<size_t>(2 * y) * c1n + 2 * x;
        p[y * p1n + x] = 0.25f * (a[0] + a[1] + a[c1n] + a[c1n + 1]);
      }
  }
  // conv2 + ReLU, then pool2 into the frame's pool2 map
  for (int o = 0; o < c2m; ++o) {
    std::fill(c2_.begin(), c2_.end(), w_.conv2_b[o]);
    for (int i = 0; i < c1m; ++i) {
      const float* p = &p1_[static_cast<size_t>(i) * p1n * p1n];
      for (int ky = 0; ky < k2; ++ky)
        for (int kx = 0; kx < k2; ++kx) {
          const float wv = w_.conv2_w[((static_cast<size_t>(o) * c1m + i) * k2 + ky) * k2 + kx];
          for (int y = 0; y < c2n; ++y) {
            const float* src = p + static_cast<size_t>(y + ky) * p1n + kx;
            float* dst = &c2_[static_cast<size_t>(y) * c2n];
            for (int x = 0; x < c2n; ++x) dst[x] += wv * src[x];
          }
        }
    }
    float* map = &pool2_[static_cast<size_t>(o) * cells_h_ * cells_w_];
    for (int y = 0; y < kTileCells; ++y) {
      const int cy = ty * kTileCells + y;
      if (cy >= cells_h_) break;
      for (int x = 0; x < kTileCells; ++x) {
        const int cx = tx * kTileCells + x;
        if (cx >= cells_w_) break;
        const float* a = &c2_[static_cast<size_t>(2 * y) * c2n + 2 * x];
        map[static_cast<size_t>(cy) * cells_w_ + cx] =
            0.25f * (std::max(a[0], 0.f) + std::max(a[1], 0.f) + std::max(a[c2n], 0.f) + std::max(a[c2n + 1], 0.f));
      }
    }
  }
}

void DensePatchClassifier::classify(const cv::Mat& image, const std::vector<cv::Point2f>& centres,
                                    std::vector<int>& classes, std::vector<float>& confidences) {
  const size_t n = centres.size();
  classes.resize(n);
  confidences.resize(n);
  tiles_computed_ = 0;
  if (n == 0) return;
  if (image.cols < config_.patch_size || image.rows < config_.patch_size) {  // no patch fits: nothing seen
    std::fill(classes.begin(), classes.end(), config_.other_class);
    std::fill(confidences.begin(), confidences.end(), 0.f);
    return;
  }
  if (image.cols != img_w_ || image.rows != img_h_) {
    img_w_ = image.cols;
    img_h_ = image.rows;
    cells_w_ = (img_w_ + 3) / 4;
    cells_h_ = (img_h_ + 3) / 4;
    tiles_w_ = (cells_w_ + kTileCells - 1) / kTileCells;
    tiles_h_ = (cells_h_ + kTileCells - 1) / kTileCells;
    pool2_.assign(static_cast<size_t>(config_.conv2_maps) * cells_h_ * cells_w_, 0.f);
    tile_needed_.assign(static_cast<size_t>(tiles_w_) * tiles_h_, 0);
  }
  std::fill(tile_needed_.begin(), tile_needed_.end(), 0);
  const int p2 = config_.pool2_size();
  for (const auto& c : centres) {
    cv::Point o = quantised_origin(c, img_w_, img_h_);
    const int cx0 = o.x / 4, cy0 = o.y / 4;
    for (int ty = cy0 / kTileCells; ty <= (cy0 + p2 - 1) / kTileCells && ty < tiles_h_; ++ty)
      for (int tx = cx0 / kTileCells; tx <= (cx0 + p2 - 1) / kTileCells && tx < tiles_w_; ++tx)
        tile_needed_[static_cast<size_t>(ty) * tiles_w_ + tx] = 1;
  }
  for (int ty = 0; ty < tiles_h_; ++ty)
    for (int tx = 0; tx < tiles_w_; ++tx)
      if (tile_needed_[static_cast<size_t>(ty) * tiles_w_ + tx]) {
        compute_tile(image, tx, ty);
        ++tiles_computed_;
      }
  const int k = static_cast<int>(config_.class_names.size());
  const int c2m = config_.conv2_maps;
  float logits[16];
  for (size_t i = 0; i < n; ++i) {
    cv::Point o = quantised_origin(centres[i], img_w_, img_h_);
    const int cx0 = o.x / 4, cy0 = o.y / 4;
    for (int j = 0; j < k; ++j) logits[j] = w_.fc_b[j];
    // Features in the network's flatten order: [map][row][col].
    for (int m = 0; m < c2m; ++m)
      for (int a = 0; a < p2; ++a) {
        const float* cell = &pool2_[(static_cast<size_t>(m) * cells_h_ + cy0 + a) * cells_w_ + cx0];
        const size_t f0 = (static_cast<size_t>(m) * p2 + a) * p2;
        for (int j = 0; j < k; ++j) {
          const float* wrow = &w_.fc_w[static_cast<size_t>(j) * config_.features() + f0];
          float s = 0;
          for (int b = 0; b < p2; ++b) s += wrow[b] * cell[b];
          logits[j] += s;
        }
      }
    int best = 0;
    for (int j = 1; j < k; ++j)
      if (logits[j] > logits[best]) best = j;
    double z = 0;
    for (int j = 0; j < k; ++j) z += std::exp(static_cast<double>(logits[j] - logits[best]));
    classes[i] = best;
    confidences[i] = static_cast<float>(1.0 / z);
  }
}

Result<std::unique_ptr<PatchClassifier>> load_dense_patch_classifier(const std::string& path) {
  auto net = CnnPatchClassifier::load(path);
  if (!net) return net.status();
  auto dense = DensePatchClassifier::create((*net)->config(), (*net)->weights());
  if (!dense) return Status::error(path + ": " + dense.message());
  return std::unique_ptr<PatchClassifier>(std::move(dense.value()));
}

}  // namespace star::vision
