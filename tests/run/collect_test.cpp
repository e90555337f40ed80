// Patch labels on a hand-built scene: truth boxes mapped to the prepared frame,
// points labelled by the smallest box holding them, edges skipped.
#include <gtest/gtest.h>

#include "run/collect.h"

using namespace star;
using namespace star::run;

namespace {
GroundTruth scene() {
  GroundTruth t;
  t.player = {96, 120, 48, 48};  // frame px (960x320)
  t.player_visible = true;
  TruthObject crate;
  crate.kind = "crate";
  crate.class_id = 1;
  crate.box = {480, 240, 28, 28};
  TruthObject knocked = crate;
  knocked.active = false;
  knocked.box = {600, 100, 28, 28};
  TruthObject bomb;
  bomb.kind = "bomb";
  bomb.class_id = 2;
  bomb.box = {120, 100, 40, 80};  // overlaps the runner
  t.objects = {crate, knocked, bomb};
  return t;
}
}  // namespace

TEST(CollectLabels, BoxesMapFromFrameToPreparedPixels) {
  RgbImage frame(960, 320);
  vision::FramePrep prep;
  std::vector<LabelBox> boxes;
  prepared_label_boxes(scene(), prep, frame.view(), 3, boxes);
  ASSERT_EQ(boxes.size(), 3u);  // runner, crate, bomb; the knocked crate has none
  EXPECT_EQ(boxes[0].class_id, 0);
  EXPECT_NEAR(boxes[0].box.x, 96 * 1024.0 / 960, 1e-3);
  EXPECT_NEAR(boxes[0].box.y, 120 * 0.8, 1e-3);
  EXPECT_NEAR(boxes[0].box.width, 48 * 1024.0 / 960, 1e-3);
  EXPECT_NEAR(boxes[0].box.height, 48 * 0.8, 1e-3);
  EXPECT_EQ(boxes[1].class_id, 1);
  EXPECT_NEAR(boxes[1].box.x, 512, 1e-3);
  EXPECT_NEAR(boxes[1].box.y, 192, 1e-3);
  EXPECT_EQ(boxes[2].class_id, 2);

  GroundTruth hidden = scene();
  hidden.player_visible = false;
  prepared_label_boxes(hidden, prep, frame.view(), 3, boxes);
  EXPECT_EQ(boxes.size(), 2u);
}

TEST(CollectLabels, PointsTakeTheSmallestBoxElseOtherAndEdgesAreSkipped) {
  RgbImage frame(960, 320);
  vision::FramePrep prep;
  std::vector<LabelBox> boxes;
  prepared_label_boxes(scene(), prep, frame.view(), 3, boxes);
  // Crate centre (frame 494,254) -> prepared (526.9, 203.2).
  EXPECT_EQ(label_point(boxes, {527, 203}, 3, 2), 1);
  // On the knocked crate: other.
  EXPECT_EQ(label_point(boxes, {654, 91}, 3, 2), 3);
  // Far from everything: other.
  EXPECT_EQ(label_point(boxes, {900, 20}, 3, 2), 3);
  // Runner-only part (frame 100,160 -> 106.7,128).
  EXPECT_EQ(label_point(boxes, {106.7f, 128}, 3, 2), 0);
  // Runner and bomb overlap (frame 135,140 -> 144,112): the runner's box is smaller.
  EXPECT_EQ(label_point(boxes, {144, 112}, 3, 2), 0);
  // Bomb-only part (frame 140,175 -> 149.3,140).
  EXPECT_EQ(label_point(boxes, {149.3f, 140}, 3, 2), 2);
  // Within 2 px of the crate's left edge (x = 512), inside or out: skipped.
  EXPECT_EQ(label_point(boxes, {513, 203}, 3, 2), -1);
  EXPECT_EQ(label_point(boxes, {511, 203}, 3, 2), -1);
  EXPECT_EQ(label_point(boxes, {509, 203}, 3, 2), 3);
  EXPECT_EQ(label_point(boxes, {513, 203}, 3, 0), 1);  // no margin: inside
}

TEST(CollectLabels, ThePlayerIsLabelledOnlyNearItsCentreWithACore) {
  RgbImage frame(960, 320);
  vision::FramePrep prep;
  std::vector<LabelBox> boxes;
  prepared_label_boxes(scene(), prep, frame.view(), 3, boxes);
  boxes.pop_back();                   // without the bomb that overlaps the runner
  const cv::Rect2f r = boxes[0].box;  // the runner: 51.2 x 38.4 prepared px
  const cv::Point2f c(r.x + r.width / 2, r.y + r.height / 2);
  const float q = 0.25f * r.height;  // 9.6 px
  EXPECT_EQ(label_point(boxes, c, 3, 2, 0.25f), 0);
  EXPECT_EQ(label_point(boxes, {c.x + q - 0.5f, c.y}, 3, 2, 0.25f), 0);
  EXPECT_EQ(label_point(boxes, {c.x + q + 0.5f, c.y}, 3, 2, 0.25f), -1);   // in the box, off the core: skipped
  EXPECT_EQ(label_point(boxes, {c.x, c.y - q - 0.5f}, 3, 2, 0.25f), -1);
  EXPECT_EQ(label_point(boxes, {c.x + q + 0.5f, c.y}, 3, 2, 0.0f), 0);     // no core: the whole box
  EXPECT_EQ(label_point(boxes, {r.x + r.width + 3, c.y}, 3, 2, 0.25f), 3);  // outside the box and margin: other
  // Other classes keep their whole box.
  EXPECT_EQ(label_point(boxes, {518, 203}, 3, 2, 0.25f), 1);
}

TEST(CollectLabels, PatchCutAtAPreparedCentreShowsTheObject) {
  // Paint the crate's frame box white on black, prepare, cut at its mapped centre.
  RgbImage frame(960, 320);
  GroundTruth t = scene();
  const Box& b = t.objects[0].box;
  for (int y = static_cast<int>(b.y); y < b.y + b.h; ++y)
    for (int x = static_cast<int>(b.x); x < b.x + b.w; ++x)
      for (int c = 0; c < 3; ++c) frame.pixels[(y * 960 + x) * 3 + c] = 255;
  vision::FramePrep prep;
  cv::Mat prepared;
  ASSERT_TRUE(prep.prepare(frame.view(), prepared).is_ok());
  std::vector<LabelBox> boxes;
  prepared_label_boxes(t, prep, frame.view(), 3, boxes);
  cv::Point2f centre(boxes[1].box.x + boxes[1].box.width / 2, boxes[1].box.y + boxes[1].box.height / 2);
  std::vector<uint8_t> patch(900);
  vision::cut_grey_patch(prepared, centre, 30, patch.data());
  EXPECT_EQ(patch[15 * 30 + 15], 255);  // centre of the patch is the crate
  EXPECT_EQ(patch[0], 0);               // its corner is outside the (30x22) crate
  int white = 0;
  for (uint8_t v : patch) white += v > 128;
  EXPECT_NEAR(white, boxes[1].box.area(), 60);
}

