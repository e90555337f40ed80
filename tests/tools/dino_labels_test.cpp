// The dino labeller, rule player, canvas finder and score reader on synthetic
// canvases drawn as Chromium draws the game: one sprite grey (#535353) on the
// page white, every canvas pixel a 2x2 block (arcade scale 2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "core/rng.h"
#include "run/dino_canvas.h"
#include "run/dino_game.h"
#include "tools/dino_labels.h"

namespace star {
namespace {

constexpr int kS = 2;

struct Canvas {
  RgbImage img{600 * kS, 150 * kS};
  Canvas() { std::fill(img.pixels.begin(), img.pixels.end(), 255); }
  void box(int x, int y, int w, int h, uint8_t v = 83) {
    for (int yy = y * kS; yy < (y + h) * kS; ++yy)
      for (int xx = x * kS; xx < (x + w) * kS; ++xx) {
        uint8_t* p = img.view().row(yy) + 3 * xx;
        p[0] = p[1] = p[2] = v;
      }
  }
  void invert() {
    for (auto& v : img.pixels) v = static_cast<uint8_t>(255 - v);
  }
  // The scene every test starts from: ground line, dino at the left.
  static Canvas scene() {
    Canvas c;
    c.box(0, 138, 600, 1);
    c.box(13, 97, 44, 43);
    return c;
  }
};

int count_class(const tools::DinoLabels& l, int k) {
  return static_cast<int>(std::count_if(l.objects.begin(), l.objects.end(), [&](const auto& o) { return o.class_id == k; }));
}

TEST(DinoLabels, DinoCactusBirdByDay) {
  Canvas c = Canvas::scene();
  c.box(300, 105, 17, 35);  // small cactus on the ground
  c.box(420, 90, 25, 50);   // large cactus
  c.box(500, 80, 46, 26);   // a bird in the air
  c.box(200, 139, 3, 2);    // a ground speck
  tools::DinoLabeller lab;
  tools::DinoLabels out;
  ASSERT_TRUE(lab.label(c.img.view(), kS, out));
  ASSERT_TRUE(out.usable);
  EXPECT_EQ(out.ground_row, 138);
  EXPECT_FALSE(out.palette.night);
  EXPECT_EQ(count_class(out, tools::kDinoClass), 1);
  EXPECT_EQ(count_class(out, tools::kCactusClass), 2);
  EXPECT_EQ(count_class(out, tools::kBirdClass), 1);
  ASSERT_NE(out.dino(), nullptr);
  EXPECT_FLOAT_EQ(out.dino()->x, 13);
  for (const auto& o : out.objects)
    if (o.class_id == tools::kBirdClass) {
      EXPECT_FLOAT_EQ(o.x, 500);
    }
}

TEST(DinoLabels, NightModeIsTheSameScene) {
  Canvas c = Canvas::scene();
  c.box(300, 105, 17, 35);
  c.box(500, 80, 46, 26);
  c.invert();
  tools::DinoLabeller lab;
  tools::DinoLabels out;
  ASSERT_TRUE(lab.label(c.img.view(), kS, out));
  ASSERT_TRUE(out.usable);
  EXPECT_TRUE(out.palette.night);
  EXPECT_EQ(count_class(out, tools::kDinoClass), 1);
  EXPECT_EQ(count_class(out, tools::kCactusClass), 1);
  EXPECT_EQ(count_class(out, tools::kBirdClass), 1);
}

TEST(DinoLabels, MidFadeAndGameOverAreNotLabelled) {
  Canvas fade;  // half-way through the 1.5 s invert transition: everything near mid-grey
  std::fill(fade.img.pixels.begin(), fade.img.pixels.end(), 128);
  fade.box(0, 138, 600, 1, 118);
  fade.box(13, 97, 44, 43, 118);
  tools::DinoLabeller lab;
  tools::DinoLabels out;
  ASSERT_TRUE(lab.label(fade.img.view(), kS, out));
  EXPECT_FALSE(out.usable);

  Canvas over = Canvas::scene();
  for (int i = 0; i < 9; ++i) over.box(205 + 21 * i, 42, 10, 11);  // G A M E  O V E R
  over.box(282, 75, 36, 32);  // the restart icon
  ASSERT_TRUE(lab.label(over.img.view(), kS, out));
  EXPECT_FALSE(out.usable);
  EXPECT_TRUE(run::dino_game_over_shown(over.img.view(), kS, run::dino_palette(over.img.view())));
  EXPECT_FALSE(run::dino_game_over_shown(Canvas::scene().img.view(), kS, run::dino_palette(Canvas::scene().img.view())));
}

TEST(DinoLabels, WrongSizeIsAnError) {
  RgbImage small(300, 100);
  tools::DinoLabeller lab;
  tools::DinoLabels out;
  Status s = lab.label(small.view(), kS, out);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("300x100"), std::string::npos) << s.message();
}

TEST(DinoRuleAgent, JumpsWhenACactusIsCloseAndNotBefore) {
  tools::DinoRuleAgent agent(kS);
  agent.reset();
  bool jumped_far = false, jumped_near = false;
  // A cactus approaching at 600 canvas px/s (10 px per 60 Hz frame).
  for (int i = 0; i < 40; ++i) {
    Canvas c = Canvas::scene();
    const int x = 500 - 10 * i;
    if (x < 60) break;
    c.box(x, 105, 17, 35);
    Frame f{c.img.view(), i / 60.0, i};
    AgentDecision d = agent.step(f);
    bool jump = false;
    for (int e = 0; e < d.n_events; ++e) jump |= d.events[e].key == Key::Jump && d.events[e].down;
    if (jump && x > 300) jumped_far = true;
    if (jump && x <= 300) jumped_near = true;
  }
  EXPECT_FALSE(jumped_far);
  EXPECT_TRUE(jumped_near);
  EXPECT_NEAR(agent.speed_px_s(), 600, 30);
}

TEST(DinoCanvas, FoundFromTheGroundLine) {
  RgbImage w(1300, 500);
  std::fill(w.pixels.begin(), w.pixels.end(), 255);
  for (int y = 424; y < 426; ++y)
    for (int x = 50; x < 1250; ++x) std::memset(w.view().row(y) + 3 * x, 83, 3);
  auto c = run::find_dino_canvas(w.view());
  ASSERT_TRUE(c) << c.status().message();
  EXPECT_EQ(c->scale, 2);
  EXPECT_EQ(c->x, 50);
  EXPECT_EQ(c->y, 424 - 277);
  EXPECT_EQ(c->width, 1200);
  EXPECT_EQ(c->height, 300);
  RgbImage blank(1300, 500);
  std::fill(blank.pixels.begin(), blank.pixels.end(), 255);
  EXPECT_FALSE(run::find_dino_canvas(blank.view()));
}

// Ten made-up 10x12 glyphs, drawn at the score's places (canvas x 528 + 12 i, y 5).
struct Font {
  std::array<std::array<uint8_t, 120>, 10> g{};
  Font() {
    Rng rng(7);
    for (auto& d : g)
      for (int i = 0; i < 120; ++i) d[i] = (i < 10) || rng.chance(0.5);  // the top row inked: no empty column
  }
  void draw(Canvas& c, int score, bool blank = false) const {
    c.box(420, 0, 180, 20, 255);
    c.box(420, 5, 10, 12);  // the HI score's last digit: what remains while the score blinks
    if (blank) return;
    for (int p = 4, v = score; p >= 0; --p, v /= 10)
      for (int y = 0; y < 12; ++y)
        for (int x = 0; x < 10; ++x)
          if (g[v % 10][y * 10 + x]) c.box(528 + 12 * p + x, 5 + y, 1, 1);
  }
};

TEST(DigitReader, LearnsFromTheCounterAndReads) {
  Font font;
  run::DigitReader r;
  Canvas c = Canvas::scene();
  int frame = 0;
  auto feed = [&](int score, bool blank = false) {
    font.draw(c, score, blank);
    r.learn(c.img.view(), kS);
    ++frame;
  };
  for (int s = 37; s < 100; ++s) feed(s);
  EXPECT_FALSE(r.complete());  // no known 0 yet
  for (int i = 0; i < 3; ++i) { feed(100, true); feed(100); }  // the blink at 100, frozen
  for (int s = 123; s < 140; ++s) feed(s);  // resumes after a jump, then counts
  ASSERT_TRUE(r.complete());
  for (int v : {0, 7, 12345, 99999, 40506}) {
    font.draw(c, v);
    EXPECT_EQ(r.read(c.img.view(), kS), v);
  }
  font.draw(c, 0, true);
  EXPECT_EQ(r.read(c.img.view(), kS), -1);
  const std::string path = ::testing::TempDir() + "/digits.txt";
  ASSERT_TRUE(r.save(path));
  auto back = run::DigitReader::load(path);
  ASSERT_TRUE(back) << back.status().message();
  font.draw(c, 31415);
  EXPECT_EQ(back->read(c.img.view(), kS), 31415);
}

TEST(DinoGameTracker, StartsOnMotionEndsOnAStillGameOver) {
  run::DinoGameTracker t(kS, nullptr, 0.25);
  using E = run::DinoGameTracker::Event;
  Canvas a = Canvas::scene();
  EXPECT_EQ(t.update(a.img.view(), 0.0), E::None);
  EXPECT_FALSE(t.running());
  for (int i = 1; i < 10; ++i) {
    Canvas m = Canvas::scene();
    m.box(500 - 10 * i, 105, 17, 35);
    E e = t.update(m.img.view(), i / 60.0);
    if (i == 1) {
      EXPECT_EQ(e, E::Started);
    }
  }
  EXPECT_TRUE(t.running());
  Canvas over = Canvas::scene();
  over.box(400, 105, 17, 35);
  for (int i = 0; i < 9; ++i) over.box(205 + 21 * i, 42, 10, 11);
  E last = E::None;
  for (int i = 10; i < 40 && last != E::Over; ++i) last = t.update(over.img.view(), i / 60.0);
  EXPECT_EQ(last, E::Over);
  EXPECT_FALSE(t.running());
}

}  // namespace
}  // namespace star
