// perceive measures the unicorn as the paper does: from the centre of its
// torso (the paper: "within 1/4 of unicorn's height from the center of the
// unicorn's torso"), which the truth gives apart from the draw box (horn tip
// to hooves, tail to muzzle: its centre is at the top of the barrel).
#include <gtest/gtest.h>

#include <cmath>

#include "games/ground_truth.h"
#include "games/unicorn/unicorn.h"
#include "run/collect.h"
#include "run/perceive.h"
#include "run/unicorn_oracle.h"
#include "vision/frame_prep.h"

namespace star::run {
namespace {

TEST(UnicornPerceive, TorsoLiesInTheDrawBoxBelowItsCentre) {
  unicorn::Unicorn g;
  UnicornOracle o;
  GroundTruth t;
  RgbImage img(g.frame_width(), g.frame_height());
  const vision::FramePrep prep(vision::FramePrepParams{});
  g.reset(3);
  o.reset();
  int grounded = 0, visible = 0;
  for (int f = 0; f < 60 * 30 && !g.over(); ++f) {
    g.truth(t);
    g.step(o.act(t, f / 60.0));
    g.truth(t);
    if (!t.player_visible || t.player_state == "dead") continue;
    ++visible;
    ASSERT_GT(t.player_torso.w, 0);
    const double cx = t.player_torso.cx(), cy = t.player_torso.cy();
    EXPECT_TRUE(t.player.contains(cx, cy)) << "frame " << f;
    if (t.player_state != "run") continue;
    ++grounded;
    // Upright: the barrel's middle is 12 of the art's 78 px below the box centre.
    EXPECT_NEAR(cy - t.player.cy(), 12 * t.scale, 0.5) << "frame " << f;
    EXPECT_NEAR(cx, t.player.cx(), 0.5) << "frame " << f;
  }
  EXPECT_GT(visible, 600);
  EXPECT_GT(grounded, 200);
  // The prepared label box carries it as the player's reference point.
  std::vector<LabelBox> boxes;
  t.player_visible = true;
  g.render(img.view());
  prepared_label_boxes(t, prep, img.view(), 3, boxes);
  ASSERT_FALSE(boxes.empty());
  EXPECT_TRUE(boxes[0].has_ref);
}

}  // namespace
}  // namespace star::run
