// Rooftop renderer micro benchmarks: the whole render_world, the scene into
// the index canvas alone, and the 2x LUT expand alone; plus step+render of
// real play (the figure the 3000 frames/s target is about).
#include <benchmark/benchmark.h>

#include "games/kit/expand.h"
#include "games/rooftop/render.h"
#include "games/rooftop/render_parts.h"
#include "games/rooftop/rooftop.h"

namespace {
using namespace star;
using namespace star::rooftop;

void BM_RenderWorld(benchmark::State& st, const char* scene) {
  World w;
  build_scene(scene, w);
  RgbImage img(kFrameW, kFrameH);
  for (auto _ : st) {
    render_world(w, img.view());
    benchmark::DoNotOptimize(img.pixels.data());
  }
}
BENCHMARK_CAPTURE(BM_RenderWorld, start, "start");
BENCHMARK_CAPTURE(BM_RenderWorld, hallway, "hallway");
BENCHMARK_CAPTURE(BM_RenderWorld, speed, "speed");
BENCHMARK_CAPTURE(BM_RenderWorld, bomb, "bomb");

void BM_DrawSceneOnly(benchmark::State& st) {
  World w;
  build_scene("hallway", w);
  kit::Bitmap canvas(kViewW, kViewH);
  for (auto _ : st) {
    draw_scene(canvas, w);
    benchmark::DoNotOptimize(canvas.px.data());
  }
}
BENCHMARK(BM_DrawSceneOnly);

void BM_Expand2x(benchmark::State& st) {
  kit::Bitmap canvas(kViewW, kViewH, kSky);
  for (size_t i = 0; i < canvas.px.size(); ++i) canvas.px[i] = static_cast<uint8_t>(i % 6);
  auto lut = kit::make_lut(kShadeRgb, kShades, 2).value();
  RgbImage img(kFrameW, kFrameH);
  for (auto _ : st) {
    (void)kit::expand(canvas, lut, img.view());
    benchmark::DoNotOptimize(img.pixels.data());
  }
}
BENCHMARK(BM_Expand2x);

// Real play: step with a jump rhythm, render every tick, restart when over.
void BM_StepAndRender(benchmark::State& st) {
  Rooftop g;
  g.reset(1);
  RgbImage img(kFrameW, kFrameH);
  int64_t t = 0;
  for (auto _ : st) {
    KeySet k;
    k.set(Key::Jump, t % 50 < 15);
    g.step(k);
    g.render(img.view());
    if (g.over() && g.world().over_t > 1.0) g.reset(static_cast<uint64_t>(++t));
    ++t;
    benchmark::DoNotOptimize(img.pixels.data());
  }
}
BENCHMARK(BM_StepAndRender);
}  // namespace
