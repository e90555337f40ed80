// star-rt train jumps --game rooftop: learns the jump model from logged jumps,
// writes data/models/<game>/jump_model.json (+ .samples.csv) and plots the
// trajectories and the fit (tools/plot_jumps.py) to docs/jump-model.png.
#include <cstdlib>
#include <memory>

#include <algorithm>
#include <fstream>

#include "cli/command.h"
#include "core/rng.h"
#include "games/ground_truth.h"
#include "games/unicorn/unicorn.h"
#include "tools/train_jumps.h"

namespace {

// ---- unicorn: logged jumps on one endless flat slab ---------------------------
// Heights are world px, which are frame px at the camera's closest zoom; the
// camera pulls back as the speed rises, so the full-press apex in frame px
// against the frame speed (height_vs_speed) is fitted from the same jumps: the
// planner scales the model's heights by it. Presses stay within the rise (the
// float that follows a longer hold is not a parabola); longer holds are logged
// apart to measure the float's fall speed.
struct UnicornJumps {
  star::tools::TrainJumpsResult fit;
  double float_fall_px_s = 0;  // median fall speed while a long press floats, world px/s
  int float_jumps = 0;
};

void unicorn_flat(star::unicorn::World& w, double speed) {
  using namespace star::unicorn;
  for (auto& p : w.platforms) p.exists = false;
  for (auto& s : w.stars) s.exists = false;
  for (auto& f : w.fairies) f.exists = false;
  Platform& p = w.platforms[0];
  p.exists = true;
  p.kind = PlatformKind::Slab;
  p.s.n = 2;
  p.s.one_way = false;
  p.s.x[0] = static_cast<float>(w.body.x - 600);
  p.s.x[1] = static_cast<float>(w.body.x + 1e7);
  p.s.top[0] = p.s.top[1] = 300;
  p.s.bottom[0] = p.s.bottom[1] = 500;
  w.gen_x = 1e12;  // nothing more is generated
  w.body.y = 300;
  w.body.vy = 0;
  w.body.on_ground = true;
  w.body.jumps = 0;
  w.body.jump_t = w.body.hold_t = -1;
  w.body.speed = speed;
}

star::Result<UnicornJumps> train_unicorn_jumps(const star::tools::TrainJumpsDef& def) {
  using namespace star;
  if (def.jumps < 5) return Status::error("train jumps: --jumps " + std::to_string(def.jumps) + " (expected >= 5)");
  unicorn::Unicorn game;
  game.reset(def.seed);
  Rng rng(def.seed * 7919 + 1);
  GroundTruth truth;
  UnicornJumps out;
  const double tick = game.tick_seconds();
  const int rise_ticks = 18;  // presses up to 0.3 s: the cap is found as the longest hold
  std::vector<double> sx, sy, float_vy;
  auto one = [&](double speed, int press_ticks, bool log_float) -> Status {
    if (game.over() || game.world().dead) game.reset(def.seed + rng.range(1, 1 << 20));
    unicorn_flat(game.mutable_world(), speed);
    for (int k = 0; k < 30; ++k) {
      game.step(KeySet{});
      game.mutable_world().body.speed = speed;
    }
    game.truth(truth);
    executive::JumpSample s;
    s.press_s = press_ticks * tick;
    s.speed_px_s = truth.scroll_speed;
    const double scale = truth.scale;
    s.ty.emplace_back(0.0, 0.0);
    double apex = 0, prev_y = game.world().body.y;
    for (int k = 1; k <= 240; ++k) {
      game.step(k <= press_ticks ? KeySet::of(Key::Jump) : KeySet{});
      game.mutable_world().body.speed = speed;
      const auto& b = game.world().body;
      const double h = 300 - b.y;
      apex = std::max(apex, h);
      s.ty.emplace_back(k * tick, h);
      // The float: held, past the rise, falling.
      if (log_float && k <= press_ticks && k * tick > 0.45 && b.y > prev_y) float_vy.push_back((b.y - prev_y) / tick);
      prev_y = b.y;
      if (b.on_ground && k > 1) break;
    }
    if (game.world().dead) return Status::error("train jumps: the unicorn died on flat ground");
    if (log_float) return Status::ok();
    if (press_ticks >= rise_ticks) { sx.push_back(truth.scroll_speed); sy.push_back(apex * scale); }
    out.fit.samples.push_back(std::move(s));
    return Status::ok();
  };
  for (int j = 0; j < def.jumps; ++j) {
    const double speed = rng.uniform(unicorn::physics::kStartSpeed, unicorn::physics::kMaxSpeed);
    // A third at the full rise, so that the apex against the speed has many points.
    const int press = rng.chance(0.33) ? rise_ticks : rng.range(1, rise_ticks);
    if (Status st = one(speed, press, false); !st) return st;
  }
  for (int j = 0; j < 20; ++j)
    if (Status st = one(rng.uniform(unicorn::physics::kStartSpeed, unicorn::physics::kMaxSpeed), rng.range(40, 90), true);
        !st)
      return st;
  out.float_jumps = 20;
  auto model = executive::fit_jump_model(out.fit.samples, tick, "unicorn");
  if (!model) return model.status();
  out.fit.model = *model;
  // Full-press apex (frame px) against the frame speed: the camera's zoom.
  if (sx.size() >= 2) {
    double mx = 0, my = 0, sxx = 0, sxy = 0;
    for (size_t i = 0; i < sx.size(); ++i) { mx += sx[i]; my += sy[i]; }
    mx /= sx.size();
    my /= sy.size();
    for (size_t i = 0; i < sx.size(); ++i) { sxx += (sx[i] - mx) * (sx[i] - mx); sxy += (sx[i] - mx) * (sy[i] - my); }
    const double b = sxx > 0 ? sxy / sxx : 0;
    out.fit.model.height_vs_speed[0] = my - b * mx;
    out.fit.model.height_vs_speed[1] = b;
  }
  if (!float_vy.empty()) {
    std::nth_element(float_vy.begin(), float_vy.begin() + float_vy.size() / 2, float_vy.end());
    out.float_fall_px_s = float_vy[float_vy.size() / 2];
  }
  return out;
}

struct Options {
  star::tools::TrainJumpsDef def;
  std::string out;
  std::string plot = "docs/jump-model.png";
  bool no_plot = false;
  bool json = false;
};

void reg(CLI::App& root, star::cli::Action& run) {
  auto* train = star::cli::group(root, "train", "train the learned parts (classifier, ICA basis, jump model)");
  auto opt = std::make_shared<Options>();
  auto* cmd = train->add_subcommand("jumps", "learn the jump model from logged jumps on flat ground");
  cmd->add_option("--game", opt->def.game, "game")->capture_default_str();
  cmd->add_option("--jumps", opt->def.jumps, "jumps to log")->capture_default_str();
  cmd->add_option("--seed", opt->def.seed, "seed of speeds and press durations")->capture_default_str();
  cmd->add_option("--out", opt->out, "model file (default data/models/<game>/jump_model.json)");
  cmd->add_option("--plot", opt->plot, "PNG of trajectories and fit")->capture_default_str();
  cmd->add_flag("--no-plot", opt->no_plot, "skip the plot");
  cmd->add_flag("--json", opt->json, "machine-readable output");
  cmd->callback([&run, opt] {
    run = [opt]() -> star::Status {
      star::Result<star::tools::TrainJumpsResult> r = star::Status::error("train jumps: no result");
      double float_fall = -1;
      if (opt->def.game == "unicorn") {
        auto u = train_unicorn_jumps(opt->def);
        if (!u) return u.status();
        float_fall = u->float_fall_px_s;
        r = std::move(u->fit);
      } else {
        r = star::tools::train_jumps(opt->def);
      }
      if (!r) return r.status();
      const std::string out = opt->out.empty() ? "data/models/" + opt->def.game + "/jump_model.json" : opt->out;
      star::Status s = star::executive::save_jump_model(r->model, out);
      if (!s) return s;
      std::string csv = out;
      if (csv.size() > 5 && csv.substr(csv.size() - 5) == ".json") csv.resize(csv.size() - 5);
      csv += ".samples.csv";
      if (!(s = star::tools::write_jump_samples_csv(r->samples, csv))) return s;
      if (!opt->no_plot) {
        // The system Python has matplotlib (Debian python3-matplotlib); a user's pyenv may not.
        const std::string py = std::system("test -x /usr/bin/python3") == 0 ? "/usr/bin/python3" : "python3";
        const std::string cmdline = py + " tools/plot_jumps.py '" + csv + "' '" + out + "' '" + opt->plot + "'";
        if (std::system(cmdline.c_str()) != 0)
          return star::Status::error("train jumps: plotting failed: " + cmdline + " (expected python3 with matplotlib)");
      }
      star::Json j = r->model.to_json();
      if (float_fall >= 0) j["float_fall_px_s"] = float_fall;  // unicorn: goes into unicorn.yaml's float_fall_px_s
      j["model"] = out;
      j["samples_csv"] = csv;
      if (!opt->no_plot) j["plot"] = opt->plot;
      star::cli::print_result(j, opt->json);
      return star::Status::ok();
    };
  });
}
STAR_REGISTER_COMMAND("train_jumps", reg);

}  // namespace
