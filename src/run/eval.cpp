#include "run/eval.h"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <map>
#include <mutex>
#include <thread>

#include "agent/star_rt.h"
#include "games/ground_truth.h"
#include "run/collect.h"
#include "run/oracle.h"
#include "run/perceive.h"
#include "run/scripted.h"
#include "run/truth_vision.h"
#include "run/unicorn_oracle.h"

namespace star::run {

// ---- shards ------------------------------------------------------------------------

Result<Shard> parse_shard(std::string_view text) {
  const std::string shown = "--shard: '" + std::string(text) + "'";
  auto slash = text.find('/');
  if (slash == std::string_view::npos) return Status::error(shown + " (expected i/n, e.g. 2/8)");
  auto parse = [](std::string_view s, int& out) {
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc() && p == s.data() + s.size() && !s.empty();
  };
  Shard sh;
  if (!parse(text.substr(0, slash), sh.index) || !parse(text.substr(slash + 1), sh.count))
    return Status::error(shown + " (expected i/n with whole numbers, e.g. 2/8)");
  if (sh.count < 1) return Status::error(shown + " (expected n >= 1)");
  if (sh.index < 1 || sh.index > sh.count)
    return Status::error(shown + " (expected 1 <= i <= " + std::to_string(sh.count) + "; i is 1-based)");
  return sh;
}

Result<SeedRange> shard_range(uint64_t seed, int games, Shard s) {
  if (games < 1) return Status::error("--games: " + std::to_string(games) + " (expected >= 1)");
  if (s.count < 1 || s.index < 1 || s.index > s.count)
    return Status::error("--shard: " + std::to_string(s.index) + "/" + std::to_string(s.count) +
                         " (expected 1 <= i <= n)");
  if (games < s.count)
    return Status::error("--shard: " + std::to_string(s.count) + " shards of " + std::to_string(games) +
                         " games leave some shards empty (expected n <= --games)");
  const int base = games / s.count, extra = games % s.count, k = s.index - 1;
  SeedRange r;
  r.first = seed + static_cast<uint64_t>(k) * base + std::min(k, extra);
  r.count = base + (k < extra ? 1 : 0);
  return r;
}

// ---- modes -----------------------------------------------------------------------

std::string mode_name(Timing t) {
  switch (t) {
    case Timing::Measured: return "virtual";
    case Timing::Fixed: return "fixed";
    case Timing::Realtime: return "realtime";
  }
  return "?";
}

Result<Timing> parse_mode(const std::string& name) {
  if (name == "virtual") return Timing::Measured;
  if (name == "fixed") return Timing::Fixed;
  if (name == "realtime") return Timing::Realtime;
  return Status::error("--mode: '" + name + "' (expected virtual, fixed or realtime)");
}

// ---- players ---------------------------------------------------------------------

namespace {

// Presses jump to a fixed rhythm of game time, whatever the pixels show. A pixel
// agent in form only: it takes the runners' latency path, so it tests them.
class ScriptedFrameAgent final : public FrameAgent {
 public:
  std::string name() const override { return "scripted"; }
  void reset() override { next_press_s_ = o_.phase_s; }
  AgentDecision step(const Frame& frame) override {
    AgentDecision d;
    if (frame.time_s >= next_press_s_) {
      d.press(Key::Jump, o_.hold_s);
      while (next_press_s_ <= frame.time_s) next_press_s_ += o_.period_s;
    }
    return d;
  }

 private:
  ScriptedOptions o_;
  double next_press_s_ = 0.5;
};

// Scores StarRt's detections and scroll-speed estimate against the truth of the
// frame it saw, by the criteria of `star-rt perceive` (run/perceive.h).
class StarRtProbe {
 public:
  void operator()(const Game& game, const Frame& frame, const FrameAgent& agent, PerceptionTally& tally) {
    const auto* star = dynamic_cast<const agent::StarRt*>(&agent);
    if (!star) return;
    const auto& clf = star->classifier();
    const int k = static_cast<int>(clf.class_names().size()), other = clf.other_class();
    if (counts_.present.size() != static_cast<size_t>(k)) counts_ = PerceiveCounts(k);
    std::fill(counts_.present.begin(), counts_.present.end(), 0);
    std::fill(counts_.found.begin(), counts_.found.end(), 0);
    std::fill(counts_.false_positives.begin(), counts_.false_positives.end(), 0);
    counts_.frames = 0;
    const vision::FramePrep prep(star->config().vision.prep);
    game.truth(truth_);
    prepared_label_boxes(truth_, prep, frame.image, other, boxes_);
    score_frame(boxes_, star->vision_output().detections, prep.params().output, other, counts_);
    if (tally.present.size() != static_cast<size_t>(k)) return;
    for (int i = 0; i < k; ++i) {
      tally.present[i] += counts_.present[i];
      tally.found[i] += counts_.found[i];
      tally.false_positives[i] += counts_.false_positives[i];
    }
    tally.frames += counts_.frames;
    // Speed: the scene speed the program plays with (the notepad's; perceive's
    // speed_agent_px_s), prepared px/s back to frame px/s, both leftward. The
    // unicorn's adds the camera's pull to the estimator's running speed, so the
    // estimator alone would be scored against a scroll it does not measure.
    const auto& scene = star->executive_memory().notepad.scene;
    if (scene.speed_valid) {
      const double sx = (prep.to_prepared({100, 0}, frame.image).x - prep.to_prepared({0, 0}, frame.image).x) / 100.0;
      if (sx > 0) tally.add_speed_error(scene.speed_px_s / sx - truth_.scroll_speed);
    }
  }

 private:
  PerceiveCounts counts_{0};
  GroundTruth truth_;
  std::vector<LabelBox> boxes_;
};

// Hands the runner an agent whose last_timings() is null. run_agent_episode
// (run/agent_runner.cpp) iterates `agent.last_timings().items()`, the items of
// a temporary that is gone before the loop body runs, which crashes for any
// agent that reports timings; with a null object the loop has nothing to do.
// play_one reads the real agent's timings itself. Harmless once that is fixed.
class TimingsShield final : public FrameAgent {
 public:
  explicit TimingsShield(FrameAgent& inner) : inner_(inner) {}
  std::string name() const override { return inner_.name(); }
  void reset() override { inner_.reset(); }
  AgentDecision step(const Frame& frame) override { return inner_.step(frame); }
  Json last_timings() const override { return Json(); }

 private:
  FrameAgent& inner_;
};

}  // namespace

Result<PlayerFactory> make_player_factory(const std::string& player, const std::string& game,
                                          const std::string& data_dir) {
  if (player == "oracle" || player.rfind("oracle:", 0) == 0) {
    // oracle:PARTS: only those parts of perception from the truth (truth_vision.h).
    auto parts = parse_truth_parts(player == "oracle" ? "all" : player.substr(7));
    if (!parts) return Status::error("--player " + player + ": " + parts.status().message());
    return PlayerFactory([game, data_dir, parts = parts.value()]() -> Result<EvalPlayer> {
      auto a = make_oracle_star_rt(game, data_dir, parts);
      if (!a) return a.status();
      EvalPlayer p;
      OracleStarRt* raw = a.value().get();
      p.bind_game = [raw](const Game& g) { raw->bind(g); };
      p.agent = std::move(a.value());
      return p;
    });
  }
  if (player == "planner") {
    if (game != "rooftop" && game != "unicorn")
      return Status::error("--player planner: game '" + game + "' (expected rooftop or unicorn)");
    return PlayerFactory([game]() -> Result<EvalPlayer> {
      EvalPlayer p;
      if (game == "unicorn") p.truth = std::make_unique<UnicornOracle>();
      else p.truth = std::make_unique<RooftopOracle>();
      return p;
    });
  }
  if (player == "scripted")
    return PlayerFactory([]() -> Result<EvalPlayer> {
      EvalPlayer p;
      p.agent = std::make_unique<ScriptedFrameAgent>();
      return p;
    });
  if (player == "star-rt")
    return PlayerFactory([game, data_dir]() -> Result<EvalPlayer> {
      agent::StarRtConfig c;
      c.game = game;
      c.data_dir = data_dir;
      auto a = agent::make_star_rt(c);
      if (!a) return a.status();
      EvalPlayer p;
      p.perception_classes = a.value()->classifier().class_names();
      p.agent = std::move(a.value());
      p.probe = StarRtProbe();
      return p;
    });
  return Status::error("--player: '" + player + "' (expected star-rt, oracle, oracle:PARTS, planner or scripted)");
}

// ---- one game --------------------------------------------------------------------

namespace {

// Splits a game into its runs (unicorn's wishes) from what the Game shows: a
// run ends where cause() turns non-empty before the game is over (the game
// clears it when the next run starts). Called at least once a second of game
// time, since a death shows for a second or more before the next run.
class RunSplitter {
 public:
  void observe(const Game& g) {
    const bool ended = !g.cause().empty();
    if (ended && !in_death_ && !g.over()) {
      const double total = g.score();
      runs_.push_back({total - scored_, g.cause(), seconds(g) - start_s_});
      scored_ = total;
    }
    if (!ended && in_death_) start_s_ = seconds(g);
    in_death_ = ended;
  }
  // The last run (ended by the game's end or the cut); games that gave a
  // single run and have no wishes get none.
  std::vector<RunRecord> finish(const Game& g, double score, const std::string& cause) {
    const bool several = !runs_.empty() || g.name() == "unicorn";
    if (!several) return {};
    // The final death (or the cut) may come after the last observe.
    if (!in_death_ || g.over()) runs_.push_back({score - scored_, cause, seconds(g) - start_s_});
    return std::move(runs_);
  }

 private:
  static double seconds(const Game& g) { return static_cast<double>(g.ticks()) * g.tick_seconds(); }
  std::vector<RunRecord> runs_;
  double scored_ = 0, start_s_ = 0;
  bool in_death_ = false;
};

// A truth player that also lets the splitter watch the game before each tick.
class SplitTruthPlayer : public TruthPlayer {
 public:
  SplitTruthPlayer(TruthPlayer& inner, const Game& game, RunSplitter& split)
      : inner_(inner), game_(game), split_(split) {}
  std::string_view name() const override { return inner_.name(); }
  void reset() override { inner_.reset(); }
  KeySet act(const GroundTruth& truth, double game_time) override {
    split_.observe(game_);
    return inner_.act(truth, game_time);
  }

 private:
  TruthPlayer& inner_;
  const Game& game_;
  RunSplitter& split_;
};

// The game's count of obstacles run into, read once the game is over.
int64_t obstacle_hits(const Game& game) {
  GroundTruth t;
  game.truth(t);
  return t.obstacle_hits;
}

}  // namespace

GameRecord play_one(Game& game, EvalPlayer& player, uint64_t seed, const EvalOptions& o) {
  GameRecord r;
  r.game = o.game;
  r.player = o.player;
  if (player.truth) {
    EpisodeOptions eo;
    eo.seed = seed;
    eo.max_seconds = o.max_seconds;
    RunSplitter split;
    SplitTruthPlayer watched(*player.truth, game, split);
    EpisodeResult e = run_truth_episode(game, watched, eo);
    r.mode = "truth";
    r.seed = e.seed;
    r.score = e.score;
    r.distance_m = e.distance_m;
    r.frames = e.frames;
    r.game_seconds = e.game_seconds;
    r.cause = e.truncated ? "truncated" : e.cause;
    r.truncated = e.truncated;
    r.press_ms = std::move(e.press_ms);
    r.runs = split.finish(game, r.score, r.cause);
    r.obstacle_hits = obstacle_hits(game);
    return r;
  }
  FrameAgent& agent = *player.agent;
  if (player.bind_game) player.bind_game(game);
  AgentRunOptions ao;
  ao.seed = seed;
  ao.timing = o.timing;
  ao.fixed_latency_s = o.latency_s;
  ao.max_seconds = o.max_seconds;
  // Per-stage samples of every step, for each stage's median and p99.
  std::map<std::string, std::vector<double>> stages;
  const bool probing = static_cast<bool>(player.probe);
  if (probing) r.perception.init(player.perception_classes);
  RunSplitter split;
  ao.on_frame = [&](const Game& g, const Frame& f, const AgentDecision&) {
    split.observe(g);
    const Json timings = agent.last_timings();  // kept: items() of a temporary would dangle
    for (auto& [k, v] : timings.items())
      if (v.is_number()) stages[k].push_back(v.get<double>());
    if (probing) player.probe(g, f, agent, r.perception);
  };
  TimingsShield shielded(agent);
  AgentRunResult a = run_agent_episode(game, shielded, ao);
  const EpisodeResult& e = a.episode;
  r.mode = mode_name(o.timing);
  if (o.timing == Timing::Fixed) r.latency_ms = o.latency_s * 1000;
  r.seed = seed;
  r.score = e.score;
  r.distance_m = e.distance_m;
  r.frames = e.frames;
  r.game_seconds = e.game_seconds;
  r.cause = e.truncated ? "truncated" : e.cause;
  r.truncated = e.truncated;
  r.press_ms = e.press_ms;
  r.runs = split.finish(game, r.score, r.cause);
  r.obstacle_hits = obstacle_hits(game);
  r.has_agent = true;
  r.agent_steps = a.agent_steps;
  r.agent_ms_median = a.agent_ms_median;
  r.agent_ms_p99 = a.agent_ms_p99;
  r.agent_ms_mean = a.agent_ms_mean;
  for (auto& [k, v] : stages) {
    r.stage_ms_median[k] = median_of(v);
    r.stage_ms_p99[k] = percentile_of(std::move(v), 0.99);
  }
  r.has_perception = probing && r.perception.frames > 0;
  return r;
}

// ---- the batch ---------------------------------------------------------------------

Result<std::vector<GameRecord>> run_eval(const EvalOptions& o, const PlayerFactory& factory,
                                         const std::function<Status(const GameRecord&)>& on_record,
                                         const std::function<void(const GameRecord&)>& on_done) {
  if (o.seeds.count < 1) return Status::error("--games: " + std::to_string(o.seeds.count) + " (expected >= 1)");
  if (o.jobs < 1) return Status::error("--jobs: " + std::to_string(o.jobs) + " (expected >= 1)");
  if (!(o.max_seconds > 0)) return Status::error("--max-minutes: must be > 0");
  if (o.timing == Timing::Fixed && !(o.latency_s >= 0))
    return Status::error("--latency-ms: " + std::to_string(o.latency_s * 1000) + " (expected >= 0)");
  // One game and player for the first worker, made here so that a bad game
  // name or a missing model fails before any thread starts.
  auto game0 = make_game(o.game);
  if (!game0) return game0.status();
  auto player0 = factory();
  if (!player0) return player0.status();

  const int n = o.seeds.count, jobs = std::min(o.jobs, n);
  std::vector<GameRecord> records(n);
  std::vector<char> finished(n, 0);
  std::atomic<int> next{0};
  std::atomic<bool> stop{false};
  std::mutex mu;
  int flushed = 0;  // records [0, flushed) went to on_record
  Status failure;

  auto worker = [&](std::unique_ptr<Game> game, EvalPlayer player) {
    for (int i; !stop && (i = next.fetch_add(1)) < n;) {
      GameRecord r = play_one(*game, player, o.seeds.first + static_cast<uint64_t>(i), o);
      std::lock_guard<std::mutex> lock(mu);
      records[i] = std::move(r);
      finished[i] = 1;
      if (on_done) on_done(records[i]);
      while (flushed < n && finished[flushed] && failure) {
        if (on_record) {
          Status s = on_record(records[flushed]);
          if (!s) {
            failure = s;
            stop = true;
            break;
          }
        }
        ++flushed;
      }
    }
  };

  std::vector<std::thread> threads;
  std::vector<std::pair<std::unique_ptr<Game>, EvalPlayer>> extra;
  for (int j = 1; j < jobs; ++j) {
    auto g = make_game(o.game);
    if (!g) return g.status();
    auto p = factory();
    if (!p) return p.status();
    extra.emplace_back(std::move(g.value()), std::move(p.value()));
  }
  for (auto& [g, p] : extra) threads.emplace_back(worker, std::move(g), std::move(p));
  worker(std::move(game0.value()), std::move(player0.value()));
  for (auto& t : threads) t.join();
  if (!failure) return failure;
  return records;
}

}  // namespace star::run
