// The dino program's primitives on synthetic blackboards (prepared-frame px,
// 1024x256): a cactus scrolling at a known speed, the dino standing at x ~62.
// Checks the speed estimate, when a jump becomes due (its passage centred in
// a full jump's clearance window), that the dino's own parts never count as
// obstacles, that a standing world is noticed (restart), and the speed drop's
// one timed press once the obstacle is behind.
#include <gtest/gtest.h>

#include "executive/primitive_sets.h"
#include "executive/registry.h"
#include "executive/vte.h"

namespace star::executive {
namespace {

struct Rig {
  PrimitiveRegistry reg;
  ExecutiveMemory mem;
  double t = 0;
  Rig() {
    auto r = make_registry("dino");
    EXPECT_TRUE(r.is_ok());
    reg = std::move(r.value());
    EXPECT_TRUE(mem.init(1024, 256));
  }
  // Arguments with every parameter at its default, `kind` set when there is one.
  std::vector<Value> args(const Primitive& p, const std::string& kind = "jump") {
    std::vector<Value> v;
    for (const auto& s : p.params) v.push_back(s.required ? Value::string(kind) : s.fallback);
    return v;
  }
  ExecutionContext frame(std::vector<vision::Detection> dets, double dt) {
    t += dt;
    mem.blackboard.detections = std::move(dets);
    mem.twm.push(mem.blackboard);
    mem.notepad.frames++;
    ExecutionContext c = mem.context(t, dt);
    c.latency_s = 0.06;
    return c;
  }
  void external(ExecutionContext& c) {
    const Primitive* p = reg.find("dino_external_functions");
    ASSERT_NE(p, nullptr);
    auto v = args(*p);
    ASSERT_TRUE(p->action(c, Args(v.data(), static_cast<int>(v.size()))));
  }
  bool pred(ExecutionContext& c, const std::string& name, const std::string& kind = "jump") {
    const Primitive* p = reg.find(name);
    EXPECT_NE(p, nullptr) << name;
    auto v = args(*p, kind);
    return p->predicate(c, Args(v.data(), static_cast<int>(v.size())));
  }
  void act(ExecutionContext& c, const std::string& name) {
    const Primitive* p = reg.find(name);
    ASSERT_NE(p, nullptr) << name;
    auto v = args(*p);
    ASSERT_TRUE(p->action(c, Args(v.data(), static_cast<int>(v.size()))));
  }
};

vision::Detection det(int cls, float x, float y) { return {cls, x, y, 1.0f, 20}; }

// The dino's usual detections: its body (class 0) and parts the CNN calls bird (2) and cactus (1).
std::vector<vision::Detection> dino_parts(float y = 207) {
  return {det(0, 62, y), det(0, 80, y - 18), det(2, 98, y - 37), det(1, 120, y + 10)};
}

TEST(DinoPrimitives, SpeedFromTrackedObstaclesAndJumpCentredInTheWindow) {
  Rig r;
  const double v = 700, dt = 1.0 / 30;
  float x = 1000;
  double due_x = -1, delay = -1;
  for (int i = 0; i < 60 && due_x < 0; ++i) {
    auto d = dino_parts();
    d.push_back(det(1, x, 212));
    auto c = r.frame(d, dt);
    r.external(c);
    if (r.pred(c, "obstacle_coming", "jump")) {
      due_x = x;
      r.act(c, "dino_jump");
      delay = r.mem.notepad.key.pressed_at_s - c.now_s;
    }
    x -= static_cast<float>(v * dt);
  }
  const auto& sc = r.mem.notepad.scene;
  EXPECT_NEAR(sc.speed_px_s, v, 0.05 * v);
  // Due when the passage's middle, less mid_s (0.27) and the lag (0.11 before
  // any jump was measured), is within a frame: the cactus (22 px half width)
  // near edge reaches the front (75) at in_s, its far edge the back (27) at out_s.
  ASSERT_GT(due_x, 0);
  const double in_s = (due_x - 22.2 - 75.1) / v, out_s = (due_x + 22.2 - 27.3) / v;
  const double wait = 0.5 * (in_s + out_s) - 0.27 - 0.11;
  // Decided once the press is due within plan_ahead_s (0.1 s, more than the
  // 20 fps frame of the running average), and no more than a frame before that;
  // the press goes down then, between frames.
  EXPECT_LE(wait, 0.1 + 1e-3);
  EXPECT_GT(wait, 0.1 - dt - 0.02);
  EXPECT_NEAR(delay, wait, 0.02);  // (the agent times it with its own speed estimate, within 5%)
}

TEST(DinoPrimitives, TheDinosOwnPartsAreNeverObstacles) {
  Rig r;
  for (int i = 0; i < 40; ++i) {
    auto c = r.frame(dino_parts(), 1.0 / 25);
    r.external(c);
    EXPECT_FALSE(r.pred(c, "obstacle_coming", "jump")) << i;
    EXPECT_FALSE(r.pred(c, "obstacle_coming", "duck")) << i;
    EXPECT_FALSE(r.mem.notepad.scene.obstacle_found);
  }
}

TEST(DinoPrimitives, AStillGameOverScreenCallsForARestart) {
  Rig r;
  std::vector<vision::Detection> over = dino_parts();
  for (float x : {350.0f, 400.0f, 480.0f, 500.0f, 540.0f}) over.push_back(det(0, x, 140));
  bool still = false;
  for (int i = 0; i < 30; ++i) {
    auto d = over;
    for (auto& o : d) o.x += (i % 2) * 3.0f;  // mean-shift jitter of a few px
    auto c = r.frame(d, 1.0 / 20);
    r.external(c);
    still = r.pred(c, "world_still");
    if (i < 20) {
      EXPECT_FALSE(still) << i;  // 1.3 s of it first
    }
  }
  EXPECT_TRUE(still);
  // A running game is never still: the obstacles move.
  Rig m;
  float x = 900;
  for (int i = 0; i < 40; ++i) {
    auto d = dino_parts();
    d.push_back(det(1, x, 212));
    d.push_back(det(1, x + 300, 212));
    d.push_back(det(3, 500, 60));
    auto c = m.frame(d, 1.0 / 20);
    m.external(c);
    EXPECT_FALSE(m.pred(c, "world_still")) << i;
    x -= 35;
    if (x < 150) x += 700;
  }
}

TEST(DinoPrimitives, TheSpeedDropIsOnePressOnceTheObstacleIsBehind) {
  Rig r;
  const double v = 700, dt = 1.0 / 30;
  float x = 900;
  bool jumped = false;
  int drops = 0;
  double jump_t = 0;
  for (int i = 0; i < 70; ++i) {
    const double since = jumped ? r.t + dt - jump_t : 0;
    // The dino rises 0.12 s after the press and comes down 0.6 s later.
    const float y = since > 0.12 && since < 0.7 ? 120.0f : 207.0f;
    auto d = dino_parts(y);
    if (x > 140) d.push_back(det(1, x, 212));
    auto c = r.frame(d, dt);
    r.external(c);
    if (!jumped && r.pred(c, "obstacle_coming", "jump")) {
      r.act(c, "dino_jump");
      jumped = true;
      jump_t = r.mem.notepad.key.pressed_at_s;  // the press goes down then (timed between frames)
      EXPECT_GT(jump_t, c.now_s);
      EXPECT_EQ(r.mem.notepad.key.key, Key::Jump);
    } else if (jumped && r.pred(c, "dino_airborne") && r.pred(c, "obstacle_cleared")) {
      // The cactus' far edge passes the dino's back by the time Down lands
      // (the rig's lag, 0.12 s), and not long before.
      EXPECT_LT(x + 22.2 - v * 0.12, 27.3 + 0.02 * v + 1);
      EXPECT_GT(x + 22.2 - v * 0.12, 27.3 - v * dt - 0.5 * v * 0.12);
      r.act(c, "dino_drop");
      ++drops;
      EXPECT_EQ(r.mem.notepad.key.key, Key::Down);
      const double hold = r.mem.notepad.key.release_at_s - r.mem.notepad.key.pressed_at_s;
      EXPECT_GT(hold, 0.03);  // long enough to fall from 50 canvas px three times as fast
      EXPECT_LT(hold, 0.2);
    }
    x -= static_cast<float>(v * dt);
  }
  EXPECT_TRUE(jumped);
  EXPECT_EQ(drops, 1);
}

// The CNN finds the dino as its body and its head (~30 px higher), often only
// one of them, and sometimes calls the ground line under it "dino".
TEST(DinoPrimitives, TheDinosHeightIsItsHigherPartAboveThatPartsStandingPlace) {
  Rig r;
  const double dt = 1.0 / 60;
  for (int i = 0; i < 30; ++i) {  // standing: body at 207, head at 176
    auto c = r.frame({det(0, 68, 207), det(0, 88, 176)}, dt);
    r.external(c);
  }
  auto height = [&](std::vector<vision::Detection> d) {
    auto c = r.frame(std::move(d), dt);
    r.external(c);
    return 207.0f - r.mem.notepad.scene.runner_y;
  };
  EXPECT_NEAR(height({det(0, 88, 178)}), 0, 3);     // the head alone, standing: on the ground
  EXPECT_NEAR(height({det(0, 68, 205)}), 0, 3);     // the body alone
  EXPECT_NEAR(height({det(0, 88, 146)}), 30, 3);    // the head alone, 30 px up
  EXPECT_NEAR(height({det(0, 68, 120), det(0, 80, 246)}), 87, 3);  // up, with the ground under it called dino
  EXPECT_NEAR(height({det(0, 68, 60), det(0, 90, 160)}), 147, 3);  // a stray head detection lower down
  EXPECT_NEAR(height({det(0, 68, 207), det(0, 88, 176)}), 0, 3);
}

// Chromium under load sometimes shows the same picture twice: the game runs
// on, and the measured speed must not fall back to the game's lowest.
TEST(DinoPrimitives, ARepeatedFrameIsNotACrash) {
  Rig r;
  const double dt = 1.0 / 60;
  auto speed_at = [](double t) { return 614 + 6.14 * t; };  // the game's, prepared px/s, 60 fps
  std::vector<vision::Detection> last;
  auto scene = [&](float x0) {
    auto d = dino_parts();
    for (float x = x0; x > 150; x -= 330) d.push_back(det(1, x, 212));  // cacti 330 px apart
    d.push_back(det(2, x0 - 160, 200));  // a low bird between them
    return d;
  };
  float x0 = 1010;
  auto step = [&] {
    last = scene(x0);
    auto c = r.frame(last, dt);
    r.external(c);
    x0 -= static_cast<float>(speed_at(r.t) * dt);
    if (x0 < 680) x0 += 330;
  };
  while (r.t < 40) step();
  ASSERT_NEAR(r.mem.notepad.scene.speed_px_s, speed_at(r.t), 0.05 * speed_at(r.t));
  for (int rep = 0; rep < 2; ++rep) {  // the same picture twice more
    auto c = r.frame(last, dt);
    r.external(c);
    EXPECT_NEAR(r.mem.notepad.scene.speed_px_s, speed_at(r.t), 0.05 * speed_at(r.t));
  }
  x0 -= static_cast<float>(2 * speed_at(r.t) * dt);
  for (int i = 0; i < 20; ++i) {
    step();
    EXPECT_NEAR(r.mem.notepad.scene.speed_px_s, speed_at(r.t), 0.05 * speed_at(r.t)) << i;
  }
}

// Down pressed anew each frame goes up and down between two game frames: the
// duck under a mid bird is one press, held until the bird has passed.
TEST(DinoPrimitives, ADuckIsOnePressHeldUntilTheBirdHasPassed) {
  Rig r;
  const double v = 800, dt = 1.0 / 60;
  float x = 900;
  int presses = 0;
  double last_press = -1, passed_s = -1;
  for (int i = 0; i < 90; ++i) {
    auto d = dino_parts();
    if (x > 0) d.push_back(det(2, x, 162));
    auto c = r.frame(d, dt);
    r.external(c);
    if (r.pred(c, "obstacle_coming", "duck")) {
      r.act(c, "dino_duck");
      if (r.mem.notepad.key.key == Key::Down && r.mem.notepad.key.pressed_at_s != last_press) {
        last_press = r.mem.notepad.key.pressed_at_s;
        ++presses;
      }
    }
    if (passed_s < 0 && x + 39.3 < 27.3) passed_s = c.now_s;  // the bird's far edge behind the dino's back
    x -= static_cast<float>(v * dt);
  }
  EXPECT_EQ(presses, 1);
  EXPECT_GE(r.mem.notepad.key.release_at_s, passed_s);
  EXPECT_LT(r.mem.notepad.key.release_at_s, passed_s + 0.2);
}

TEST(DinoPrimitives, BirdsAreJudgedByHeightWhateverTheirClass) {
  // A mid-height bird (centre y ~162) that the CNN calls a cactus is ducked
  // under, never jumped into; a high one (y ~119) is neither.
  for (int cls : {1, 2}) {
    for (float y : {162.0f, 119.0f}) {
      Rig r;
      float x = 1000;
      bool duck = false, jump = false, duck_after_pass = false;
      for (int i = 0; i < 45; ++i) {
        auto d = dino_parts();
        if (x > 140) d.push_back(det(cls, x, y));
        auto c = r.frame(d, 1.0 / 30);
        r.external(c);
        const bool du = r.pred(c, "obstacle_coming", "duck");
        duck |= du;
        jump |= r.pred(c, "obstacle_coming", "jump");
        // Still ducking while the bird, out of the look-ahead, is above the dino.
        if (x < 140 && x > 40) duck_after_pass |= du;
        x -= 700.0f / 30;
      }
      EXPECT_FALSE(jump) << cls << " " << y;
      EXPECT_EQ(duck, y > 140) << cls << " " << y;
      EXPECT_EQ(duck_after_pass, y > 140) << cls << " " << y;
    }
  }
}

TEST(DinoPrimitives, ACactusWithATopDetectionUpHighIsStillJumped) {
  // Two detections of one tall cactus: its top (y 168, as high as a mid bird)
  // and its foot (y 215): jumped, not ducked under.
  Rig r;
  float x = 1000;
  bool duck = false, jump = false;
  for (int i = 0; i < 45 && !jump; ++i) {
    auto d = dino_parts();
    d.push_back(det(1, x - 3, 168));
    d.push_back(det(1, x + 2, 215));
    auto c = r.frame(d, 1.0 / 30);
    r.external(c);
    duck |= r.pred(c, "obstacle_coming", "duck");
    jump |= r.pred(c, "obstacle_coming", "jump");
    x -= 700.0f / 30;
  }
  EXPECT_TRUE(jump);
  EXPECT_FALSE(duck);
}

// Session 9's traces: as the dino lands, the CNN sometimes sees a "bird" at
// x ~141, y ~204 for one frame. Jumped for, it put the dino in the air when
// the real cactus came (5 of 6 deaths). Obstacles come in from the right: a
// track that starts beside the dino is not one.
TEST(DinoPrimitives, AOneFrameDetectionBesideTheDinoIsNoObstacle) {
  Rig r;
  const double v = 700, dt = 1.0 / 30;
  float x = 1000;
  for (int i = 0; i < 12; ++i) {  // a cactus far ahead, tracked from the right edge
    auto d = dino_parts();
    d.push_back(det(1, x, 212));
    auto c = r.frame(d, dt);
    r.external(c);
    EXPECT_FALSE(r.pred(c, "obstacle_coming", "jump")) << i;
    x -= static_cast<float>(v * dt);
  }
  ASSERT_GT(x, 600);
  auto d = dino_parts();
  d.push_back(det(1, x, 212));
  d.push_back(det(2, 141, 204));  // the landing dino's phantom
  auto c = r.frame(d, dt);
  r.external(c);
  EXPECT_FALSE(r.pred(c, "obstacle_coming", "jump"));
  EXPECT_NEAR(r.mem.notepad.scene.obstacle_x, x, 1);  // the next obstacle is still the cactus
  // The cactus itself is still jumped, in time.
  bool jumped = false;
  for (int i = 0; i < 30 && !jumped; ++i) {
    x -= static_cast<float>(v * dt);
    auto e = dino_parts();
    e.push_back(det(1, x, 212));
    auto f = r.frame(e, dt);
    r.external(f);
    if (r.pred(f, "obstacle_coming", "jump")) {
      jumped = true;
      EXPECT_GT(x, 250);
    }
  }
  EXPECT_TRUE(jumped);
}

// A game that ended with a long measured lag (the dino seen up late, as in
// night mode) must not time the next game's first jump with it.
TEST(DinoPrimitives, ARestartStartsTheKeyLagOver) {
  auto first_jump_x = [](Rig& r) {
    float x = 1000;
    for (int i = 0; i < 60; ++i) {
      auto d = dino_parts();
      d.push_back(det(1, x, 212));
      auto c = r.frame(d, 1.0 / 30);
      r.external(c);
      if (r.pred(c, "obstacle_coming", "jump")) return x;
      x -= 700.0f / 30;
    }
    return -1.0f;
  };
  Rig fresh;
  const float fresh_x = first_jump_x(fresh);
  ASSERT_GT(fresh_x, 0);
  Rig r;
  // Jumps whose rise shows 0.34 s after the press: the lag grows towards that.
  for (int j = 0; j < 6; ++j) {
    auto c = r.frame(dino_parts(), 1.0 / 30);
    r.external(c);
    r.act(c, "dino_jump");
    const double pressed = r.mem.notepad.key.pressed_at_s;
    while (r.t < pressed + 0.34) {
      auto e = r.frame(dino_parts(), 1.0 / 30);
      r.external(e);
    }
    for (int i = 0; i < 20; ++i) {
      auto e = r.frame(dino_parts(i < 10 ? 120.0f : 207.0f), 1.0 / 30);
      r.external(e);
    }
  }
  const float late_x = first_jump_x(r);
  EXPECT_GT(late_x, fresh_x + 100);  // the long lag makes the jump come early (further off)
  auto c = r.frame(dino_parts(), 1.0 / 30);
  r.act(c, "restart");
  EXPECT_NEAR(first_jump_x(r), fresh_x, 1);
}

// One rise seen late (the dino lost for a few frames) among rises seen on
// time must not move the next jump: the lag is the median of the last five.
TEST(DinoPrimitives, OneLateRiseDoesNotMoveTheLag) {
  auto lag_after = [](const std::vector<double>& rises) -> float {
    Rig r;
    for (double rise : rises) {
      auto c = r.frame(dino_parts(), 1.0 / 30);
      r.external(c);
      r.act(c, "dino_jump");
      const double pressed = r.mem.notepad.key.pressed_at_s;
      while (r.t < pressed + rise) {
        auto e = r.frame(dino_parts(), 1.0 / 30);
        r.external(e);
      }
      for (int i = 0; i < 20; ++i) {
        auto e = r.frame(dino_parts(i < 10 ? 120.0f : 207.0f), 1.0 / 30);
        r.external(e);
      }
    }
    // The lag shows in where the next cactus is jumped (further off: a longer lag).
    float x = 1000;
    for (int i = 0; i < 60; ++i) {
      auto d = dino_parts();
      d.push_back(det(1, x, 212));
      auto c = r.frame(d, 1.0 / 30);
      r.external(c);
      if (r.pred(c, "obstacle_coming", "jump")) return x;
      x -= 700.0f / 30;
    }
    return -1.0f;
  };
  const float steady = lag_after({0.15, 0.15, 0.15, 0.15});
  ASSERT_GT(steady, 0);
  EXPECT_NEAR(lag_after({0.15, 0.15, 0.15, 0.15, 0.42}), steady, 24);  // within a frame's step
}

}  // namespace
}  // namespace star::executive
