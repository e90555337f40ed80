// Shard arithmetic: the n shards of a batch are disjoint, contiguous, cover
// every seed once, in order, and differ in size by at most one game.
#include <gtest/gtest.h>

#include <set>

#include "run/eval.h"

namespace star::run {
namespace {

TEST(EvalShard, ParsesIOverN) {
  auto s = parse_shard("3/8");
  ASSERT_TRUE(s) << s.message();
  EXPECT_EQ(s->index, 3);
  EXPECT_EQ(s->count, 8);
  EXPECT_TRUE(parse_shard("1/1"));
}

TEST(EvalShard, RefusesBadText) {
  for (const char* bad : {"3", "0/4", "5/4", "-1/4", "1/0", "a/b", "1/2/3", "/2", "2/", " 1/2", "1.5/2"}) {
    auto s = parse_shard(bad);
    EXPECT_FALSE(s) << bad;
    EXPECT_NE(s.message().find("--shard"), std::string::npos) << s.message();
    EXPECT_NE(s.message().find("expected"), std::string::npos) << s.message();
  }
  EXPECT_NE(parse_shard("0/4").message().find("1-based"), std::string::npos);
}

TEST(EvalShard, DisjointCoveringBalancedForManySizes) {
  const uint64_t seed = 1000;
  for (int games = 1; games <= 40; ++games) {
    for (int n = 1; n <= std::min(games, 13); ++n) {
      std::set<uint64_t> seen;
      uint64_t expect_next = seed;
      int smallest = games, largest = 0;
      for (int i = 1; i <= n; ++i) {
        auto r = shard_range(seed, games, Shard{i, n});
        ASSERT_TRUE(r) << games << " " << i << "/" << n << ": " << r.message();
        // Contiguous and in shard order: each starts where the previous ended.
        EXPECT_EQ(r->first, expect_next) << games << " " << i << "/" << n;
        expect_next = r->first + r->count;
        for (int k = 0; k < r->count; ++k) EXPECT_TRUE(seen.insert(r->first + k).second) << "seed twice";
        smallest = std::min(smallest, r->count);
        largest = std::max(largest, r->count);
      }
      EXPECT_EQ(static_cast<int>(seen.size()), games) << games << "/" << n;
      EXPECT_EQ(*seen.begin(), seed);
      EXPECT_EQ(*seen.rbegin(), seed + games - 1);
      EXPECT_LE(largest - smallest, 1) << games << "/" << n;
    }
  }
}

TEST(EvalShard, UnevenSplitOfTenIntoThree) {
  // 10 = 4 + 3 + 3: the first shard takes the extra game.
  auto a = shard_range(1, 10, {1, 3}), b = shard_range(1, 10, {2, 3}), c = shard_range(1, 10, {3, 3});
  ASSERT_TRUE(a && b && c);
  EXPECT_EQ(a->first, 1u);
  EXPECT_EQ(a->count, 4);
  EXPECT_EQ(b->first, 5u);
  EXPECT_EQ(b->count, 3);
  EXPECT_EQ(c->first, 8u);
  EXPECT_EQ(c->count, 3);
}

TEST(EvalShard, RefusesMoreShardsThanGames) {
  auto r = shard_range(1, 3, {1, 4});
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("expected n <= --games"), std::string::npos) << r.message();
  EXPECT_FALSE(shard_range(1, 0, {1, 1}));
}

TEST(EvalMode, ParsesNames) {
  EXPECT_EQ(parse_mode("virtual").value(), Timing::Measured);
  EXPECT_EQ(parse_mode("fixed").value(), Timing::Fixed);
  EXPECT_EQ(parse_mode("realtime").value(), Timing::Realtime);
  auto bad = parse_mode("fast");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.message().find("'fast'"), std::string::npos);
  EXPECT_EQ(mode_name(Timing::Fixed), "fixed");
}

}  // namespace
}  // namespace star::run
