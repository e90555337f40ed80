// The shipped rooftop program's game facts against the game itself: what the
// program's parameters say of the game (in the agent's prepared pixels) must
// be what the game does, measured through its ground truth and the same frame
// preparation the agent uses.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "../games/rooftop_sim_scene.h"
#include "agent/star_rt.h"
#include "core/image.h"
#include "core/paths.h"
#include "executive/primitive_sets.h"
#include "executive/program.h"
#include "games/ground_truth.h"
#include "vision/frame_prep.h"

namespace star::run {
namespace {

double program_default(const executive::Program& p, const std::string& name) {
  for (const auto& d : p.params)
    if (d.name == name && d.has_default) return d.fallback.num;
  ADD_FAILURE() << "rooftop.yaml has no default for '" << name << "'";
  return 0;
}

// Obstacle jumps plan over a bomb's box: it must be the box that kills, a
// landed bomb's hitbox (48 x 24 game px at the roof), not its art (20 x 40).
// With the art's size the planner's box was 40 px wide and 80 high (prepared
// px): the oracle's hops over bombs came down on the box's edges, 10 of 50
// games lost to bombs (seeds 1000-1049, fixed 16 ms).
TEST(RooftopProgramFacts, TheBombBoxIsTheLandedBombsHitbox) {
  auto reg = executive::make_registry("rooftop");
  ASSERT_TRUE(reg.is_ok()) << reg.status().message();
  auto prog = executive::load_program_file(default_data_dir() + "/programs/rooftop.yaml", reg.value());
  ASSERT_TRUE(prog.is_ok()) << prog.status().message();
  const double half_w = program_default(prog.value(), "bomb_half_w_px");
  const double h = program_default(prog.value(), "bomb_h_px");

  // A bomb falls onto the roof ahead of a runner who does not jump.
  rooftop::Rooftop g;
  rooftop::testing::flat_scene(g, 200, 3000, 300);
  rooftop::World& w = g.mutable_world();
  w.bomb.active = true;
  w.bomb.x = 700;
  w.bomb.y = rooftop::physics::kBombStartY;
  w.bomb.roof_y = 200;
  w.bomb.building = 0;
  for (int i = 0; i < 600 && !g.world().bomb.landed && !g.over(); ++i) g.step(KeySet{});
  ASSERT_TRUE(g.world().bomb.landed);
  GroundTruth truth;
  g.truth(truth);
  const auto bomb = std::find_if(truth.objects.begin(), truth.objects.end(),
                                 [](const TruthObject& o) { return o.kind == "bomb"; });
  ASSERT_NE(bomb, truth.objects.end());

  // Its hitbox in prepared px, as the agent's frame preparation maps the frame.
  RgbImage frame(g.frame_width(), g.frame_height());
  const vision::FramePrep prep(agent::StarRtConfig{}.vision.prep);
  const Box& b = bomb->hitbox;
  const cv::Point2f p0 = prep.to_prepared({static_cast<float>(b.x), static_cast<float>(b.y)}, frame.view());
  const cv::Point2f p1 = prep.to_prepared({static_cast<float>(b.x + b.w), static_cast<float>(b.y + b.h)}, frame.view());
  EXPECT_NEAR(half_w, (p1.x - p0.x) / 2, 1.0) << "half the hitbox's width";
  EXPECT_NEAR(h, p1.y - p0.y, 1.0) << "the hitbox's height over the roof";
  // And the box is wider than the art, lower than it.
  EXPECT_GT(b.w, bomb->box.w);
  EXPECT_LT(b.h, bomb->box.h);
}

}  // namespace
}  // namespace star::run
