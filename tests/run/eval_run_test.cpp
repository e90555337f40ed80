// Batch evaluation: results do not depend on --jobs (oracle, fixed latency),
// come in seed order, and two shards merged report what one run reports.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/hash.h"
#include "run/eval.h"

namespace star::run {
namespace {

// A pixel agent for tests: it presses jump when a hash of the frame's pixels
// says so, for a hold the hash also picks. Different levels show different
// pixels, so every seed plays differently, and the same frames give the same keys.
class HashJumper final : public FrameAgent {
 public:
  std::string name() const override { return "hash"; }
  void reset() override {}
  AgentDecision step(const Frame& f) override {
    uint64_t h = 1469598103934665603ull;
    for (int y = 0; y < f.image.height; y += 4) h = fnv1a(f.image.row(y), static_cast<size_t>(f.image.width) * 3, h);
    AgentDecision d;
    if (h % 9 == 0) d.press(Key::Jump, 0.05 + static_cast<double>((h >> 8) % 12) * 0.025);
    return d;
  }
};

PlayerFactory factory_for(const std::string& player) {
  if (player == "hash")
    return [] {
      EvalPlayer p;
      p.agent = std::make_unique<HashJumper>();
      return Result<EvalPlayer>(std::move(p));
    };
  auto f = make_player_factory(player, "rooftop");
  EXPECT_TRUE(f) << f.message();
  return f.value();
}

// Wall-clock figures differ from run to run by nature; everything else must not.
Json without_wall_clock(Json j) {
  for (const char* k : {"agent_ms_median", "agent_ms_p99", "agent_ms_mean", "stage_ms_median", "stage_ms_p99"}) j.erase(k);
  return j;
}

EvalOptions options(const std::string& player, uint64_t first, int count, int jobs) {
  EvalOptions o;
  o.player = player;
  o.seeds = {first, count};
  o.jobs = jobs;
  o.timing = Timing::Fixed;
  o.latency_s = 0.008;
  o.max_seconds = player == "planner" || player == "oracle" ? 12 : 20;  // game seconds: keeps the long-lived players' games short
  return o;
}

std::vector<GameRecord> play_batch(const EvalOptions& o, std::vector<uint64_t>* order = nullptr) {
  auto r = run_eval(o, factory_for(o.player), [&](const GameRecord& g) {
    if (order) order->push_back(g.seed);
    return Status::ok();
  });
  EXPECT_TRUE(r) << r.message();
  return r ? r.value() : std::vector<GameRecord>{};
}

void expect_same(const std::vector<GameRecord>& a, const std::vector<GameRecord>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i)
    EXPECT_EQ(without_wall_clock(to_json(a[i])).dump(), without_wall_clock(to_json(b[i])).dump()) << "game " << i;
}

TEST(Eval, PlannerJobsTwoEqualsJobsOne) {
  auto one = play_batch(options("planner", 40, 4, 1));
  auto two = play_batch(options("planner", 40, 4, 2));
  expect_same(one, two);
  ASSERT_EQ(one.size(), 4u);
  EXPECT_EQ(one[0].mode, "truth");
  EXPECT_FALSE(one[0].has_agent);
  for (const auto& r : one) EXPECT_GT(r.distance_m, 0);
}

// The oracle is the STAR-RT agent on ground-truth perception: an agent, run in
// fixed latency like the pixel agent, and as repeatable.
TEST(Eval, OracleIsTheAgentOnTruthAndJobsTwoEqualsJobsOne) {
  auto one = play_batch(options("oracle", 40, 4, 1));
  auto two = play_batch(options("oracle", 40, 4, 2));
  expect_same(one, two);
  ASSERT_EQ(one.size(), 4u);
  EXPECT_EQ(one[0].mode, "fixed");
  EXPECT_TRUE(one[0].has_agent);
  for (const auto& r : one) EXPECT_GT(r.distance_m, 0);
}

TEST(Eval, FixedLatencyJobsTwoEqualsJobsOneAndKeepsSeedOrder) {
  std::vector<uint64_t> order;
  auto one = play_batch(options("hash", 7, 6, 1));
  auto three = play_batch(options("hash", 7, 6, 3), &order);
  expect_same(one, three);
  ASSERT_EQ(order.size(), 6u);
  for (size_t i = 0; i < order.size(); ++i) EXPECT_EQ(order[i], 7 + i);
  for (size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].seed, 7 + i);
    EXPECT_EQ(one[i].mode, "fixed");
    EXPECT_DOUBLE_EQ(one[i].latency_ms, 8);
    EXPECT_TRUE(one[i].has_agent);
    EXPECT_GT(one[i].agent_steps, 0);
    EXPECT_FALSE(one[i].press_ms.empty());  // the rhythm jumps every second
  }
  // Different seeds make different levels: not every game ends the same way.
  bool differ = false;
  for (const auto& r : one) differ |= r.distance_m != one[0].distance_m;
  EXPECT_TRUE(differ);
}

TEST(Eval, LatencyChangesTheOutcome) {
  // The fixed charge is really applied: a huge latency delays every press.
  auto fast = options("hash", 3, 3, 1);
  auto slow = fast;
  slow.latency_s = 0.4;
  auto a = play_batch(fast), b = play_batch(slow);
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 3u);
  bool differ = false;
  for (size_t i = 0; i < a.size(); ++i) differ |= a[i].frames != b[i].frames || a[i].agent_steps != b[i].agent_steps;
  EXPECT_TRUE(differ);
}

Json report_stats(const std::vector<std::vector<GameRecord>>& parts, const std::string& tag) {
  const auto dir = std::filesystem::temp_directory_path() / ("star_eval_test_" + tag);
  std::filesystem::create_directories(dir);
  std::vector<std::string> files;
  for (size_t i = 0; i < parts.size(); ++i) {
    files.push_back((dir / ("part" + std::to_string(i) + ".jsonl")).string());
    std::ofstream f(files.back());
    for (const auto& r : parts[i]) f << to_json(r).dump() << "\n";
  }
  auto loaded = load_results(files);
  EXPECT_TRUE(loaded) << loaded.message();
  EXPECT_TRUE(loaded->skipped.empty());
  auto rep = build_report(loaded.value(), ReportOptions{});
  EXPECT_TRUE(rep) << rep.message();
  std::filesystem::remove_all(dir);
  Json j = rep.value();
  j.erase("files");
  j.erase("timing");  // wall clock
  j["summary"].erase("agent_ms_median");
  j["summary"].erase("agent_ms_p99");
  j["summary"].erase("agent_ms_p99_worst_game");
  return j;
}

TEST(Eval, TwoShardsOfTenMergedReportLikeOneRunOfTwenty) {
  for (const std::string player : {"hash", "scripted", "planner"}) {
    auto whole = options(player, 100, 20, 2);
    if (player == "planner") whole.max_seconds = 6;
    std::vector<std::vector<GameRecord>> shards;
    for (int i = 1; i <= 2; ++i) {
      auto o = whole;
      o.seeds = shard_range(100, 20, {i, 2}).value();
      o.jobs = 1;
      shards.push_back(play_batch(o));
    }
    // Shard files given in either order merge to the same report.
    Json merged = report_stats(shards, player + "_shards");
    Json reversed = report_stats({shards[1], shards[0]}, player + "_rev");
    Json single = report_stats({play_batch(whole)}, player + "_one");
    EXPECT_EQ(merged.dump(), single.dump()) << player;
    EXPECT_EQ(reversed.dump(), single.dump()) << player;
    EXPECT_EQ(single["summary"]["games"], 20) << player;
    EXPECT_EQ(single["summary"]["seed_first"], 100) << player;
    EXPECT_EQ(single["summary"]["seed_last"], 119) << player;
  }
}

TEST(Eval, OnRecordFailureStopsTheBatch) {
  auto o = options("scripted", 1, 5, 1);
  auto f = make_player_factory("scripted", "rooftop");
  int calls = 0;
  auto r = run_eval(o, f.value(), [&](const GameRecord&) {
    return ++calls == 2 ? Status::error("disk full") : Status::ok();
  });
  ASSERT_FALSE(r);
  EXPECT_EQ(r.message(), "disk full");
  EXPECT_EQ(calls, 2);
}

TEST(Eval, RefusesBadInputs) {
  auto f = make_player_factory("scripted", "rooftop");
  auto o = options("scripted", 1, 2, 0);
  auto r = run_eval(o, f.value());
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("--jobs"), std::string::npos);
  auto bad = make_player_factory("nobody", "rooftop");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.message().find("'nobody'"), std::string::npos);
  o.jobs = 1;
  o.game = "no-such-game";
  EXPECT_FALSE(run_eval(o, f.value()));
}

// The speed figure of an eval's perception tally scores the scene speed the
// program plays with (as perceive's speed_agent_px_s). The unicorn's is the
// estimator's running speed plus the camera's pull; the estimator alone, scored
// against the screen's scroll, is within 50 px/s on 24% of these frames, the
// scene speed on 67%.
TEST(Eval, TheSpeedTallyScoresTheSpeedTheProgramPlaysWith) {
  EvalOptions o;
  o.game = "unicorn";
  o.player = "star-rt";
  o.seeds = {1, 1};
  o.timing = Timing::Fixed;
  o.latency_s = 1.0 / 60;
  o.max_seconds = 20;
  auto f = make_player_factory("star-rt", "unicorn");
  ASSERT_TRUE(f) << f.message();
  auto r = run_eval(o, f.value());
  ASSERT_TRUE(r) << r.message();
  ASSERT_EQ(r->size(), 1u);
  const PerceptionTally& t = r->front().perception;
  ASSERT_GT(t.speed_n, 600);
  EXPECT_GT(static_cast<double>(t.speed_within_50) / t.speed_n, 0.5) << t.speed_within_50 << " of " << t.speed_n;
}

}  // namespace
}  // namespace star::run
