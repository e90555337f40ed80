// The patch CNN evaluated densely: the paper's network (2 convolutions, 2
// mean subsamplings, a linear read-out), with the convolutions computed once
// per frame on the frame-wide grids of each layer, and only where some patch
// needs them, then read out per patch. Overlapping patches (50 per maximum,
// sigma 10 px) share almost all of their convolution work, which is what makes
// the CNN fit a CPU frame budget: a patch costs ~217k multiply-adds alone, a
// pool2 cell (4x4 px) ~7.5k.
//
// Exactness: a patch's output equals the per-patch network's (up to float
// rounding: sums run in another order) when the patch's top-left corner is a
// multiple of pool^2 (4 px): the subsampling grids then line up with the
// frame's grids. Patch corners are rounded down to that lattice (4 px is well
// inside the sigma-10 px spread of the sampled points).
//
// What is computed: the pool2 cells of every distinct patch corner, then the
// pool1 cells those cells read (the need masks are dilated layer by layer),
// then the grey input pixels those read. Each layer runs along the rows' runs
// of needed cells, 4 outputs at a time in SSE-sized vectors, with a block of
// output maps (6 for conv1 over 2 rows, 12 for conv2) held in registers while
// every input value is loaded once per block.
#pragma once
#include <memory>
#include <vector>

#include "vision/classify.h"
#include "vision/simd.h"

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
  // Between begin_frame() and end_frame(), every classify() is on the same
  // image (the pass's main batch and its refinement batches): cells that an
  // earlier call computed are reused, only new ones are computed. Outside
  // such a bracket each call starts afresh. A call on an image of another
  // size or buffer starts afresh too.
  void begin_frame() { frame_open_ = true; frame_fresh_ = true; }
  // 8-lane AVX2 convolutions (the default where the CPU has them) or the
  // 4-lane SSE2 ones; both equal the per-patch network up to float rounding.
  void set_wide(bool on) { wide_ = on && simd::wide_kernels(); }
  bool wide() const { return wide_; }
  void end_frame() { frame_open_ = false; }
  // The top-left corner the dense read-out uses for a centre (on the 4-px lattice).
  cv::Point quantised_origin(cv::Point2f centre, int width, int height) const;
  // In the last classify(): pool2 cells (4x4 px each) and pool1 cells computed
  // (not counting those reused from earlier calls of the frame), and the
  // distinct patch corners read out.
  int cells_computed() const { return cells2_computed_; }
  int pool1_cells_computed() const { return cells1_computed_; }
  int distinct_patches() const { return static_cast<int>(uniq_.size()); }
  // The same summed over every classify() since construction (a frame may call it more than once).
  struct Work {
    long calls = 0, patches = 0, distinct = 0, cells2 = 0, cells1 = 0;
  };
  const Work& work() const { return work_; }

 private:
  struct Run {
    int row, begin, end;  // cells [begin, end) of one grid row
  };
  DensePatchClassifier(PatchNetConfig c, PatchNetWeights w);
  void resize_for(int width, int height);
  void convert_grey(const cv::Mat& image);
  void conv1_pool1(const Run& r);
  void conv2_pool2(const Run& r);
  void read_out(int cx0, int cy0, int& cls, float& conf);
  static void find_runs(const std::vector<uint8_t>& mask, int rows, int cols, std::vector<Run>& runs);

  PatchNetConfig config_;
  PatchNetWeights w_;
  int c1_pad_ = 0, c2_pad_ = 0, kv_ = 0;  // maps rounded up to the register blocks; class vectors
  // Weights ordered for the kernels' inner loops: conv1 [block][ky][kx][6],
  // conv2 [block][in][ky][kx][12]; fc [feature][kv] broadcast to 4 lanes (4 classes per vector).
  // (each broadcast to 4 lanes, see simd.h).
  std::vector<float> w1v_, b1_, w2v_, b2_, fcv_, fcb_;
  float grey_lut_[768];  // (r + g + b) -> the network's input value of grey_of()

  int img_w_ = 0, img_h_ = 0;
  int cells_w_ = 0, cells_h_ = 0;  // pool2 grid (4 px cells)
  int p1_w_ = 0, p1_h_ = 0;        // pool1 grid (2 px cells), padded for the kernels' reads
  int grey_w_ = 0, grey_h_ = 0;    // input grid, padded
  std::vector<float> grey_;        // [grey_h][grey_w], valid where some needed cell reads it
  std::vector<float> pool1_;       // [c1_pad][p1_h][p1_w]
  std::vector<float> pool2_;       // [conv2_maps][cells_h][cells_w], valid where needed
  std::vector<uint8_t> need2_, need1_;
  std::vector<uint8_t> have2_, have1_;  // cells computed in this frame (see begin_frame)
  bool frame_open_ = false, frame_fresh_ = true;
  bool wide_ = simd::wide_kernels();
  const uint8_t* last_data_ = nullptr;
  std::vector<int> grey_lo_, grey_hi_;  // per input row: columns [lo, hi) to convert
  std::vector<Run> runs2_, runs1_;
  std::vector<float> scratch1_, scratch2_;  // one run's conv outputs (2 rows per map)
  int scratch_w_ = 0;
  // Distinct patch corners of this call: stamp_/slot_ per pool2 cell.
  std::vector<uint32_t> stamp_;
  std::vector<int> slot_;
  uint32_t generation_ = 0;
  std::vector<cv::Point> uniq_;  // pool2 cell of each distinct corner
  std::vector<int> patch_slot_, uniq_class_;
  std::vector<float> uniq_conf_;
  std::vector<float> features_;  // one patch's, flattened
  int cells2_computed_ = 0, cells1_computed_ = 0;
  Work work_;
};

// Loads a classifier file (see classify.h) and returns its dense evaluator.
Result<std::unique_ptr<PatchClassifier>> load_dense_patch_classifier(const std::string& path);

// The refinement's verifier (FeedForwardPass::set_verifier) for a main
// classifier with `classes`: the dense CNN of `path`, refused unless its
// classes are the same.
Result<std::unique_ptr<PatchClassifier>> load_verifier(const std::string& path, const std::vector<std::string>& classes);
// verifier.bin beside default_classifier_path(game), or "" when there is none.
std::string default_verifier_path(const std::string& game);

}  // namespace star::vision
