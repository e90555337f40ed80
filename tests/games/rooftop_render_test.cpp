// The rooftop renderer on hand-built scenes: palette, purity, shake, flash,
// the game-over overlay, the runner's frames and a golden frame hash.
#include <gtest/gtest.h>

#include <cstring>
#include <set>
#include <string>

#include "core/hash.h"
#include "games/rooftop/art.h"
#include "games/rooftop/render.h"
#include "games/rooftop/rooftop.h"

namespace star::rooftop {
namespace {

const char* kScenes[] = {"start", "hallway", "bomb", "speed", "crane", "collapse", "gameover"};

World scene(const char* name) {
  World w;
  EXPECT_TRUE(build_scene(name, w)) << name;
  return w;
}

RgbImage render(const World& w) {
  RgbImage img(kFrameW, kFrameH);
  render_world(w, img.view());
  return img;
}

uint32_t rgb_at(const RgbImage& img, int x, int y) {
  const uint8_t* p = img.pixels.data() + (static_cast<size_t>(y) * img.width + x) * 3;
  return (uint32_t{p[0]} << 16) | (uint32_t{p[1]} << 8) | p[2];
}

uint32_t shade_rgb(Shade s) { return (uint32_t{kShadeRgb[s][0]} << 16) | (uint32_t{kShadeRgb[s][1]} << 8) | kShadeRgb[s][2]; }

TEST(RooftopRender, OnlyTheSixGreysAppearAndNoFrameIsFlat) {
  std::set<uint32_t> palette;
  for (int i = 0; i < kShades; ++i) palette.insert(shade_rgb(static_cast<Shade>(i)));
  for (const char* name : kScenes) {
    RgbImage img = render(scene(name));
    std::set<uint32_t> seen;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) seen.insert(rgb_at(img, x, y));
    for (uint32_t c : seen) EXPECT_TRUE(palette.count(c)) << name << ": colour " << std::hex << c;
    EXPECT_GE(seen.size(), 5u) << name << " uses too few shades";
  }
}

TEST(RooftopRender, EveryPixelIsAPixelBlockAtScale2) {
  RgbImage img = render(scene("hallway"));
  for (int y = 0; y < img.height; y += 2)
    for (int x = 0; x < img.width; x += 2) {
      const uint32_t c = rgb_at(img, x, y);
      ASSERT_EQ(c, rgb_at(img, x + 1, y));
      ASSERT_EQ(c, rgb_at(img, x, y + 1));
      ASSERT_EQ(c, rgb_at(img, x + 1, y + 1));
    }
}

TEST(RooftopRender, IsPureAndLeavesTheWorldAlone) {
  for (const char* name : kScenes) {
    World w = scene(name);
    World before;
    std::memcpy(static_cast<void*>(&before), &w, sizeof(World));
    RgbImage a = render(w);
    RgbImage other = render(scene("speed"));  // a different frame in between must not leak in
    RgbImage b = render(w);
    EXPECT_EQ(a.pixels, b.pixels) << name;
    EXPECT_EQ(std::memcmp(&before, &w, sizeof(World)), 0) << name << ": render changed the World";
  }
}

TEST(RooftopRender, ShakeShiftsTheWholeSceneVertically) {
  World w = scene("start");
  w.shake_y = 0;
  RgbImage flat = render(w);
  w.shake_y = 3;  // world px: 6 frame px down
  RgbImage shaken = render(w);
  EXPECT_NE(flat.pixels, shaken.pixels);
  // Below the HUD every row moved down by 6 frame rows.
  for (int y = 40; y + 6 < kFrameH; ++y)
    ASSERT_EQ(std::memcmp(flat.pixels.data() + static_cast<size_t>(y) * kFrameW * 3,
                          shaken.pixels.data() + static_cast<size_t>(y + 6) * kFrameW * 3, kFrameW * 3), 0)
        << "row " << y;
}

TEST(RooftopRender, FlashWhitensTheScreen) {
  World w = scene("start");
  w.flash = 3.5;
  RgbImage img = render(w);
  long white = 0;
  for (int y = 0; y < kFrameH; ++y)
    for (int x = 0; x < kFrameW; ++x) white += rgb_at(img, x, y) == shade_rgb(kWhite);
  EXPECT_GT(white, static_cast<long>(kFrameW) * kFrameH * 97 / 100);  // all but the HUD
  w.flash = 1.0;  // fading: about half the pixels
  img = render(w);
  white = 0;
  for (int y = 0; y < kFrameH; ++y)
    for (int x = 0; x < kFrameW; ++x) white += rgb_at(img, x, y) == shade_rgb(kWhite);
  EXPECT_GT(white, static_cast<long>(kFrameW) * kFrameH * 40 / 100);
  EXPECT_LT(white, static_cast<long>(kFrameW) * kFrameH * 70 / 100);
}

TEST(RooftopRender, GameOverOverlayAppears) {
  World w = scene("gameover");
  RgbImage over = render(w);
  w.over = false;
  RgbImage alive = render(w);
  EXPECT_NE(over.pixels, alive.pixels);
  // The band (logical rows 77..108, frame rows 154..217) is dark with white text.
  long dark = 0, white = 0;
  for (int y = 154; y < 218; ++y)
    for (int x = 0; x < kFrameW; ++x) {
      dark += rgb_at(over, x, y) == shade_rgb(kDark);
      white += rgb_at(over, x, y) == shade_rgb(kWhite);
    }
  EXPECT_GT(dark, 64L * kFrameW * 80 / 100);
  EXPECT_GT(white, 200);
  // The white line under the band spans the width.
  for (int x = 0; x < kFrameW; ++x) ASSERT_EQ(rgb_at(over, x, 219), shade_rgb(kWhite)) << x;
}

TEST(RooftopRender, HudShowsTheDistance) {
  World w = scene("start");
  w.distance_m = 5;
  RgbImage a = render(w);
  w.distance_m = 12345;
  RgbImage b = render(w);
  // Only the top-right corner differs.
  for (int y = 0; y < kFrameH; ++y)
    for (int x = 0; x < kFrameW; ++x)
      if (rgb_at(a, x, y) != rgb_at(b, x, y)) {
        ASSERT_LT(y, 30) << x;
        ASSERT_GT(x, kFrameW - 100) << y;
      }
  EXPECT_NE(a.pixels, b.pixels);
}

TEST(RooftopRender, RunnerHas38DistinctFramesPickedFromTheAnimation) {
  const Art& a = art();
  std::set<std::vector<uint8_t>> distinct;
  for (const auto& f : a.runner) {
    ASSERT_EQ(f.w, kRunnerArt);
    int ink = 0;
    for (uint8_t p : f.px) ink += p != kit::kClear;
    EXPECT_GT(ink, 40);
    distinct.insert(f.px);
  }
  EXPECT_EQ(distinct.size(), static_cast<size_t>(kRunnerFrames));
  // Different animation times or states draw different runners.
  World w = scene("start");
  w.runner.anim_t = 0.0;
  RgbImage r0 = render(w);
  w.runner.anim_t = 0.2;
  RgbImage r1 = render(w);
  w.runner.anim = RunnerAnim::Jump;
  RgbImage j = render(w);
  EXPECT_NE(r0.pixels, r1.pixels);
  EXPECT_NE(r1.pixels, j.pixels);
}

TEST(RooftopRender, JetIsDrawnWhileActive) {
  World w = scene("start");
  w.jet.active = true;
  w.jet.x = 100;
  w.jet.y = 20;
  RgbImage with_jet = render(w);
  w.jet.active = false;
  RgbImage without = render(w);
  EXPECT_NE(with_jet.pixels, without.pixels);
}

TEST(RooftopRender, CollapseSinksTheBuilding) {
  World w = scene("collapse");
  RgbImage a = render(w);
  w.buildings[0].sink += 10;
  RgbImage b = render(w);
  EXPECT_NE(a.pixels, b.pixels);
}

// Golden frame: change it only when the look changes on purpose.
TEST(RooftopRender, GoldenHashOfTheHallwayScene) {
  RgbImage img = render(scene("hallway"));
  const uint64_t h = fnv1a(img.pixels.data(), img.pixels.size());
  EXPECT_EQ(hex64(h), "0xc713830f207f4e17") << "actual hash " << hex64(h);
}

}  // namespace
}  // namespace star::rooftop
