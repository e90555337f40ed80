// StarRt with a fake classifier (the real CNN is tested in tests/vision): load
// errors, deterministic steps over drawn rooftop-like frames, and the
// blackboard the VH fills. The frames are drawn here with OpenCV because the
// agent's tests, like the agent, do not link the games.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "agent/star_rt.h"
#include "core/paths.h"

namespace star::agent {
namespace {

namespace fs = std::filesystem;

// runner where the patch centre is very dark, crate where it is dark, else other.
class ShadeClassifier final : public vision::PatchClassifier {
 public:
  const std::vector<std::string>& class_names() const override { return names_; }
  int other_class() const override { return 3; }
  int patch_size() const override { return 30; }
  void classify(const cv::Mat& image, const std::vector<cv::Point2f>& centres, std::vector<int>& classes,
                std::vector<float>& confidences) override {
    ++calls;
    classes.resize(centres.size());
    confidences.resize(centres.size());
    for (size_t i = 0; i < centres.size(); ++i) {
      const int x = std::clamp(cvRound(centres[i].x), 0, image.cols - 1);
      const int y = std::clamp(cvRound(centres[i].y), 0, image.rows - 1);
      const int v = image.at<cv::Vec3b>(y, x)[0];
      classes[i] = v < 50 ? 0 : (v < 90 ? 1 : 3);
      confidences[i] = 0.9f;
    }
  }
  int calls = 0;

 private:
  std::vector<std::string> names_{"runner", "crate", "bomb", "other"};
};

// A 960x320 frame: sky, two roofs scrolling left by 6 px a frame with a gap,
// a crate on the first roof and the runner standing at x = 120 (the left fifth,
// where the program looks for it).
RgbImage draw_frame(int k) {
  RgbImage img(960, 320);
  cv::Mat m(320, 960, CV_8UC3, img.pixels.data());
  m.setTo(cv::Scalar(200, 200, 200));
  const int shift = 6 * k;
  cv::rectangle(m, cv::Rect(-100 - shift, 220, 1000, 100), cv::Scalar(120, 120, 120), cv::FILLED);
  cv::rectangle(m, cv::Rect(1020 - shift, 200, 900, 120), cv::Scalar(120, 120, 120), cv::FILLED);
  cv::rectangle(m, cv::Rect(600 - shift, 190, 30, 30), cv::Scalar(70, 70, 70), cv::FILLED);
  cv::rectangle(m, cv::Rect(105, 180, 30, 40), cv::Scalar(20, 20, 20), cv::FILLED);
  return img;
}

StarRtConfig fake_config() {
  StarRtConfig c;
  c.game = "rooftop";
  c.classifier = std::make_shared<ShadeClassifier>();
  return c;
}

std::string temp_dir(const std::string& name) {
  const std::string d = std::string(STAR_BINARY_DIR) + "/test_agent_tmp/" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(StarRt, RefusesToStartWithoutAClassifierFile) {
  StarRtConfig c;
  c.classifier_path = temp_dir("nocls") + "/classifier.bin";
  auto r = make_star_rt(c);
  ASSERT_FALSE(r);
  EXPECT_NE(r.status().message().find("missing classifier"), std::string::npos) << r.status().message();
  EXPECT_NE(r.status().message().find(c.classifier_path), std::string::npos) << r.status().message();
}

TEST(StarRt, AVerifierMustLoadAndShareTheClassifiersClasses) {
  StarRtConfig c;
  if (!fs::exists(default_data_dir() + "/models/rooftop/classifier.bin")) GTEST_SKIP() << "no shipped rooftop models";
  c.verifier_path = temp_dir("verifier") + "/none.bin";
  auto r = make_star_rt(c);
  ASSERT_FALSE(r);
  EXPECT_NE(r.status().message().find("missing verifier " + c.verifier_path), std::string::npos) << r.status().message();
  c.verifier_path = default_data_dir() + "/models/unicorn/classifier.bin";  // unicorn, star, fairy, other
  r = make_star_rt(c);
  ASSERT_FALSE(r);
  EXPECT_NE(r.status().message().find("verifier classes differ"), std::string::npos) << r.status().message();
  c.verifier_path = "none";
  r = make_star_rt(c);
  ASSERT_TRUE(r) << r.status().message();
  EXPECT_EQ(r.value()->config().verifier_path, "none");
  // A classifier object handed in refines alone (the shipped verifier pairs with the shipped net).
  auto f = make_star_rt(fake_config());
  ASSERT_TRUE(f) << f.status().message();
  EXPECT_TRUE(f.value()->config().verifier_path.empty());
}

TEST(StarRt, MissingOrCorruptBasisIsAnError) {
  StarRtConfig c = fake_config();
  const std::string d = temp_dir("basis");
  c.basis_path = d + "/none.bin";
  auto r = make_star_rt(c);
  ASSERT_FALSE(r);
  EXPECT_NE(r.status().message().find("missing AIM basis " + c.basis_path), std::string::npos) << r.status().message();
  c.basis_path = d + "/bad.bin";
  std::ofstream(c.basis_path) << "not a basis";
  r = make_star_rt(c);
  ASSERT_FALSE(r);
  EXPECT_NE(r.status().message().find(c.basis_path), std::string::npos) << r.status().message();
}

TEST(StarRt, BadProgramIsRefusedWithPathAndLine) {
  std::ifstream in(default_data_dir() + "/programs/rooftop.yaml");
  ASSERT_TRUE(in);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const auto at = text.find("roof_end_in_fovea:");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 18, "roof_edn_in_fovea:");
  const std::string d = temp_dir("programs");
  std::ofstream(d + "/rooftop.yaml") << text;
  StarRtConfig c = fake_config();
  c.programs_dir = d;
  auto r = make_star_rt(c);
  ASSERT_FALSE(r);
  EXPECT_NE(r.status().message().find(d + "/rooftop.yaml:"), std::string::npos) << r.status().message();
  EXPECT_NE(r.status().message().find("roof_edn_in_fovea"), std::string::npos) << r.status().message();
  // and no program for the task at all
  c.task = "no_such_task";
  r = make_star_rt(c);
  EXPECT_FALSE(r);
}

struct StepRecord {
  std::vector<std::tuple<int, bool, double>> events;
  float gaze_x, gaze_y;
  std::string path;
  std::vector<std::tuple<int, float, float>> detections;
  size_t lines;
  bool ok;
  bool operator==(const StepRecord&) const = default;
};

std::vector<StepRecord> play(StarRt& a, int frames) {
  std::vector<StepRecord> out;
  for (int k = 0; k < frames; ++k) {
    RgbImage img = draw_frame(k);
    Frame f{img.view(), k / 60.0, k};
    AgentDecision d = a.step(f);
    StepRecord r;
    for (int i = 0; i < d.n_events; ++i)
      r.events.emplace_back(static_cast<int>(d.events[i].key), d.events[i].down, d.events[i].delay_s);
    r.gaze_x = a.last_frame_decision().gaze_x;
    r.gaze_y = a.last_frame_decision().gaze_y;
    r.path = a.vte_path();
    for (const auto& det : a.vision_output().detections) r.detections.emplace_back(det.class_id, det.x, det.y);
    r.lines = a.vision_output().lines.size();
    r.ok = a.last_status().is_ok();
    out.push_back(std::move(r));
  }
  return out;
}

TEST(StarRt, StepsAreDeterministicAndResetStartsOver) {
  auto a = make_star_rt(fake_config());
  ASSERT_TRUE(a) << a.status().message();
  auto b = make_star_rt(fake_config());
  ASSERT_TRUE(b) << b.status().message();
  const auto ra = play(**a, 40);
  const auto rb = play(**b, 40);
  ASSERT_EQ(ra.size(), rb.size());
  for (size_t i = 0; i < ra.size(); ++i) EXPECT_TRUE(ra[i] == rb[i]) << "frame " << i;
  (*a)->reset();
  const auto again = play(**a, 40);
  for (size_t i = 0; i < ra.size(); ++i) EXPECT_TRUE(ra[i] == again[i]) << "frame " << i << " after reset";
  for (const auto& r : ra) EXPECT_TRUE(r.ok);
  EXPECT_FALSE(ra.back().path.empty());
}

TEST(StarRt, TheBlackboardHoldsThePassInPreparedPixels) {
  auto made = make_star_rt(fake_config());
  ASSERT_TRUE(made) << made.status().message();
  StarRt& a = **made;
  for (int k = 0; k < 5; ++k) {
    RgbImage img = draw_frame(k);
    Frame f{img.view(), k / 60.0, k};
    a.step(f);
    ASSERT_TRUE(a.last_status()) << a.last_status().message();
  }
  const auto& mem = a.executive_memory();
  const auto& bb = mem.blackboard;
  EXPECT_EQ(bb.frame_index, 4);
  EXPECT_EQ(bb.width, 1024);
  EXPECT_EQ(bb.height, 256);
  EXPECT_EQ(bb.lines.size(), a.vision_output().lines.size());
  EXPECT_EQ(bb.detections.size(), a.vision_output().detections.size());
  EXPECT_EQ(mem.twm.size(), 5);
  // The first roof's top (frame y 220) is at prepared y 176, and the runner
  // (frame centre 120, 200) at (128, 160).
  bool roof = false;
  for (const auto& l : bb.lines) roof = roof || (std::abs(l.y1 - 176) < 3 && l.length() > 300);
  EXPECT_TRUE(roof);
  bool runner = false;
  for (const auto& d : bb.detections) runner = runner || (d.class_id == 0 && std::hypot(d.x - 128.0f, d.y - 160) < 15);
  EXPECT_TRUE(runner);
  EXPECT_TRUE(mem.notepad.scene.runner_known);
  // The priming of the last frame is active: the runner's third outweighs the rest.
  EXPECT_TRUE(mem.priming.active());
  const auto& t = a.step_timings();
  EXPECT_GT(t.total, 0);
  EXPECT_GE(t.executive, 0);
  EXPECT_GE(t.total + 1e-9, t.prep + t.foveate + t.lines + t.saliency + t.maxima + t.classify + t.cluster);
  EXPECT_GT(t.patches, 0);
  EXPECT_LE(t.patches_classified, t.patches);
  const Json j = a.last_timings();
  for (const char* k : {"prep", "foveate", "lines", "saliency", "maxima", "classify", "cluster", "executive", "total"})
    EXPECT_TRUE(j.contains(k)) << k;
}

TEST(StarRt, JumpModelIsRescaledToPreparedPixels) {
  executive::JumpModel m;
  m.gravity_px_s2 = 2400;
  m.rise_px_s = 580;
  m.early_rise_px_s = 370;
  m.early_s = 4.0 / 60;
  m.release_px_s = 560;
  m.early_release_px_s = 350;
  m.max_fall_px_s = 600;
  m.limit_s_per_px_s = 0.0003;
  m.height_vs_speed[1] = 0.2;
  const double sx = 1024.0 / 960, sy = 256.0 / 320;
  const auto r = rescale_jump_model(m, sx, sy);
  EXPECT_DOUBLE_EQ(r.gravity_px_s2, 2400 * sy);
  EXPECT_DOUBLE_EQ(r.rise_px_s, 580 * sy);
  // The same physical speed is sx times more prepared px/s: the hold limit is unchanged.
  EXPECT_NEAR(r.limit_s_per_px_s * (500 * sx), m.limit_s_per_px_s * 500, 1e-12);
  EXPECT_NEAR(r.height_vs_speed[1] * (500 * sx), m.height_vs_speed[1] * 500 * sy, 1e-9);
  // A height in the model's frame is sy times the height in the prepared frame,
  // at every time and hold: during the hold, the parabola and the terminal fall
  // (a speed left unscaled once made short presses look 25% higher than they were).
  for (double hold : {1.0 / 60, 0.05, 0.1, 0.2, 0.35})
    for (double t = 0; t <= 1.2; t += 0.05) EXPECT_NEAR(r.height(t, hold), m.height(t, hold) * sy, 1e-6) << t << " " << hold;
  EXPECT_NEAR(r.apex(0.05), m.apex(0.05) * sy, 1e-6);
}

}  // namespace
}  // namespace star::agent
