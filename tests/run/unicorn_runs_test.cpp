// eval splits a unicorn game into its three wishes (runs): each run's score
// and cause, the runs adding up to the game's score, and the runs surviving
// the JSON line.
#include <gtest/gtest.h>

#include "games/unicorn/unicorn.h"
#include "run/eval.h"
#include "run/results.h"

namespace star::run {
namespace {

// Holds nothing: the unicorn runs off the first platform's end in every wish.
class IdlePlayer : public TruthPlayer {
 public:
  std::string_view name() const override { return "idle"; }
  KeySet act(const GroundTruth&, double) override { return KeySet(); }
};

GameRecord play_idle(double max_seconds) {
  unicorn::Unicorn g;
  EvalPlayer p;
  p.truth = std::make_unique<IdlePlayer>();
  EvalOptions o;
  o.game = "unicorn";
  o.player = "idle";
  o.max_seconds = max_seconds;
  return play_one(g, p, 7, o);
}

TEST(UnicornRuns, ThreeWishesEachWithScoreAndCause) {
  GameRecord r = play_idle(600);
  ASSERT_FALSE(r.truncated);
  ASSERT_EQ(r.runs.size(), 3u);
  double sum = 0;
  for (const auto& u : r.runs) {
    EXPECT_GT(u.score, 0);
    EXPECT_GT(u.seconds, 1.0);
    EXPECT_TRUE(u.cause == "fall" || u.cause == "wall") << u.cause;
    sum += u.score;
  }
  EXPECT_NEAR(sum, r.score, 1e-6);
  EXPECT_EQ(r.runs.back().cause, r.cause);
  // Each wish is timed from its own start, not from the game's: the three
  // together are shorter than the game (the death pauses between them).
  EXPECT_LT(r.runs[0].seconds + r.runs[1].seconds + r.runs[2].seconds, r.game_seconds - 2.0);
}

TEST(UnicornRuns, CutInTheFirstWishIsOneTruncatedRun) {
  GameRecord r = play_idle(1.0);
  ASSERT_TRUE(r.truncated);
  ASSERT_EQ(r.runs.size(), 1u);
  EXPECT_EQ(r.runs[0].cause, "truncated");
  EXPECT_NEAR(r.runs[0].score, r.score, 1e-6);
}

TEST(UnicornRuns, RunsSurviveTheJsonLineAndTheSummary) {
  GameRecord r = play_idle(600);
  auto back = record_from_json(to_json(r));
  ASSERT_TRUE(back) << back.status().message();
  ASSERT_EQ(back.value().runs.size(), r.runs.size());
  for (size_t i = 0; i < r.runs.size(); ++i) {
    EXPECT_DOUBLE_EQ(back.value().runs[i].score, r.runs[i].score);
    EXPECT_EQ(back.value().runs[i].cause, r.runs[i].cause);
  }
  Json s = summarize({r});
  EXPECT_EQ(s["runs"].get<int>(), 3);
  double best = 0;
  for (const auto& u : r.runs) best = std::max(best, u.score);
  EXPECT_DOUBLE_EQ(s["run_score_max"].get<double>(), best);
  EXPECT_DOUBLE_EQ(s["score_max"].get<double>(), r.score);
}

}  // namespace
}  // namespace star::run
