// Results files: round trip, malformed and truncated lines reported with their
// line number and skipped, duplicate seeds and mixed players refused, the
// statistics checked against plain recomputations.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numeric>

#include "run/progress.h"
#include "run/results.h"

namespace star::run {
namespace {

GameRecord record(uint64_t seed, double distance, std::string cause = "fall") {
  GameRecord r;
  r.seed = seed;
  r.game = "rooftop";
  r.player = "star-rt";
  r.mode = "fixed";
  r.latency_ms = 8;
  r.score = distance;
  r.distance_m = distance;
  r.frames = static_cast<int64_t>(distance * 6);
  r.game_seconds = r.frames / 60.0;
  r.cause = cause;
  r.press_ms = {50 + seed % 7 * 16.6667, 116.667};
  r.obstacle_hits = static_cast<int64_t>(seed % 4);
  r.has_agent = true;
  r.agent_steps = r.frames;
  r.agent_ms_median = 1.0 + seed % 3;
  r.agent_ms_p99 = 4.0 + seed % 5;
  r.agent_ms_mean = 1.5;
  r.stage_ms_median = {{"lines", 0.2}, {"total", 1.0 + seed % 3}, {"prep", 0.1}};
  r.stage_ms_p99 = {{"lines", 0.5}, {"total", 4.0 + seed % 5}, {"prep", 0.3}};
  return r;
}

class TempDir {
 public:
  explicit TempDir(const std::string& tag) : dir_(std::filesystem::temp_directory_path() / ("star_results_" + tag)) {
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  ~TempDir() { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) const {
    auto p = (dir_ / name).string();
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

 private:
  std::filesystem::path dir_;
};

std::string line(const GameRecord& r) { return to_json(r).dump() + "\n"; }

TEST(Results, RoundTripKeepsEveryField) {
  GameRecord r = record(12, 345.5);
  r.has_perception = true;
  r.perception.init({"runner", "crate", "bomb", "other"});
  r.perception.present = {10, 4, 1, 0};
  r.perception.found = {9, 3, 1, 0};
  r.perception.false_positives = {0, 2, 0, 0};
  r.perception.frames = 10;
  r.perception.add_speed_error(-12);
  r.perception.add_speed_error(75);
  auto back = record_from_json(Json::parse(to_json(r).dump()));
  ASSERT_TRUE(back) << back.message();
  EXPECT_EQ(to_json(back.value()).dump(), to_json(r).dump());
}

TEST(Results, MalformedAndTruncatedLinesAreReportedWithTheirLineAndSkipped) {
  TempDir t("malformed");
  Json missing = to_json(record(3, 30));
  missing.erase("distance_m");
  Json wrong = to_json(record(4, 40));
  wrong["frames"] = "many";
  std::string partial = line(record(6, 60));
  partial = partial.substr(0, partial.size() / 2);  // a run killed mid-write: no newline
  const std::string text = line(record(1, 10)) + "{\"seed\": 2, \"game\": \n" + missing.dump() + "\n\n" +
                           wrong.dump() + "\n" + line(record(5, 50)) + partial;
  auto path = t.write("r.jsonl", text);
  auto l = load_results({path});
  ASSERT_TRUE(l) << l.message();
  ASSERT_EQ(l->records.size(), 2u);
  EXPECT_EQ(l->records[0].seed, 1u);
  EXPECT_EQ(l->records[1].seed, 5u);
  ASSERT_EQ(l->skipped.size(), 4u);
  EXPECT_EQ(l->skipped[0].line, 2);
  EXPECT_EQ(l->skipped[1].line, 3);
  EXPECT_EQ(l->skipped[2].line, 5);  // line 4 is blank: nothing lost
  EXPECT_EQ(l->skipped[3].line, 7);
  EXPECT_EQ(l->skipped[0].to_string().rfind(path + ":2: not valid JSON", 0), 0u) << l->skipped[0].to_string();
  EXPECT_NE(l->skipped[1].message.find("'distance_m' missing"), std::string::npos) << l->skipped[1].message;
  EXPECT_NE(l->skipped[2].message.find("'frames': \"many\" (expected an integer >= 0)"), std::string::npos)
      << l->skipped[2].message;
  EXPECT_NE(l->skipped[3].message.find("truncated line"), std::string::npos) << l->skipped[3].message;
}

TEST(Results, DuplicateSeedsAcrossFilesAreRefused) {
  TempDir t("dup");
  auto a = t.write("a.jsonl", line(record(1, 10)) + line(record(2, 20)));
  auto b = t.write("b.jsonl", line(record(3, 30)) + line(record(2, 21)));
  auto l = load_results({a, b});
  ASSERT_FALSE(l);
  EXPECT_NE(l.message().find("duplicate seed 2 at " + b + ":2 (first at " + a + ":2"), std::string::npos) << l.message();
}

TEST(Results, MixedPlayersAndMissingFilesAreRefused) {
  TempDir t("mixed");
  GameRecord o = record(2, 20);
  o.player = "oracle";
  auto a = t.write("a.jsonl", line(record(1, 10)) + line(o));
  auto l = load_results({a});
  ASSERT_FALSE(l);
  EXPECT_NE(l.message().find("player 'oracle'"), std::string::npos) << l.message();
  auto m = load_results({t.write("x", "") + ".missing"});
  ASSERT_FALSE(m);
  EXPECT_NE(m.message().find("cannot open"), std::string::npos);
  auto e = load_results({t.write("empty.jsonl", "garbage\n")});
  ASSERT_FALSE(e);
  EXPECT_NE(e.message().find("no valid lines"), std::string::npos) << e.message();
}

// Shards are disjoint seed ranges of one batch: read from two files in any
// order, they give the very report of the one file holding all games.
TEST(Results, TwoShardsMergeIntoTheReportOfOneRun) {
  TempDir t("shards");
  std::string all, first, second;
  for (uint64_t s = 1; s <= 20; ++s) {
    GameRecord r = record(s, 50.0 + 13.0 * s, s % 4 ? "fall" : "wall");
    r.has_perception = true;
    r.perception.init({"runner", "crate", "bomb", "other"});
    r.perception.present = {10, static_cast<int64_t>(s % 3), 1, 0};
    r.perception.found = {static_cast<int64_t>(s % 10), 0, 1, 0};
    r.perception.false_positives = {1, 2, static_cast<int64_t>(s % 2), 0};
    r.perception.frames = 10;
    r.perception.add_speed_error(-30.0 * (s % 5));
    all += line(r);
    (s <= 10 ? first : second) += line(r);
  }
  auto one = load_results({t.write("all.jsonl", all)});
  auto two = load_results({t.write("s2.jsonl", second), t.write("s1.jsonl", first)});
  ASSERT_TRUE(one) << one.message();
  ASSERT_TRUE(two) << two.message();
  auto a = build_report(one.value(), ReportOptions{});
  auto b = build_report(two.value(), ReportOptions{});
  ASSERT_TRUE(a && b);
  EXPECT_EQ((*a)["files"].size(), 1u);
  EXPECT_EQ((*b)["files"].size(), 2u);
  a->erase("files");
  b->erase("files");
  EXPECT_EQ(a->dump(), b->dump());
  EXPECT_EQ((*a)["summary"]["games"], 20);
  EXPECT_EQ((*a)["detection"]["frames"], 200);
  // A different split is still the same batch; a shard missing a game is not.
  auto three = load_results({t.write("x.jsonl", second + first)});
  ASSERT_TRUE(three);
  auto c = build_report(three.value(), ReportOptions{});
  c->erase("files");
  EXPECT_EQ(a->dump(), c->dump());
  auto short_one = load_results({t.write("y.jsonl", first.substr(0, first.rfind('{'))), t.write("z.jsonl", second)});
  ASSERT_TRUE(short_one);
  auto d = build_report(short_one.value(), ReportOptions{});
  d->erase("files");
  EXPECT_NE(a->dump(), d->dump());
  EXPECT_EQ((*d)["summary"]["games"], 19);
}

TEST(Results, MedianAndPercentileMatchPlainDefinitions) {
  EXPECT_DOUBLE_EQ(median_of({3, 1, 2}), 2);
  EXPECT_DOUBLE_EQ(median_of({4, 1, 3, 2}), 2.5);
  EXPECT_DOUBLE_EQ(median_of({}), 0);
  std::vector<double> v(200);
  std::iota(v.begin(), v.end(), 1);  // 1..200
  std::reverse(v.begin(), v.end());
  EXPECT_DOUBLE_EQ(percentile_of(v, 0.99), 198);  // nearest rank of 0.99 * 199 = 197.01 -> index 197
  EXPECT_DOUBLE_EQ(percentile_of(v, 0), 1);
  EXPECT_DOUBLE_EQ(percentile_of(v, 1), 200);
}

TEST(Results, ReportStatisticsMatchARecomputation) {
  std::vector<GameRecord> rs;
  for (uint64_t s = 1; s <= 9; ++s) rs.push_back(record(s, 100.0 * s * s, s % 3 ? "fall" : "wall"));
  rs[4].cause = "truncated";
  rs[4].truncated = true;
  LoadedRecords l;
  l.records = rs;
  l.files = {"x.jsonl"};
  auto rep = build_report(l, ReportOptions{});
  ASSERT_TRUE(rep) << rep.message();
  const Json& s = (*rep)["summary"];
  double sum = 0;
  for (auto& r : rs) sum += r.distance_m;
  EXPECT_DOUBLE_EQ(s["distance_mean_m"].get<double>(), sum / 9);
  EXPECT_DOUBLE_EQ(s["distance_median_m"].get<double>(), 2500);
  EXPECT_DOUBLE_EQ(s["distance_min_m"].get<double>(), 100);
  EXPECT_DOUBLE_EQ(s["distance_max_m"].get<double>(), 8100);
  EXPECT_EQ(s["causes"]["fall"], 5);
  EXPECT_EQ(s["causes"]["wall"], 3);
  EXPECT_EQ(s["causes"]["truncated"], 1);
  EXPECT_EQ(s["truncated"], 1);
  // Obstacle hits (seed % 4 each): per game, and per km of those games.
  double hits = 0;
  for (auto& r : rs) hits += static_cast<double>(r.obstacle_hits);
  EXPECT_DOUBLE_EQ(s["obstacle_hits_mean"].get<double>(), hits / 9);
  EXPECT_DOUBLE_EQ(s["obstacle_hits_per_km"].get<double>(), hits / (sum / 1000));
  // Histogram: every game in exactly one bin, edges evenly spaced by a 1-2-5 width.
  const Json& h = (*rep)["distance_hist"];
  int64_t n = 0;
  for (auto& c : h["counts"]) n += c.get<int64_t>();
  EXPECT_EQ(n, 9);
  EXPECT_DOUBLE_EQ(h["edges"][1].get<double>() - h["edges"][0].get<double>(), 500);
  EXPECT_GT(h["edges"].back().get<double>(), 8100);
  // Presses pooled over games.
  EXPECT_EQ((*rep)["press"]["n"], 18);
  EXPECT_EQ((*rep)["press"]["reference_ms"]["humans"], 180);
  // Causes sorted by count.
  EXPECT_EQ((*rep)["causes"][0]["cause"], "fall");
  // Table 1 in the paper's order, total last, then the runner's own measure.
  const Json& t = (*rep)["timing"];
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[0]["stage"], "prep");
  EXPECT_EQ(t[1]["stage"], "lines");
  EXPECT_EQ(t[2]["stage"], "total");
  std::vector<double> p99;
  for (auto& r : rs) p99.push_back(r.stage_ms_p99.at("total"));
  EXPECT_DOUBLE_EQ(t[2]["p99_ms"].get<double>(), median_of(p99));
  EXPECT_FALSE(rep->contains("detection"));
  EXPECT_FALSE(rep->contains("jump_model"));
}

TEST(Results, PerceptionTalliesSumOverGames) {
  std::vector<GameRecord> rs;
  for (uint64_t s = 1; s <= 3; ++s) {
    GameRecord r = record(s, 100);
    r.has_perception = true;
    r.perception.init({"runner", "crate", "other"});
    r.perception.present = {10, 2, 0};
    r.perception.found = {static_cast<int64_t>(7 + s), 1, 0};
    r.perception.false_positives = {0, static_cast<int64_t>(s), 0};
    r.perception.frames = 10;
    for (double e : {-300.0, -45.0, 5.0, 60.0}) r.perception.add_speed_error(e);
    rs.push_back(r);
  }
  LoadedRecords l;
  l.records = rs;
  auto rep = build_report(l, ReportOptions{});
  ASSERT_TRUE(rep) << rep.message();
  const Json& d = (*rep)["detection"];
  EXPECT_EQ(d["frames"], 30);
  ASSERT_EQ(d["classes"].size(), 2u);  // "other" never present nor reported
  EXPECT_EQ(d["classes"][0]["found"], 8 + 9 + 10);
  EXPECT_DOUBLE_EQ(d["classes"][0]["rate"].get<double>(), 27.0 / 30);
  EXPECT_DOUBLE_EQ(d["classes"][1]["false_positives_per_frame"].get<double>(), 6.0 / 30);
  const Json& e = (*rep)["speed_error"];
  EXPECT_EQ(e["n"], 12);
  EXPECT_EQ(e["below_range"], 3);
  EXPECT_DOUBLE_EQ(e["within_50_share"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(e["mean_abs_px_s"].get<double>(), (300 + 45 + 5 + 60) / 4.0);
  // -45 px/s falls in the bin [-50, -40): index (−45 + 200) / 10 = 15.
  EXPECT_EQ(e["counts"][15], 3);
  EXPECT_EQ(e["counts"][26], 3);  // 60 -> [60, 70)
}

TEST(Results, JumpModelSectionWhenTheModelExists) {
  LoadedRecords l;
  l.records = {record(1, 10)};
  ReportOptions o;
  o.jump_model_path = std::string(STAR_SOURCE_DIR) + "/data/models/rooftop/jump_model.json";
  if (!std::filesystem::exists(o.jump_model_path)) GTEST_SKIP() << "no committed jump model";
  auto rep = build_report(l, o);
  ASSERT_TRUE(rep) << rep.message();
  const Json& jm = (*rep)["jump_model"];
  EXPECT_GT(jm["params"]["gravity_px_s2"].get<double>(), 0);
  const Json& apex = jm["apex_curve"]["model_apex_px"];
  // A longer hold never jumps lower.
  for (size_t i = 1; i < apex.size(); ++i) EXPECT_GE(apex[i].get<double>() + 1e-9, apex[i - 1].get<double>());
  ASSERT_TRUE(jm.contains("samples"));
  EXPECT_EQ(jm["samples"]["apex_px"].size(), jm["params"]["jumps"].get<size_t>());
  o.jump_model_path = "/nonexistent/jump_model.json";
  EXPECT_FALSE(build_report(l, o)->contains("jump_model"));
}

TEST(Progress, LineShowsDoneMeanAndEta) {
  std::string s = ProgressBar::line(5, 20, 1234.4, 10.0);
  EXPECT_NE(s.find("5/20 games"), std::string::npos) << s;
  EXPECT_NE(s.find("mean 1234 m"), std::string::npos) << s;
  EXPECT_NE(s.find("ETA 30s"), std::string::npos) << s;
  EXPECT_NE(ProgressBar::line(5, 20, 86715, 10.0, "points").find("mean 86715 points"), std::string::npos);
  EXPECT_NE(ProgressBar::line(1, 100, 0, 90).find("ETA 2h28m"), std::string::npos);
  EXPECT_EQ(ProgressBar::line(0, 3, 0, 0).find("ETA ?") != std::string::npos, true);
  // Not a terminal (a pipe or a file in tests): a short batch prints nothing ...
  std::FILE* f = std::tmpfile();
  {
    ProgressBar bar(3, true, f);
    bar.add(5);
    bar.add(7);
    bar.add(9);
    bar.finish();
  }
  EXPECT_EQ(std::ftell(f), 0);
  // ... a long one a whole line every log_every_s, none for the last game.
  {
    ProgressBar bar(3, true, f, 0.0);
    bar.add(5);
    bar.add(7);
    bar.add(9);
    bar.finish();
  }
  std::rewind(f);
  char text[512] = {};
  const size_t n = std::fread(text, 1, sizeof text - 1, f);
  EXPECT_NE(std::string(text, n).find("1/3 games, mean 5 m"), std::string::npos) << text;
  EXPECT_NE(std::string(text, n).find("2/3 games, mean 6 m"), std::string::npos) << text;
  EXPECT_EQ(std::string(text, n).find("3/3"), std::string::npos) << text;
  EXPECT_EQ(std::count(text, text + n, '\n'), 2);
  EXPECT_EQ(std::string(text, n).find('\r'), std::string::npos);
  // Asked to be quiet: nothing.
  std::FILE* g = std::tmpfile();
  ProgressBar quiet(3, false, g, 0.0);
  EXPECT_FALSE(quiet.active());
  quiet.add(5);
  EXPECT_EQ(std::ftell(g), 0);
  std::fclose(g);
  std::fclose(f);
}

}  // namespace
}  // namespace star::run
