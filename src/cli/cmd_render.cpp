// star-rt render: steps a game (optionally with a held-jump rhythm) and
// writes one frame as PNG. --scene draws a hand-built rooftop scene instead.
#include <algorithm>
#include <iterator>
#include <memory>

#include "cli/command.h"
#include "core/hash.h"
#include "core/image_io.h"
#include "games/game.h"
#include "games/ground_truth.h"
#include "games/rooftop/render.h"
#include "games/rooftop/rooftop.h"
#include "run/collect.h"

namespace {
struct Options {
  std::string game = "rooftop";
  uint64_t seed = 1;
  int64_t ticks = 0;
  std::string out;
  int jump_every = 0;  // ticks; 0 = never jump
  std::string scene;
  bool oracle = false;  // the ground-truth oracle plays instead of the rhythm
  std::string until;    // stop at the first tick showing this (rooftop only)
  bool json = false;
};

// Docs frames from real play: does this World show `what` now?
bool shows(const star::rooftop::World& w, const std::string& what) {
  using namespace star::rooftop;
  const Runner& r = w.runner;
  for (const Building& b : w.buildings) {
    if (!b.exists) continue;
    const bool on_screen = b.x < w.cam_x + kViewW - 60 && b.x + b.w > w.cam_x + 60;
    if (what == "hallway" && b.type == BuildingType::Hallway && b.index > 0 && r.x > b.x + 140 && r.x < b.x + b.w - 200) return true;
    if (what == "crane" && b.type == BuildingType::Crane && on_screen && b.x > w.cam_x + 150) return true;
    if (what == "collapse" && b.type == BuildingType::Collapse && b.collapsing && b.sink > 12 && on_screen) return true;
  }
  if (what == "bomb") return w.bomb.active && w.bomb.landed && w.bomb.x > w.cam_x + 120 && w.bomb.x < w.cam_x + kViewW - 60;
  if (what == "speed") return r.vx >= 795 && !r.on_floor && w.n_particles == 0;
  if (what == "over") return w.over && w.over_t > 0.5;
  return false;
}

star::Status run_render(const Options& o) {
  using namespace star;
  if (o.out.empty()) return Status::error("--out: empty (expected a .png path)");
  if (o.ticks < 0) return Status::error("--ticks: " + std::to_string(o.ticks) + " (expected >= 0)");
  if (o.jump_every < 0) return Status::error("--jump-every: " + std::to_string(o.jump_every) + " (expected >= 0 ticks)");
  auto made = make_game(o.game);
  if (!made) return made.status();
  Game& g = **made;
  Json j;
  if (!o.scene.empty()) {
    auto* rt = dynamic_cast<rooftop::Rooftop*>(&g);
    if (rt == nullptr) return Status::error("--scene: only for --game rooftop, got '" + o.game + "'");
    if (!rooftop::build_scene(o.scene, rt->mutable_world()))
      return Status::error("--scene: '" + o.scene + "' (expected one of: " + rooftop::kSceneNames + ")");
    j["scene"] = o.scene;
  } else {
    auto* rt = dynamic_cast<rooftop::Rooftop*>(&g);
    static const char* kEvents[] = {"hallway", "crane", "collapse", "bomb", "speed", "over"};
    if (!o.until.empty() && (rt == nullptr || std::find(std::begin(kEvents), std::end(kEvents), o.until) == std::end(kEvents)))
      return Status::error("--until: '" + o.until + "' (expected, for rooftop: hallway, crane, collapse, bomb, speed, over)");
    if (o.oracle && o.game != "rooftop" && o.game != "unicorn")
      return Status::error("--oracle: no oracle plays '" + o.game + "' (expected --game rooftop or unicorn)");
    g.reset(o.seed);
    auto oracle = run::make_truth_player(o.game, true);
    oracle->reset();
    GroundTruth truth;
    // Hold jump for the first part of every period: a crude runner's rhythm.
    const int64_t hold = o.jump_every > 0 ? std::max<int64_t>(1, std::min<int64_t>(20, o.jump_every / 2)) : 0;
    bool found = o.until.empty();
    for (int64_t t = 0; t < o.ticks; ++t) {
      KeySet k;
      if (o.oracle) {
        g.truth(truth);
        k = oracle->act(truth, static_cast<double>(t) * g.tick_seconds());
      } else if (o.jump_every > 0 && t % o.jump_every < hold) {
        k.set(Key::Jump, true);
      }
      g.step(k);
      if (!o.until.empty() && shows(rt->world(), o.until)) { found = true; break; }
    }
    if (!found) return Status::error("--until " + o.until + ": not seen in " + std::to_string(o.ticks) + " ticks (expected a longer --ticks or another --seed)");
    j["seed"] = o.seed;
  }
  RgbImage img(g.frame_width(), g.frame_height());
  g.render(img.view());
  if (Status s = write_png(o.out, img.view()); !s) return s;
  j["out"] = o.out;
  j["ticks"] = g.ticks();
  j["score"] = g.score();
  j["over"] = g.over();
  j["cause"] = g.cause();
  j["frame_fnv"] = hex64(fnv1a(img.pixels.data(), img.pixels.size()));
  cli::print_result(j, o.json);
  return Status::ok();
}

void reg(CLI::App& root, star::cli::Action& run) {
  auto opt = std::make_shared<Options>();
  auto* cmd = root.add_subcommand("render", "step a game and write one frame as PNG");
  cmd->add_option("--game", opt->game, "game name (see `star-rt games`)");
  cmd->add_option("--seed", opt->seed, "level seed");
  cmd->add_option("--ticks", opt->ticks, "ticks (1/60 s) to step before the frame");
  cmd->add_option("--out", opt->out, "PNG file to write")->required();
  cmd->add_option("--jump-every", opt->jump_every, "hold jump at the start of every K ticks (0: never)");
  cmd->add_option("--scene", opt->scene, "draw a hand-built rooftop scene instead of playing")->group("");  // hidden
  cmd->add_flag("--oracle", opt->oracle, "the ground-truth oracle plays (rooftop, unicorn)");
  cmd->add_option("--until", opt->until, "stop at the first tick showing: hallway, crane, collapse, bomb, speed, over");
  cmd->add_flag("--json", opt->json, "machine-readable output");
  cmd->callback([&run, opt] { run = [opt] { return run_render(*opt); }; });
}
STAR_REGISTER_COMMAND("render", reg);
}  // namespace
