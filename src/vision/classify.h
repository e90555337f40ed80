// The VH's patch classifier: a small CNN (2 convolution + 2 subsampling layers
// + a fully-connected output, as in the paper) that labels 30x30 patches of the
// foveated prepared frame (runner, crate, bomb, other for rooftop).
// LibTorch lives only in classify.cpp; nothing here exposes a torch type.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>
#include <opencv2/core.hpp>
#include "core/status.h"
namespace star::vision {
class PatchClassifier {
 public:
  virtual ~PatchClassifier() = default;
  virtual const std::vector<std::string>& class_names() const = 0;  // e.g. runner, crate, bomb, other
  virtual int other_class() const = 0;                               // index of "other"
  virtual int patch_size() const = 0;                                // 30
  // Classifies patch_size() square patches of `image` (CV_8UC3, the foveated prepared frame) centred at `centres`
  // (clamped inside the image). Writes one class id and its probability per centre.
  virtual void classify(const cv::Mat& image, const std::vector<cv::Point2f>& centres,
                        std::vector<int>& classes, std::vector<float>& confidences) = 0;
};
Result<std::unique_ptr<PatchClassifier>> load_patch_classifier(const std::string& path);
}  // namespace star::vision

// ---- Additions: the CNN itself, its file, its training. -------------------
namespace star::vision {

// Where a game's trained classifier lives by default: data/models/<game>/classifier.bin,
// found relative to the working directory, else to this source tree.
std::string default_classifier_path(const std::string& game);

// The network's shape. The input is ONE grey channel: every rooftop colour is a
// grey (R = G = B), so RGB would triple the first layer's cost for no information.
// Sizes for 30x30: 30 -conv5-> 26 -pool2-> 13 -conv4-> 10 -pool2-> 5 (x12 maps = 300 features).
// (6c5-2s-12c5-2s cannot pool 9x9; see algorithms-facts.md section 4.)
struct PatchNetConfig {
  std::vector<std::string> class_names{"runner", "crate", "bomb", "other"};
  int other_class = 3;
  int patch_size = 30;
  int conv1_maps = 6, conv1_kernel = 5;
  int conv2_maps = 12, conv2_kernel = 4;
  int pool = 2;  // mean subsampling, scale x scale, stride = scale
  // Checks that every map size divides by the pool and the classes make sense.
  Status validate() const;
  int conv1_size() const { return patch_size - conv1_kernel + 1; }
  int pool1_size() const { return conv1_size() / pool; }
  int conv2_size() const { return pool1_size() - conv2_kernel + 1; }
  int pool2_size() const { return conv2_size() / pool; }
  int features() const { return conv2_maps * pool2_size() * pool2_size(); }
};

// The network's parameters in row-major torch layout, for tests that run a plain
// reference forward pass: conv weights [out][in][ky][kx], fc weights [class][feature]
// with features ordered [map][y][x].
struct PatchNetWeights {
  std::vector<float> conv1_w, conv1_b, conv2_w, conv2_b, fc_w, fc_b;
};

// Labelled grey patches, each patch_size^2 bytes row-major; `groups` is the game
// seed a patch came from, so that held-out sets are split by seed, not by patch.
struct PatchSet {
  int patch_size = 30;
  std::vector<uint8_t> pixels;
  std::vector<uint8_t> labels;
  std::vector<uint32_t> groups;
  size_t size() const { return labels.size(); }
  const uint8_t* patch(size_t i) const { return pixels.data() + i * patch_size * patch_size; }
};

// The grey value of an RGB pixel as the network sees it: (r + g + b + 1) / 3.
inline uint8_t grey_of(const uint8_t* rgb) { return static_cast<uint8_t>((rgb[0] + rgb[1] + rgb[2] + 1) / 3); }
// The top-left corner of the size x size patch centred at `centre`, clamped so
// that the patch lies inside a w x h image (w, h >= size).
cv::Point patch_origin(cv::Point2f centre, int size, int w, int h);
// Cuts the grey patch centred at `centre` (clamped) from a CV_8UC3 or CV_8UC1 image.
void cut_grey_patch(const cv::Mat& image, cv::Point2f centre, int size, uint8_t* out);

struct TrainOptions {
  int epochs = 20;
  int batch_size = 64;
  double learning_rate = 2e-3;  // Adam
  double lr_final_fraction = 1.0;  // cosine decay per epoch to this share of learning_rate (1: constant)
  uint64_t seed = 1;            // weight init (torch::manual_seed) and shuffling (star::Rng)
  // Called after every batch: epoch (0-based), epochs, patches done in this epoch, total, running mean loss.
  std::function<void(int, int, size_t, size_t, double)> progress;
};

struct TrainReport {
  double train_accuracy = 0, heldout_accuracy = 0;
  std::vector<double> heldout_class_accuracy;  // recall per class
  std::vector<int> heldout_class_count;
  std::vector<std::vector<int>> confusion;  // [truth][predicted] on the held-out set
  double final_loss = 0;
  double seconds = 0;
};

// The LibTorch CNN. One thread (torch::set_num_threads(1)); inference reuses its
// input tensor, so a frame allocates only what torch's operators allocate inside.
class CnnPatchClassifier final : public PatchClassifier {
 public:
  // A freshly initialised network (deterministic from `seed`).
  static Result<std::unique_ptr<CnnPatchClassifier>> create(const PatchNetConfig& config, uint64_t seed);
  // Loads a file written by save(); a missing, truncated or corrupt file, or one whose
  // class names differ from `expected_classes` (when not empty), is an error naming the path.
  static Result<std::unique_ptr<CnnPatchClassifier>> load(const std::string& path,
                                                           const std::vector<std::string>& expected_classes = {});
  ~CnnPatchClassifier() override;

  const std::vector<std::string>& class_names() const override;
  int other_class() const override;
  int patch_size() const override;
  void classify(const cv::Mat& image, const std::vector<cv::Point2f>& centres, std::vector<int>& classes,
                std::vector<float>& confidences) override;
  // Classifies pre-cut grey patches (n x patch_size^2 bytes), in batches of `batch`.
  void classify_patches(const uint8_t* patches, size_t n, int* classes, float* confidences, size_t batch = 512);

  Result<TrainReport> train(const PatchSet& train_set, const PatchSet& heldout, const TrainOptions& options);
  Status save(const std::string& path, const std::string& note = "") const;
  const PatchNetConfig& config() const;
  PatchNetWeights weights() const;

 private:
  struct Impl;
  explicit CnnPatchClassifier(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace star::vision
