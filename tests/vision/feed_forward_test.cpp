// The whole pass with a tiny fake classifier (the CNN is tested elsewhere).
#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/rng.h"
#include "vision/feed_forward.h"

namespace star::vision {
namespace {

// "runner" where the patch centre is dark, "other" elsewhere.
class DarkSpotClassifier final : public PatchClassifier {
 public:
  const std::vector<std::string>& class_names() const override { return names_; }
  int other_class() const override { return 1; }
  int patch_size() const override { return 30; }
  void classify(const cv::Mat& image, const std::vector<cv::Point2f>& centres, std::vector<int>& classes,
                std::vector<float>& confidences) override {
    ++calls;
    classes.resize(centres.size());
    confidences.resize(centres.size());
    for (size_t i = 0; i < centres.size(); ++i) {
      const cv::Vec3b v = image.at<cv::Vec3b>(cvRound(centres[i].y), cvRound(centres[i].x));
      classes[i] = v[0] < 60 ? 0 : 1;
      confidences[i] = 0.9f;
    }
  }
  int calls = 0;

 private:
  std::vector<std::string> names_{"runner", "other"};
};

AimBasis test_basis() {
  AimBasis b;
  b.count = 8; b.patch = 7; b.channels = 1; b.downscale = 8;
  Rng rng(2);
  b.filters.resize(8 * 49);
  for (auto& f : b.filters) f = static_cast<float>(rng.normal());
  return b;
}

RgbImage frame_with_object(int ox, int oy) {
  RgbImage img(960, 320);
  cv::Mat m(320, 960, CV_8UC3, img.pixels.data());
  m.setTo(cv::Scalar(170, 170, 170));
  cv::rectangle(m, cv::Rect(0, 220, 960, 100), cv::Scalar(110, 110, 110), cv::FILLED);  // a roof
  cv::rectangle(m, cv::Rect(ox - 15, oy - 20, 30, 40), cv::Scalar(20, 20, 20), cv::FILLED);
  return img;
}

TEST(FeedForward, DetectsTheDarkObjectAndTimesEveryStage) {
  DarkSpotClassifier cls;
  FeedForwardPass pass({}, test_basis(), &cls);
  RgbImage img = frame_with_object(300, 180);
  VisionOutput out;
  const cv::Point2f gaze(1024 / 3.f, 128);
  ASSERT_TRUE(pass.run(img.view(), gaze, cv::Mat(), out));
  EXPECT_EQ(cls.calls, 1 + pass.params().refine_iterations);  // one batch, then one per refinement
  ASSERT_FALSE(out.maxima.empty());
  EXPECT_EQ(out.samples.size(), out.maxima.size() * 50);
  // object centre in prepared pixels: x * 1024/960, y * 256/320
  const float px = 300 * 1024.f / 960, py = 180 * 256.f / 320;
  bool hit = false;
  for (const auto& d : out.detections) hit = hit || (d.class_id == 0 && std::hypot(d.x - px, d.y - py) < 12);
  EXPECT_TRUE(hit);
  for (const auto& d : out.detections) EXPECT_NE(d.class_id, 1);
  // the roof top (y = 220 -> 176 prepared) is a long line
  bool roof = false;
  for (const auto& l : out.lines) roof = roof || (std::abs(l.y1 - 176) < 3 && std::abs(l.y2 - 176) < 3 && l.length() > 300);
  EXPECT_TRUE(roof);
  EXPECT_GT(out.timings.total, 0);
  EXPECT_GE(out.timings.total, out.timings.foveate + out.timings.saliency);
  EXPECT_EQ(out.saliency.size(), cv::Size(128, 32));
}

// Like DarkSpotClassifier, with three classes and a set confidence for its
// dark verdicts (an object, class 1, or the player, 0); or, `blind`, dark
// nowhere (a verifier that sees no object).
class UnsureClassifier final : public PatchClassifier {
 public:
  explicit UnsureClassifier(float conf, int cls = 1, bool blind = false) : conf_(conf), cls_(cls), blind_(blind) {}
  const std::vector<std::string>& class_names() const override { return names_; }
  int other_class() const override { return 2; }
  int patch_size() const override { return 30; }
  void classify(const cv::Mat& image, const std::vector<cv::Point2f>& centres, std::vector<int>& classes,
                std::vector<float>& confidences) override {
    ++calls;
    classes.resize(centres.size());
    confidences.resize(centres.size());
    for (size_t i = 0; i < centres.size(); ++i) {
      const cv::Vec3b v = image.at<cv::Vec3b>(cvRound(centres[i].y), cvRound(centres[i].x));
      classes[i] = !blind_ && v[0] < 60 ? cls_ : 2;  // an object (class 1) or the player (0), else "other"
      confidences[i] = classes[i] == cls_ ? conf_ : 0.3f;  // "other" is unsure too: it stays "other"
    }
  }
  int calls = 0;

 private:
  float conf_;
  int cls_;
  bool blind_;
  std::vector<std::string> names_{"runner", "crate", "other"};
};

int crates_near(const VisionOutput& out, float px, float py) {
  int n = 0;
  for (const auto& d : out.detections) n += d.class_id == 1 && std::hypot(d.x - px, d.y - py) < 12;
  return n;
}

TEST(FeedForward, TheVerifierGivesTheRefinementsVerdictsWithItsOwnVoteFloor) {
  RgbImage img = frame_with_object(300, 180);
  const float px = 300 * 1024.f / 960, py = 180 * 256.f / 320;
  const cv::Point2f gaze(1024 / 3.f, 128);
  VisionOutput out;
  {  // no verifier: the main net refines its own detections
    UnsureClassifier main(0.95f);
    FeedForwardPass pass({}, test_basis(), &main);
    ASSERT_TRUE(pass.run(img.view(), gaze, cv::Mat(), out));
    EXPECT_EQ(crates_near(out, px, py), 1);
    EXPECT_EQ(main.calls, 1 + pass.params().refine_iterations);
  }
  {  // a verifier that sees no crate: the fast net's detection does not survive the second look
    UnsureClassifier main(0.95f), blind(0.95f, 1, true);
    FeedForwardPass pass({}, test_basis(), &main);
    pass.set_verifier(&blind);
    ASSERT_TRUE(pass.run(img.view(), gaze, cv::Mat(), out));
    EXPECT_EQ(crates_near(out, px, py), 0);
    EXPECT_TRUE(out.detections.empty());
    EXPECT_EQ(main.calls, 1);   // the main batch only
    EXPECT_EQ(blind.calls, 1);  // the first refinement dropped everything
  }
  {  // an agreeing verifier keeps it, under refine_min_votes_verified and not refine_min_votes
    UnsureClassifier main(0.95f), agree(0.95f);
    FeedForwardParams p;
    p.refine_min_votes = p.refine_samples + 1;  // would drop every object
    FeedForwardPass pass(p, test_basis(), &main);
    pass.set_verifier(&agree);
    ASSERT_TRUE(pass.run(img.view(), gaze, cv::Mat(), out));
    EXPECT_EQ(crates_near(out, px, py), 1);
    EXPECT_EQ(agree.calls, p.refine_iterations);
    p.refine_min_votes_verified = p.refine_samples + 1;
    FeedForwardPass strict(p, test_basis(), &main);
    strict.set_verifier(&agree);
    ASSERT_TRUE(strict.run(img.view(), gaze, cv::Mat(), out));
    EXPECT_EQ(crates_near(out, px, py), 0);
  }
}

TEST(FeedForward, PrimingSuppressesARegionAndSameSeedSameOutput) {
  RgbImage img = frame_with_object(300, 180);
  cv::Mat prime(32, 128, CV_32F, cv::Scalar(1.f));
  prime(cv::Rect(0, 0, 64, 32)).setTo(0.f);  // ignore the left half
  FeedForwardPass a({}, test_basis(), nullptr), b({}, test_basis(), nullptr);
  VisionOutput oa, ob;
  ASSERT_TRUE(a.run(img.view(), {341, 128}, prime, oa));
  ASSERT_TRUE(b.run(img.view(), {341, 128}, prime, ob));
  ASSERT_FALSE(oa.maxima.empty());
  for (const auto& m : oa.maxima) EXPECT_GE(m.x, 512 - 8);
  ASSERT_EQ(oa.samples.size(), ob.samples.size());
  for (size_t i = 0; i < oa.samples.size(); ++i) EXPECT_EQ(oa.samples[i].x, ob.samples[i].x);
  EXPECT_TRUE(oa.detections.empty());  // no classifier
}

// "runner" for centres in a disc that lies to one side of where it is sampled,
// so that the mean-shift mode sits on the disc's edge until refined.
class DiscClassifier final : public PatchClassifier {
 public:
  DiscClassifier(cv::Point2f c, float r) : c_(c), r_(r) {}
  const std::vector<std::string>& class_names() const override { return names_; }
  int other_class() const override { return 1; }
  int patch_size() const override { return 30; }
  void classify(const cv::Mat&, const std::vector<cv::Point2f>& centres, std::vector<int>& classes,
                std::vector<float>& confidences) override {
    classes.resize(centres.size());
    confidences.assign(centres.size(), 0.9f);
    for (size_t i = 0; i < centres.size(); ++i)
      classes[i] = std::hypot(centres[i].x - c_.x, centres[i].y - c_.y) <= r_ ? 0 : 1;
  }

 private:
  cv::Point2f c_;
  float r_;
  std::vector<std::string> names_{"runner", "other"};
};

// A flat frame: AIM finds nothing worth sampling, so only attended points are.
RgbImage flat_frame() {
  RgbImage img(960, 320);
  cv::Mat(320, 960, CV_8UC3, img.pixels.data()).setTo(cv::Scalar(150, 150, 150));
  return img;
}

TEST(FeedForward, AnAttendedPointIsSampledAndRefinementMovesItsDetectionToTheObjectsCentre) {
  const cv::Point2f object(400, 120);  // prepared px
  DiscClassifier cls(object, 16);
  FeedForwardParams p;
  p.maxima.max_points = 0;  // no AIM maxima at all: what is found comes from the attended point
  VisionOutput out;
  {
    FeedForwardPass pass(p, test_basis(), &cls);
    ASSERT_TRUE(pass.run(flat_frame().view(), {341, 128}, cv::Mat(), out));
    EXPECT_TRUE(out.samples.empty());
    EXPECT_TRUE(out.detections.empty());
  }
  // Attended 10 px right of the object, so most runner votes lie on its right half.
  const std::vector<cv::Point2f> attended{{object.x + 10, object.y}};
  double off_raw = 0, off_refined = 0;
  for (int refine : {0, 2}) {
    p.refine_iterations = refine;
    FeedForwardPass pass(p, test_basis(), &cls);
    ASSERT_TRUE(pass.run(flat_frame().view(), {341, 128}, cv::Mat(), out, attended));
    EXPECT_EQ(out.samples.size(), 50u);
    for (const auto& sp : out.samples) EXPECT_EQ(sp.maximum, -1);
    ASSERT_EQ(out.detections.size(), 1u);
    const double off = std::hypot(out.detections[0].x - object.x, out.detections[0].y - object.y);
    (refine == 0 ? off_raw : off_refined) = off;
  }
  EXPECT_GT(off_raw, 3.0);      // the mode stays on the sampled side
  EXPECT_LT(off_refined, 2.5);  // two refinements: near the centre
  EXPECT_LT(off_refined, off_raw);
  // An attended point outside the frame is ignored.
  FeedForwardPass pass(p, test_basis(), &cls);
  ASSERT_TRUE(pass.run(flat_frame().view(), {341, 128}, cv::Mat(), out, {{-5, 10}, {2000, 10}}));
  EXPECT_TRUE(out.samples.empty());
}

TEST(FeedForward, VerdictsBelowTheConfidenceFloorCountAsOther) {
  RgbImage img = frame_with_object(300, 180);
  const cv::Point2f gaze(1024 / 3.f, 128);
  auto runners = [&](float floor, float conf, int* runner_samples) {
    UnsureClassifier cls(conf);
    FeedForwardParams p;
    p.min_class_confidence = floor;
    FeedForwardPass pass(p, test_basis(), &cls);
    VisionOutput out;
    EXPECT_TRUE(pass.run(img.view(), gaze, cv::Mat(), out));
    *runner_samples = 0;
    for (const auto& s : out.samples) *runner_samples += s.class_id == 1;
    for (const auto& s : out.samples) EXPECT_NE(s.class_id, -1);
    int n = 0;
    for (const auto& d : out.detections) n += d.class_id == 1;
    return n;
  };
  int samples = 0;
  EXPECT_GE(runners(0.f, 0.6f, &samples), 1);   // default: every verdict counts
  EXPECT_GT(samples, 0);
  EXPECT_GE(runners(0.5f, 0.6f, &samples), 1);  // above the floor
  EXPECT_GT(samples, 0);
  EXPECT_EQ(runners(0.7f, 0.6f, &samples), 0);  // below it: "other", in the pass and in the refinement
  EXPECT_EQ(samples, 0);
  // The player's verdicts are exempt (its centre-only labels leave the CNN less sure of it).
  UnsureClassifier player(0.6f, 0);
  FeedForwardParams p;
  p.min_class_confidence = 0.7f;
  FeedForwardPass pass(p, test_basis(), &player);
  VisionOutput out;
  ASSERT_TRUE(pass.run(img.view(), gaze, cv::Mat(), out));
  int n = 0;
  for (const auto& d : out.detections) n += d.class_id == 0;
  EXPECT_GE(n, 1);
}

// Refinement votes below the floor do not count: a floor between the main
// batch's and the refinement's confidences keeps the clusters but drops every
// detection at its second look.
class SecondLookUnsure final : public PatchClassifier {
 public:
  const std::vector<std::string>& class_names() const override { return names_; }
  int other_class() const override { return 2; }
  int patch_size() const override { return 30; }
  void classify(const cv::Mat& image, const std::vector<cv::Point2f>& centres, std::vector<int>& classes,
                std::vector<float>& confidences) override {
    classes.resize(centres.size());
    confidences.resize(centres.size());
    for (size_t i = 0; i < centres.size(); ++i) {
      const cv::Vec3b v = image.at<cv::Vec3b>(cvRound(centres[i].y), cvRound(centres[i].x));
      classes[i] = v[0] < 60 ? 1 : 2;  // an object (class 1), else "other"
      confidences[i] = calls == 0 ? 0.9f : 0.4f;
    }
    ++calls;
  }
  int calls = 0;

 private:
  std::vector<std::string> names_{"runner", "crate", "other"};
};

TEST(FeedForward, TheConfidenceFloorAppliesToTheRefinementsVotes) {
  RgbImage img = frame_with_object(300, 180);
  for (float floor : {0.f, 0.5f}) {
    SecondLookUnsure cls;
    FeedForwardParams p;
    p.min_class_confidence = floor;
    FeedForwardPass pass(p, test_basis(), &cls);
    VisionOutput out;
    ASSERT_TRUE(pass.run(img.view(), {1024 / 3.f, 128}, cv::Mat(), out));
    int runner_samples = 0;
    for (const auto& s : out.samples) runner_samples += s.class_id == 1;
    EXPECT_GT(runner_samples, 0) << floor;  // the main batch is sure
    if (floor == 0.f) EXPECT_FALSE(out.detections.empty());
    else EXPECT_TRUE(out.detections.empty());
  }
}

// With no stage reading it, the pass does not foveate; foveated() then gives
// exactly what the foveator gives at the pass's gaze.
TEST(FeedForward, TheFoveatedFrameIsMadeWhenAsked) {
  DarkSpotClassifier cls;
  FeedForwardPass pass({}, test_basis(), &cls);
  ASSERT_FALSE(pass.reads_foveated());
  RgbImage img = frame_with_object(500, 150);
  VisionOutput out;
  const cv::Point2f gaze(600, 100);
  ASSERT_TRUE(pass.run(img.view(), gaze, cv::Mat(), out));
  Foveator f;
  cv::Mat want;
  f.foveate(pass.prepared(), gaze, want);
  const cv::Mat& got = pass.foveated();
  ASSERT_EQ(got.size(), want.size());
  EXPECT_EQ(cv::countNonZero(got.reshape(1) != want.reshape(1)), 0);
  FeedForwardParams p;
  p.classify_foveated = true;
  FeedForwardPass reading(p, test_basis(), &cls);
  EXPECT_TRUE(reading.reads_foveated());
  ASSERT_TRUE(reading.run(img.view(), gaze, cv::Mat(), out));
  EXPECT_EQ(cv::countNonZero(reading.foveated().reshape(1) != want.reshape(1)), 0);
}

}  // namespace
}  // namespace star::vision
