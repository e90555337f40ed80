// star-rt bench agent: times the whole StarRt step, stage by stage (the
// paper's Table 1 layout), on one thread over frames of real play (the play
// rhythm of `train basis`, every tick kept so the executive sees 60 Hz).
#include <algorithm>
#include <chrono>
#include <memory>
#include <vector>

#include "agent/star_rt.h"
#include "cli/command.h"
#include "core/stats.h"
#include "games/game.h"
#include "tools/train_basis.h"

namespace {
struct Options {
  std::string game = "rooftop";
  int frames = 600;
  uint64_t seed = 1000;
  std::string classifier, verifier;
  int cache_cell = 0;  // as StarRtConfig: the dense CNN shares overlapping patches' work itself
  bool no_priming = false;
  bool json = false;
};

star::Json summary(std::vector<double> v) {
  auto q = [&](double f) { return f == 0.5 ? star::median_of(v) : star::percentile_of(v, f); };
  double sum = 0;
  for (double x : v) sum += x;
  star::Json j;
  j["median_ms"] = q(0.5);
  j["p99_ms"] = q(0.99);
  j["mean_ms"] = v.empty() ? 0.0 : sum / static_cast<double>(v.size());
  return j;
}

star::Status run_bench(const Options& o) {
  using namespace star;
  if (o.frames < 1) return Status::error("--frames: " + std::to_string(o.frames) + " (expected >= 1)");
  if (o.cache_cell < 0) return Status::error("--cache-cell: " + std::to_string(o.cache_cell) + " (expected >= 0)");
  auto made = make_game(o.game);
  if (!made) return made.status();
  agent::StarRtConfig cfg;
  cfg.game = o.game;
  cfg.classifier_path = o.classifier;
  cfg.verifier_path = o.verifier;
  cfg.cache_cell_px = o.cache_cell;
  cfg.priming = !o.no_priming;
  auto built = agent::make_star_rt(cfg);
  if (!built) return built.status();
  agent::StarRt& a = **built;
  cfg = a.config();

  const char* names[] = {"prep", "foveate", "lines", "saliency", "maxima", "classify", "cluster", "executive", "total"};
  std::vector<double> ms[9];
  std::vector<double> step_ms;
  double patches = 0, classified = 0, maxima = 0, detections = 0, lines = 0;
  int64_t jumps = 0, failed = 0, frames = 0;
  std::string first_error;
  uint64_t current_seed = ~0ull;
  tools::PlayRhythm rhythm;
  rhythm.frame_every_ticks = 1;
  const int warmup = 3;  // the first steps allocate
  auto played = tools::play_frames(**made, o.seed, o.frames + warmup, rhythm,
                                   [&](const ImageView& img, uint64_t seed, int64_t tick) {
    if (seed != current_seed) {
      a.reset();
      current_seed = seed;
    }
    Frame f{img, static_cast<double>(tick) / 60.0, tick};
    const auto t0 = std::chrono::steady_clock::now();
    AgentDecision d = a.step(f);
    const auto t1 = std::chrono::steady_clock::now();
    if (frames++ < warmup) return;
    step_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    const auto& t = a.step_timings();
    const double v[] = {t.prep, t.foveate, t.lines, t.saliency, t.maxima, t.classify, t.cluster, t.executive, t.total};
    for (int i = 0; i < 9; ++i) ms[i].push_back(v[i]);
    patches += t.patches;
    classified += t.patches_classified;
    maxima += static_cast<double>(a.vision_output().maxima.size());
    detections += static_cast<double>(a.vision_output().detections.size());
    lines += static_cast<double>(a.vision_output().lines.size());
    for (int i = 0; i < d.n_events; ++i) jumps += d.events[i].key == Key::Jump && d.events[i].down;
    if (!a.last_status()) {
      ++failed;
      if (first_error.empty()) first_error = a.last_status().message();
    }
  });
  if (!played) return played.status();

  Json j;
  j["game"] = o.game;
  j["frames"] = o.frames;
  j["seeds"] = played.value();
  j["threads"] = 1;
  j["clock"] = "wall clock";
  j["classifier"] = cfg.classifier_path;
  j["verifier"] = cfg.verifier_path.empty() ? "none" : cfg.verifier_path;
  j["patch_cache_cell_px"] = o.cache_cell;
  j["priming"] = !o.no_priming;
  for (int i = 0; i < 9; ++i) j["stages"][names[i]] = summary(ms[i]);
  j["step"] = summary(step_ms);  // around step(), as a runner charges it
  const double n = static_cast<double>(o.frames);
  j["mean_per_frame"] = {{"maxima", maxima / n}, {"patches", patches / n}, {"patches_classified", classified / n},
                         {"detections", detections / n}, {"lines", lines / n}};
  j["jump_presses"] = jumps;
  j["failed_steps"] = failed;
  if (!first_error.empty()) j["first_error"] = first_error;
  cli::print_result(j, o.json);
  return Status::ok();
}

void reg(CLI::App& root, star::cli::Action& run) {
  auto opt = std::make_shared<Options>();
  auto* group = star::cli::group(root, "bench", "time the agent's parts");
  auto* cmd = group->add_subcommand("agent", "median and p99 time of each StarRt stage per frame, one thread");
  cmd->add_option("--game", opt->game, "game")->default_val("rooftop");
  cmd->add_option("--frames", opt->frames, "frames of real play timed")->default_val(opt->frames);
  cmd->add_option("--seed", opt->seed, "first game seed")->default_val(opt->seed);
  cmd->add_option("--classifier", opt->classifier, "patch CNN (default data/models/<game>/classifier.bin)");
  cmd->add_option("--verifier", opt->verifier,
                  "the refinement's verifier CNN (default data/models/<game>/verifier.bin if present; none: no verifier)");
  cmd->add_option("--cache-cell", opt->cache_cell, "classify patch centres in the same N-px cell once (0: off)")
      ->default_val(opt->cache_cell);
  cmd->add_flag("--no-priming", opt->no_priming, "ignore the vAE priming weights (to measure them)");
  cmd->add_flag("--json", opt->json, "machine-readable output");
  cmd->callback([&run, opt] { run = [opt] { return run_bench(*opt); }; });
}
STAR_REGISTER_COMMAND("bench_agent", reg);
}  // namespace
