// The patch file round trip and the by-seed split. The file format lives in
// star_tools, which test_run does not link; its one source file depends only on
// core, so it is compiled in here.
#include <gtest/gtest.h>

#include "../../src/tools/patch_dataset.cpp"  // NOLINT: see above

using namespace star;

TEST(CollectDataset, WriteReadRoundTripAndSplitBySeed) {
  vision::PatchSet s;
  s.patch_size = 30;
  for (int i = 0; i < 50; ++i) {
    s.labels.push_back(static_cast<uint8_t>(i % 4));
    s.groups.push_back(static_cast<uint32_t>(i / 5));  // 10 seeds
    for (int j = 0; j < 900; ++j) s.pixels.push_back(static_cast<uint8_t>(i + j));
  }
  const std::string dir = ::testing::TempDir() + "/star_collect_ds";
  ASSERT_TRUE(tools::write_patch_dataset(dir, s, 4, Json{{"game", "test"}}).is_ok());
  auto back = tools::read_patch_dataset(dir);
  ASSERT_TRUE(back.is_ok()) << back.message();
  EXPECT_EQ(back->labels, s.labels);
  EXPECT_EQ(back->groups, s.groups);
  EXPECT_EQ(back->pixels, s.pixels);
  vision::PatchSet tr, he;
  tools::split_by_group(s, 0.3, 1, tr, he);
  EXPECT_EQ(tr.size() + he.size(), s.size());
  EXPECT_GT(he.size(), 0u);
  EXPECT_GT(tr.size(), 0u);
  for (uint32_t g : he.groups)
    for (uint32_t h : tr.groups) EXPECT_NE(g, h);  // no seed on both sides
  EXPECT_FALSE(tools::read_patch_dataset(dir + "/missing").is_ok());
}
