// The patch CNN: file errors, a plain reference forward pass, batched = per patch,
// determinism and repeatable training.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/rng.h"
#include "vision/classify.h"

using namespace star;
using namespace star::vision;

namespace {

std::string tmp_path(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / "star_classify_test";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

std::unique_ptr<CnnPatchClassifier> fresh(uint64_t seed = 7) {
  auto r = CnnPatchClassifier::create(PatchNetConfig{}, seed);
  EXPECT_TRUE(r.is_ok()) << r.message();
  return std::move(r.value());
}

cv::Mat random_image(int w, int h, uint64_t seed) {
  cv::Mat m(h, w, CV_8UC3);
  Rng rng(seed);
  // Blocks of greys, like the game, plus a little noise.
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t g = static_cast<uint8_t>(((x / 7 + y / 5) % 6) * 40 + rng.range(0, 9));
      m.at<cv::Vec3b>(y, x) = {g, g, g};
    }
  return m;
}

// Plain reference: the whole net written out as loops over the exported weights.
void reference_forward(const PatchNetConfig& c, const PatchNetWeights& w, const uint8_t* patch, std::vector<double>& probs) {
  const int p = c.patch_size, s1 = c.conv1_size(), q1 = c.pool1_size(), s2 = c.conv2_size(), q2 = c.pool2_size();
  const int k1 = c.conv1_kernel, k2 = c.conv2_kernel, m1 = c.conv1_maps, m2 = c.conv2_maps, pool = c.pool;
  std::vector<double> in(p * p), a1(m1 * q1 * q1), a2(m2 * q2 * q2);
  for (int i = 0; i < p * p; ++i) in[i] = patch[i] / 255.0 - 0.5;
  for (int m = 0; m < m1; ++m)
    for (int y = 0; y < q1; ++y)
      for (int x = 0; x < q1; ++x) {
        double sum = 0;
        for (int py = 0; py < pool; ++py)
          for (int px = 0; px < pool; ++px) {
            int cy = y * pool + py, cx = x * pool + px;
            double v = w.conv1_b[m];
            for (int ky = 0; ky < k1; ++ky)
              for (int kx = 0; kx < k1; ++kx) v += w.conv1_w[(m * k1 + ky) * k1 + kx] * in[(cy + ky) * p + cx + kx];
            sum += std::max(0.0, v);
          }
        a1[(m * q1 + y) * q1 + x] = sum / (pool * pool);
      }
  (void)s1;
  (void)s2;
  for (int m = 0; m < m2; ++m)
    for (int y = 0; y < q2; ++y)
      for (int x = 0; x < q2; ++x) {
        double sum = 0;
        for (int py = 0; py < pool; ++py)
          for (int px = 0; px < pool; ++px) {
            int cy = y * pool + py, cx = x * pool + px;
            double v = w.conv2_b[m];
            for (int i = 0; i < m1; ++i)
              for (int ky = 0; ky < k2; ++ky)
                for (int kx = 0; kx < k2; ++kx)
                  v += w.conv2_w[((m * m1 + i) * k2 + ky) * k2 + kx] * a1[(i * q1 + cy + ky) * q1 + cx + kx];
            sum += std::max(0.0, v);
          }
        a2[(m * q2 + y) * q2 + x] = sum / (pool * pool);
      }
  const int k = static_cast<int>(c.class_names.size()), f = c.features();
  std::vector<double> logit(k);
  double mx = -1e300;
  for (int j = 0; j < k; ++j) {
    logit[j] = w.fc_b[j];
    for (int i = 0; i < f; ++i) logit[j] += w.fc_w[j * f + i] * a2[i];
    mx = std::max(mx, logit[j]);
  }
  double z = 0;
  probs.assign(k, 0);
  for (int j = 0; j < k; ++j) z += probs[j] = std::exp(logit[j] - mx);
  for (auto& v : probs) v /= z;
}

// A tiny synthetic 4-class set: bright square, horizontal bar, vertical bar, noise.
PatchSet synthetic_set(int n, uint64_t seed) {
  PatchSet s;
  Rng rng(seed);
  const int p = 30;
  s.pixels.assign(static_cast<size_t>(n) * p * p, 0);
  for (int i = 0; i < n; ++i) {
    int label = i % 4;
    uint8_t* d = s.pixels.data() + static_cast<size_t>(i) * p * p;
    int ox = rng.range(-3, 3), oy = rng.range(-3, 3);
    for (int y = 0; y < p; ++y)
      for (int x = 0; x < p; ++x) {
        int v = 60 + rng.range(0, 30);
        int cx = x - 15 - ox, cy = y - 15 - oy;
        if (label == 0 && std::abs(cx) < 7 && std::abs(cy) < 7) v = 220;
        if (label == 1 && std::abs(cy) < 3) v = 220;
        if (label == 2 && std::abs(cx) < 3) v = 220;
        if (label == 3) v = rng.range(0, 255);
        d[y * p + x] = static_cast<uint8_t>(v);
      }
    s.labels.push_back(static_cast<uint8_t>(label));
    s.groups.push_back(static_cast<uint32_t>(i / 10));
  }
  return s;
}

}  // namespace

TEST(ClassifyConfig, PaperNetAt30IsRefusedAndOursIsAccepted) {
  PatchNetConfig c;
  EXPECT_TRUE(c.validate().is_ok());
  EXPECT_EQ(c.features(), 300);
  c.conv2_kernel = 5;  // 6c5-2s-12c5-2s: 26 -> 13 -> 9, cannot pool
  Status s = c.validate();
  ASSERT_FALSE(s.is_ok());
  EXPECT_NE(s.message().find("conv2 map size: 9"), std::string::npos) << s.message();
}

TEST(ClassifyFile, MissingFileIsAnError) {
  auto r = load_patch_classifier("/nonexistent/dir/classifier.bin");
  ASSERT_FALSE(r.is_ok());
  EXPECT_NE(r.message().find("/nonexistent/dir/classifier.bin"), std::string::npos) << r.message();
}

TEST(ClassifyFile, CorruptTruncatedAndForeignFilesAreErrors) {
  auto net = fresh();
  const std::string path = tmp_path("good.bin");
  ASSERT_TRUE(net->save(path).is_ok());
  std::string bytes;
  {
    std::ifstream f(path, std::ios::binary);
    bytes.assign((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  }
  auto write = [](const std::string& p, const std::string& b) {
    std::ofstream f(p, std::ios::binary);
    f.write(b.data(), static_cast<std::streamsize>(b.size()));
  };
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x5a;
  write(tmp_path("flipped.bin"), flipped);
  auto r1 = load_patch_classifier(tmp_path("flipped.bin"));
  ASSERT_FALSE(r1.is_ok());
  EXPECT_NE(r1.message().find("corrupt"), std::string::npos) << r1.message();

  write(tmp_path("short.bin"), bytes.substr(0, bytes.size() - 100));
  auto r2 = load_patch_classifier(tmp_path("short.bin"));
  ASSERT_FALSE(r2.is_ok());
  EXPECT_NE(r2.message().find("short.bin"), std::string::npos) << r2.message();

  write(tmp_path("foreign.bin"), "PK\x03\x04 this is not a model at all, just some bytes");
  auto r3 = load_patch_classifier(tmp_path("foreign.bin"));
  ASSERT_FALSE(r3.is_ok());
  EXPECT_NE(r3.message().find("bad magic"), std::string::npos) << r3.message();

  write(tmp_path("empty.bin"), "");
  EXPECT_FALSE(load_patch_classifier(tmp_path("empty.bin")).is_ok());
}

TEST(ClassifyFile, WrongClassCountIsRefused) {
  PatchNetConfig c;
  c.class_names = {"runner", "crate", "other"};
  c.other_class = 2;
  auto net = CnnPatchClassifier::create(c, 1);
  ASSERT_TRUE(net.is_ok());
  const std::string path = tmp_path("three.bin");
  ASSERT_TRUE(net.value()->save(path).is_ok());
  auto r = CnnPatchClassifier::load(path, {"runner", "crate", "bomb", "other"});
  ASSERT_FALSE(r.is_ok());
  EXPECT_NE(r.message().find("3 classes"), std::string::npos) << r.message();
  EXPECT_NE(r.message().find("expected 4"), std::string::npos) << r.message();
  EXPECT_TRUE(CnnPatchClassifier::load(path).is_ok());  // fine when no expectation is given
}

TEST(ClassifyFile, SaveLoadRoundTripKeepsOutputs) {
  auto net = fresh(3);
  const std::string path = tmp_path("round.bin");
  ASSERT_TRUE(net->save(path, "test").is_ok());
  auto back = load_patch_classifier(path);
  ASSERT_TRUE(back.is_ok()) << back.message();
  EXPECT_EQ(back.value()->class_names(), net->class_names());
  EXPECT_EQ(back.value()->other_class(), 3);
  EXPECT_EQ(back.value()->patch_size(), 30);
  cv::Mat img = random_image(200, 100, 5);
  std::vector<cv::Point2f> pts{{20, 20}, {100, 50}, {180, 90}, {0, 0}};
  std::vector<int> c1, c2;
  std::vector<float> p1, p2;
  net->classify(img, pts, c1, p1);
  back.value()->classify(img, pts, c2, p2);
  EXPECT_EQ(c1, c2);
  EXPECT_EQ(p1, p2);
}

TEST(ClassifyForward, BatchedMatchesPlainReferenceAndPerPatch) {
  auto net = fresh(11);
  cv::Mat img = random_image(320, 120, 9);
  Rng rng(4);
  std::vector<cv::Point2f> pts;
  for (int i = 0; i < 300; ++i) pts.push_back({static_cast<float>(rng.uniform(-20, 340)), static_cast<float>(rng.uniform(-20, 140))});
  std::vector<int> cls;
  std::vector<float> conf;
  net->classify(img, pts, cls, conf);
  ASSERT_EQ(cls.size(), pts.size());
  const PatchNetWeights w = net->weights();
  std::vector<uint8_t> patch(900);
  std::vector<double> probs;
  std::vector<int> one_cls;
  std::vector<float> one_conf;
  int compared = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    cut_grey_patch(img, pts[i], 30, patch.data());
    reference_forward(net->config(), w, patch.data(), probs);
    int best = static_cast<int>(std::max_element(probs.begin(), probs.end()) - probs.begin());
    EXPECT_NEAR(conf[i], probs[cls[i]], 1e-5);
    // Argmax may differ only on a near-tie.
    if (best != cls[i]) {
      EXPECT_NEAR(probs[best], probs[cls[i]], 1e-5);
    }
    net->classify(img, {pts[i]}, one_cls, one_conf);
    EXPECT_EQ(one_cls[0], cls[i]);
    EXPECT_NEAR(one_conf[0], conf[i], 1e-6);
    ++compared;
  }
  EXPECT_EQ(compared, 300);
}

TEST(ClassifyForward, CentresAreClampedInsideTheImage) {
  auto net = fresh(2);
  cv::Mat img = random_image(100, 60, 1);
  EXPECT_EQ(patch_origin({-50, -50}, 30, 100, 60), cv::Point(0, 0));
  EXPECT_EQ(patch_origin({500, 500}, 30, 100, 60), cv::Point(70, 30));
  EXPECT_EQ(patch_origin({50, 30}, 30, 100, 60), cv::Point(35, 15));
  std::vector<int> a, b;
  std::vector<float> pa, pb;
  net->classify(img, {{-50, -50}, {500, 500}}, a, pa);
  net->classify(img, {{15, 15}, {85, 45}}, b, pb);
  EXPECT_EQ(a, b);
  EXPECT_EQ(pa, pb);
}

TEST(ClassifyForward, DeterministicAcrossCallsAndInstances) {
  auto n1 = fresh(5), n2 = fresh(5);
  cv::Mat img = random_image(160, 80, 3);
  std::vector<cv::Point2f> pts{{10, 10}, {80, 40}, {150, 70}};
  std::vector<int> a, b, c;
  std::vector<float> pa, pb, pc;
  n1->classify(img, pts, a, pa);
  n1->classify(img, pts, b, pb);
  n2->classify(img, pts, c, pc);
  EXPECT_EQ(a, b);
  EXPECT_EQ(pa, pb);
  EXPECT_EQ(pa, pc);
  EXPECT_NE(fresh(6)->weights().conv1_w, n1->weights().conv1_w);
}

TEST(ClassifyTrain, RepeatableFromTheSeedAndLearnsASimpleTask) {
  PatchSet train = synthetic_set(400, 1), held = synthetic_set(200, 2);
  TrainOptions o;
  o.epochs = 3;
  o.batch_size = 32;
  o.seed = 42;
  auto a = fresh(1), b = fresh(99), c = fresh(1);
  auto ra = a->train(train, held, o);
  auto rb = b->train(train, held, o);
  ASSERT_TRUE(ra.is_ok()) << ra.message();
  ASSERT_TRUE(rb.is_ok()) << rb.message();
  EXPECT_EQ(a->weights().fc_w, b->weights().fc_w);  // the training seed alone decides
  EXPECT_EQ(ra->heldout_accuracy, rb->heldout_accuracy);
  EXPECT_GT(ra->heldout_accuracy, 0.9);
  ASSERT_EQ(ra->heldout_class_accuracy.size(), 4u);
  EXPECT_EQ(ra->heldout_class_count[0], 50);
  o.seed = 43;
  ASSERT_TRUE(c->train(train, held, o).is_ok());
  EXPECT_NE(c->weights().fc_w, a->weights().fc_w);
}

TEST(ClassifyTrain, BadLabelsAreRefused) {
  PatchSet s = synthetic_set(8, 1);
  s.labels[3] = 9;
  auto net = fresh();
  auto r = net->train(s, PatchSet{}, TrainOptions{});
  ASSERT_FALSE(r.is_ok());
  EXPECT_NE(r.message().find("label 9"), std::string::npos);
}
