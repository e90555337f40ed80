// Google Benchmark of each feed-forward stage on frames of real rooftop play
// (the same frames `star-rt bench vision` uses), one thread.
#include <benchmark/benchmark.h>

#include <vector>

#include "games/game.h"
#include "tools/train_basis.h"
#include "vision/dense_cnn.h"
#include "vision/feed_forward.h"

namespace {
using namespace star;

struct Scene {
  std::vector<cv::Mat> prepared;
  std::vector<cv::Mat> foveated;
  std::vector<std::vector<cv::Point2f>> centres;  // the pass's patch centres per frame
  vision::AimBasis basis;
  bool ok = false;
};

const Scene& scene() {
  static Scene s = [] {
    Scene sc;
    auto g = make_game("rooftop");
    auto b = vision::load_aim_basis(vision::default_basis_path("rooftop"));
    if (!g || !b) return sc;
    sc.basis = b.value();
    vision::FramePrep prep;
    vision::Foveator fov;
    (void)tools::play_frames(**g, 1000, 60, tools::PlayRhythm{}, [&](const ImageView& f, uint64_t, int64_t) {
      cv::Mat p, q;
      (void)prep.prepare(f, p);
      fov.foveate(p, {1024.f / 3, 128}, q);
      sc.prepared.push_back(p);
      sc.foveated.push_back(q.clone());
    });
    sc.ok = !sc.prepared.empty();
    vision::FeedForwardPass pass({}, sc.basis, nullptr);  // no CNN: stops after sampling
    vision::VisionOutput out;
    for (const auto& p : sc.prepared) {
      pass.run_prepared(p, {1024.f / 3, 128}, cv::Mat(), out);
      std::vector<cv::Point2f> c;
      for (const auto& s : out.samples) c.emplace_back(s.x, s.y);
      sc.centres.push_back(std::move(c));
    }
    return sc;
  }();
  return s;
}

#define NEED_SCENE()                                                       \
  const Scene& sc = scene();                                               \
  if (!sc.ok) { state.SkipWithError("no rooftop game or aim_basis.bin"); return; }

void BM_Foveate(benchmark::State& state) {
  NEED_SCENE();
  vision::Foveator f;
  cv::Mat out;
  size_t i = 0;
  for (auto _ : state) f.foveate(sc.prepared[i++ % sc.prepared.size()], {341, 128}, out);
}
BENCHMARK(BM_Foveate)->Unit(benchmark::kMicrosecond);

void BM_Edges(benchmark::State& state) {
  NEED_SCENE();
  vision::EdgeDetector e;
  cv::Mat mask;
  size_t i = 0;
  for (auto _ : state) e.detect(sc.foveated[i++ % sc.foveated.size()], mask);
}
BENCHMARK(BM_Edges)->Unit(benchmark::kMicrosecond);

void BM_Lines(benchmark::State& state) {
  NEED_SCENE();
  vision::EdgeDetector e;
  std::vector<cv::Mat> masks(sc.foveated.size());
  for (size_t k = 0; k < masks.size(); ++k) e.detect(sc.foveated[k], masks[k]);
  vision::LineFinder lf;
  std::vector<vision::LineSegment> out;
  size_t i = 0;
  for (auto _ : state) lf.find(masks[i++ % masks.size()], out);
}
BENCHMARK(BM_Lines)->Unit(benchmark::kMicrosecond);

// The same masks through OpenCV's probabilistic Hough transform (the other LineMethod).
void BM_LinesHough(benchmark::State& state) {
  NEED_SCENE();
  vision::EdgeDetector e;
  std::vector<cv::Mat> masks(sc.prepared.size());
  for (size_t k = 0; k < masks.size(); ++k) e.detect(sc.prepared[k], masks[k]);
  vision::LineParams p;
  p.method = vision::LineMethod::Hough;
  vision::LineFinder lf(p);
  std::vector<vision::LineSegment> out;
  size_t i = 0;
  for (auto _ : state) lf.find(masks[i++ % masks.size()], out);
}
BENCHMARK(BM_LinesHough)->Unit(benchmark::kMicrosecond);

void BM_Aim(benchmark::State& state) {
  NEED_SCENE();
  vision::AimSaliency aim(sc.basis);
  cv::Mat info;
  size_t i = 0;
  for (auto _ : state) aim.compute(sc.prepared[i++ % sc.prepared.size()], info);
}
BENCHMARK(BM_Aim)->Unit(benchmark::kMicrosecond);

// The dense CNN on the pass's own patch centres (~50 per maximum).
void BM_DenseCnn(benchmark::State& state) {
  NEED_SCENE();
  auto cls = vision::load_dense_patch_classifier(vision::default_classifier_path("rooftop"));
  if (!cls) { state.SkipWithError("no rooftop classifier.bin"); return; }
  auto* dense = dynamic_cast<vision::DensePatchClassifier*>(cls->get());
  std::vector<int> classes;
  std::vector<float> conf;
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i++ % sc.prepared.size();
    dense->classify(sc.prepared[k], sc.centres[k], classes, conf);
  }
}
BENCHMARK(BM_DenseCnn)->Unit(benchmark::kMicrosecond);

void BM_Maxima(benchmark::State& state) {
  NEED_SCENE();
  vision::AimSaliency aim(sc.basis);
  std::vector<cv::Mat> maps(sc.foveated.size());
  for (size_t k = 0; k < maps.size(); ++k) aim.compute(sc.foveated[k], maps[k]);
  vision::MaximaFinder mf;
  std::vector<vision::SalientPoint> out;
  size_t i = 0;
  for (auto _ : state) mf.find(maps[i++ % maps.size()], aim.cell_w(), aim.cell_h(), out);
}
BENCHMARK(BM_Maxima)->Unit(benchmark::kMicrosecond);

void BM_MeanShift(benchmark::State& state) {
  // 10 maxima x 50 normal samples (sigma 10 px), one class
  Rng rng(3);
  std::vector<float> xy;
  for (int m = 0; m < 10; ++m)
    for (int k = 0; k < 50; ++k) {
      xy.push_back(static_cast<float>(100 * m + 10 * rng.normal()));
      xy.push_back(static_cast<float>(128 + 10 * rng.normal()));
    }
  vision::MeanShift ms;
  std::vector<vision::Mode> modes;
  for (auto _ : state) ms.fit(xy.data(), static_cast<int>(xy.size() / 2), modes);
}
BENCHMARK(BM_MeanShift)->Unit(benchmark::kMicrosecond);

void BM_PassWithoutClassifier(benchmark::State& state) {
  NEED_SCENE();
  vision::FeedForwardPass pass({}, sc.basis, nullptr);
  vision::VisionOutput out;
  size_t i = 0;
  for (auto _ : state) pass.run_prepared(sc.prepared[i++ % sc.prepared.size()], {341, 128}, cv::Mat(), out);
}
BENCHMARK(BM_PassWithoutClassifier)->Unit(benchmark::kMicrosecond);

}  // namespace
