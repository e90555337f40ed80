// The visual hierarchy's feed-forward pass for one frame (the paper's
// "FEED-FORWARD PASS"): prepared frame + gaze -> foveate -> Sobel edges and
// Hough lines -> AIM self-information (times an optional priming map) ->
// salient maxima -> 50 patch centres drawn around each -> the patch CNN in one
// batch -> mean-shift per class -> VisionOutput, with per-stage timings.
#pragma once
#include <vector>
#include <memory>

#include <opencv2/core.hpp>

#include "core/image.h"
#include "core/rng.h"
#include "core/status.h"
#include "vision/aim_basis.h"
#include "vision/classify.h"
#include "vision/cluster.h"
#include "vision/curves.h"
#include "vision/edges.h"
#include "vision/foveate.h"
#include "vision/frame_prep.h"
#include "vision/line_surface.h"
#include "vision/lines.h"
#include "vision/maxima.h"
#include "vision/saliency.h"
#include "vision/types.h"

namespace star::vision {

struct FeedForwardParams {
  FramePrepParams prep;
  FoveationParams foveation;
  EdgeParams edges;
  LineParams lines;
  // No final blur of the AIM map: at the 1/8 scale one cell is already 8 px,
  // and AIM.m's sigma-8 px blur merged the runner (51x38 px) with the roof edge
  // under it, so that in 42% of frames no maximum lay within 15 px of the
  // runner's centre (measured on 600 frames of seeds 5000-5002; 20% without it).
  SaliencyParams saliency = [] {
    SaliencyParams p;
    p.blur_sigma_px = 0;
    return p;
  }();
  MaximaParams maxima;
  int samples_per_maximum = 50;
  float sample_sigma_px = 10;  // spread of the patch centres around a maximum
  // Attended points (top-down: the tWM's tracked objects at their predicted
  // places, given by the caller) get a cloud of this many patch centres each,
  // like a maximum, whether or not AIM finds them salient.
  int samples_per_attended = 50;
  ClusterParams cluster;
  // Recurrent localisation (the Selective Tuning idea of a top-down pass that
  // sharpens where an attended item is): each detection draws a fresh cloud of
  // refine_samples centres around its centroid and moves to the mean of those
  // that the CNN gives its class, refine_iterations times. A cloud around a
  // maximum on the runner's edge leaves the mean-shift mode near that edge
  // (10-17 px from the centre, more than the paper's 1/4 of the height);
  // two refinements bring it to the object's centre.
  int refine_iterations = 2;
  int refine_samples = 50;
  // A detection whose fresh cloud has fewer points of its class is dropped:
  // objects below refine_min_votes, the player (class 0) below
  // refine_min_votes_player. The player is labelled only near its centre
  // (run/collect.h), so a true runner gets fewer votes than a true crate.
  // Rooftop, 600 frames of seeds 5000-5002: objects at 8 -> 16 votes cut the
  // false crates from 1.13 to 0.37 a frame and the false bombs from 0.62 to
  // 0.16, with the same crates found (92.8%); the runner at 16 would fall
  // from 97% to 93%.
  int refine_min_votes = 16;
  int refine_min_votes_player = 8;
  // The objects' floor when a verifier CNN (FeedForwardPass::set_verifier)
  // gives the refinement's verdicts. Rooftop, 1200 frames of seed 5002, fast
  // net + verifier (12/24 maps, trained with hard negatives): objects at 16 ->
  // 10 -> 8 votes found 94.8 -> 96.8 -> 97.5% of crates at 0.02 -> 0.15 -> 0.25
  // false objects a frame (the earlier fast net alone at 16: 90.4% and 0.23).
  int refine_min_votes_verified = 8;
  int min_votes_for(int class_id, bool verified = false) const {
    return class_id == 0 ? refine_min_votes_player : verified ? refine_min_votes_verified : refine_min_votes;
  }
  // A sample of an object class (neither "other" nor the player, class 0, whose
  // centre-only labels leave the CNN less sure of it) whose CNN confidence
  // (softmax probability) is below this counts as "other", in the main pass
  // and in the refinement's votes. 0 = every verdict counts as given.
  // Rooftop, 600 frames of seeds 5000-5002: 0 -> 0.7 cut the false crates from
  // 0.38 to 0.17 a frame and the false bombs from 0.17 to 0.07, and found
  // more crates (88.0 -> 89.8%).
  float min_class_confidence = 0.7f;
  uint64_t seed = 1;           // patch-centre sampling
  // The CNN reads the foveated frame (the paper) or the prepared one. Off: with
  // the PTB rule an object 300 px from the gaze is at mipmap level 3, and a net
  // trained on such patches reached only 73% held-out accuracy (runner 49%),
  // far from the paper's 98%. Lines and the fixation controller still see the
  // foveated frame.
  bool classify_foveated = false;
  // AIM on the prepared frame rather than the foveated one. At AIM's 1/8
  // scale the mipmap blur of the periphery (levels <= 3) is mostly averaged
  // away, and what is left is the sharp fovea, which AIM then finds "odd" and
  // makes the most salient region of every frame wherever the gaze is.
  bool saliency_on_prepared = true;
  // Edges and lines on the prepared frame rather than the foveated one. The
  // roof under the runner sits at the left edge of the frame, 300-900 px from
  // a gaze that looks ahead: at mipmap level 3-4 its top edge is a ramp whose
  // Sobel response stays under the edge threshold, so the current platform
  // went unseen in most frames (measured with `star-rt play`: the STAR-RT
  // program found its platform in 14% of frames with lines on the foveated
  // frame). The fovea still decides what the CNN and the FC attend to.
  bool lines_on_prepared = true;
  // Lines cut where what lies at and under them passes from figure to ground
  // (line_surface.h), on the prepared frame. Off unless a game turns it on.
  SurfaceParams surface;
  // Platform tops by curve tracing (curves.h) as well as Hough lines: for games
  // whose platforms are curved (unicorn), where straight runs of >= 100 px
  // covered 63% of the tops and traced curves 97%. Timed with the lines.
  bool trace_curves = false;
  CurveParams curves;
  bool thread_cpu_time = false;  // timings on this thread's CPU clock (benchmarks on a shared machine)
};

class FeedForwardPass {
 public:
  // `classifier` may be null: the pass then stops after sampling (no classes,
  // no detections), which is how the other stages are timed without a CNN.
  FeedForwardPass(FeedForwardParams params, AimBasis basis, PatchClassifier* classifier);
  const FeedForwardParams& params() const { return params_; }
  // Back to the state after construction (the patch-centre sampler is reseeded).
  void reset() { rng_ = Rng(params_.seed); }

  // Runs LOAD NEW FRAME and the pass on a grabbed frame. `gaze` is in
  // prepared-frame pixels. `priming`, if not empty, is a CV_32F weight map
  // multiplied into the saliency map (any size; resized to the AIM grid).
  // `attended`: points (prepared px) sampled like maxima (see samples_per_attended).
  Status run(const ImageView& frame, cv::Point2f gaze, const cv::Mat& priming, VisionOutput& out,
             const std::vector<cv::Point2f>& attended = {});
  // The same on an already prepared CV_8UC3 frame (prep time is then 0).
  void run_prepared(const cv::Mat& prepared, cv::Point2f gaze, const cv::Mat& priming, VisionOutput& out,
                    const std::vector<cv::Point2f>& attended = {});

  // A second, stronger CNN for the refinement's look at each detection (its
  // fresh clouds), while the main batch keeps the fast one: most of a frame's
  // ~5,000 patches are read by the fast net, the ~1,000 of the refinement by
  // the verifier. Null: the main classifier refines. It must have the same
  // classes; the caller owns it.
  void set_verifier(PatchClassifier* verifier) { verifier_ = verifier; }
  const PatchClassifier* verifier() const { return verifier_; }
  const cv::Mat& prepared() const { return prepared_; }
  // The last pass's frame foveated at its gaze. When no stage reads it
  // (classify_foveated off, saliency and lines on the prepared frame: the
  // default) the pass does not foveate, and the first call here does it (the
  // debugger, data collection); valid while the pass's input frame is unchanged.
  const cv::Mat& foveated() const;
  // Whether some stage of the pass reads the foveated frame.
  bool reads_foveated() const {
    return params_.classify_foveated || !params_.saliency_on_prepared || !params_.lines_on_prepared;
  }
  const cv::Mat& edge_mask() const { return edges_mask_; }
  const FramePrep& frame_prep() const { return prep_; }

 private:
  FeedForwardParams params_;
  FramePrep prep_;
  mutable Foveator foveator_;
  EdgeDetector edges_;
  LineFinder lines_;
  SurfaceSplitter surface_;
  AimSaliency saliency_;
  MaximaFinder maxima_;
  ObjectClusterer clusterer_;
  CurveTracer curve_tracer_;
  PatchClassifier* classifier_;
  PatchClassifier* verifier_ = nullptr;
  Rng rng_;
  cv::Mat prepared_, edges_mask_, priming_small_;
  mutable cv::Mat foveated_;
  cv::Mat fovea_source_;          // the last pass's input (a header, no copy)
  cv::Point2f fovea_gaze_{0, 0};
  mutable bool foveated_stale_ = true;
  int other_or(int cls, float conf) const;
  void refine(const cv::Mat& image, VisionOutput& out);
  std::vector<cv::Point2f> centres_, refine_centres_;
  std::vector<int> classes_;
  std::vector<float> confidences_;
};

}  // namespace star::vision
