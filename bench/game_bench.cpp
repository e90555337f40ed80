// Google Benchmark: the rooftop simulation step, its ground truth, and one
// step + render frame, each on a level the oracle keeps alive (busy scenes,
// high speed). Shares the scene setup with `star-rt bench game`.
#include <benchmark/benchmark.h>

#include "core/image.h"
#include "games/ground_truth.h"
#include "games/rooftop/rooftop.h"
#include "run/oracle.h"

namespace {

// Plays `ticks` oracle ticks from seed 1 so the benchmark starts mid-run.
void warm_up(star::rooftop::Rooftop& g, star::run::RooftopOracle& o, int ticks) {
  g.reset(1);
  o.reset();
  star::GroundTruth t;
  for (int i = 0; i < ticks && !g.over(); ++i) {
    g.truth(t);
    g.step(o.act(t, i / 60.0));
  }
}

void BM_RooftopStep(benchmark::State& state) {
  star::rooftop::Rooftop g;
  star::run::RooftopOracle o;
  warm_up(g, o, 3000);
  auto saved = g.save();
  int64_t n = 0;
  for (auto _ : state) {
    g.step(star::KeySet{});
    if (++n % 600 == 0 || g.over()) {
      state.PauseTiming();
      (void)g.restore(saved);
      state.ResumeTiming();
    }
  }
}
BENCHMARK(BM_RooftopStep);

void BM_RooftopTruth(benchmark::State& state) {
  star::rooftop::Rooftop g;
  star::run::RooftopOracle o;
  warm_up(g, o, 3000);
  star::GroundTruth t;
  for (auto _ : state) {
    g.truth(t);
    benchmark::DoNotOptimize(t.objects.data());
  }
}
BENCHMARK(BM_RooftopTruth);

void BM_RooftopStepRender(benchmark::State& state) {
  star::rooftop::Rooftop g;
  star::run::RooftopOracle o;
  warm_up(g, o, 3000);
  auto saved = g.save();
  star::RgbImage frame(g.frame_width(), g.frame_height());
  int64_t n = 0;
  for (auto _ : state) {
    g.step(star::KeySet{});
    g.render(frame.view());
    benchmark::DoNotOptimize(frame.pixels.data());
    if (++n % 600 == 0 || g.over()) {
      state.PauseTiming();
      (void)g.restore(saved);
      state.ResumeTiming();
    }
  }
}
BENCHMARK(BM_RooftopStepRender);

void BM_OracleAct(benchmark::State& state) {
  star::rooftop::Rooftop g;
  star::run::RooftopOracle o;
  warm_up(g, o, 3000);
  star::GroundTruth t;
  g.truth(t);
  double time = 50;
  for (auto _ : state) {
    benchmark::DoNotOptimize(o.act(t, time));
    time += 1.0 / 60;
  }
}
BENCHMARK(BM_OracleAct);

}  // namespace
