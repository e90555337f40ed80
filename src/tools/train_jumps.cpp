#include "tools/train_jumps.h"

#include <fstream>

#include "core/rng.h"
#include "games/ground_truth.h"
#include "games/rooftop/physics.h"
#include "games/rooftop/rooftop.h"

namespace star::tools {

namespace {

constexpr double kRoofY = 200;  // world y of the flat roof

// One endless flat roof, no crates, no bomb: every jump lands where it took off.
void flat_world(rooftop::World& w, double vx) {
  using namespace rooftop;
  Building& b = w.buildings[0];
  b = Building{};
  b.exists = true;
  b.type = BuildingType::Roof;
  b.index = w.next_index + 1000;
  b.x = w.runner.x - 400;
  b.y = kRoofY;
  b.w = 1e8;
  w.buildings[1] = Building{};
  w.buildings[1].exists = false;
  w.buildings[1].index = b.index + 1;
  w.bomb = Bomb{};
  w.runner.y = kRoofY - physics::kHitH;
  w.runner.vy = 0;
  w.runner.vx = vx;
  w.runner.on_floor = true;
}

// Height of the runner's feet above the roof, frame px (camera and shake cancel).
double height_px(const GroundTruth& t, double roof_frame_y) { return roof_frame_y - (t.player_hitbox.y + t.player_hitbox.h); }

}  // namespace

Result<TrainJumpsResult> train_jumps(const TrainJumpsDef& def) {
  if (def.game != "rooftop")
    return Status::error("train jumps: game '" + def.game + "' (expected rooftop: the only game with a jump model trainer)");
  if (def.jumps < 5) return Status::error("train jumps: --jumps " + std::to_string(def.jumps) + " (expected >= 5)");
  rooftop::Rooftop game;
  game.reset(def.seed);
  Rng rng(def.seed * 7919 + 1);
  GroundTruth truth;
  TrainJumpsResult out;
  const double tick = game.tick_seconds();
  for (int j = 0; j < def.jumps; ++j) {
    const double vx = rng.uniform(def.min_speed, def.max_speed);
    const int press_ticks = rng.range(1, def.max_press_ticks);
    if (game.over()) game.reset(def.seed + j);
    flat_world(game.mutable_world(), vx);
    // Run with the key up until the camera has settled and the jump can start.
    for (int k = 0; k < 45; ++k) {
      game.step(KeySet{});
      game.mutable_world().runner.vx = vx;  // hold the sampled speed
    }
    game.truth(truth);
    executive::JumpSample s;
    s.press_s = press_ticks * tick;
    s.speed_px_s = truth.scroll_speed;
    s.ty.emplace_back(0.0, 0.0);
    for (int k = 1; k <= 150; ++k) {
      game.step(k <= press_ticks ? KeySet::of(Key::Jump) : KeySet{});
      game.truth(truth);
      // The camera and the shake move the roof on screen as much as the runner: measure against the roof,
      // drawn where the ground truth draws everything.
      const double roof_now = (kRoofY - truth.camera_y) * rooftop::kPixelScale + truth.shake_y;
      s.ty.emplace_back(k * tick, height_px(truth, roof_now));
      if (game.world().runner.on_floor && k > 1) break;
    }
    if (game.over()) return Status::error("train jumps: the runner died on flat ground (jump " + std::to_string(j) + ")");
    out.samples.push_back(std::move(s));
  }
  auto model = executive::fit_jump_model(out.samples, tick, def.game);
  if (!model) return model.status();
  out.model = *model;
  return out;
}

Status write_jump_samples_csv(const std::vector<executive::JumpSample>& samples, const std::string& path) {
  std::ofstream f(path);
  if (!f) return Status::error(path + ": cannot write the jump samples");
  f << "jump,t_s,height_px,key,speed_px_s,press_s\n";
  for (size_t j = 0; j < samples.size(); ++j)
    for (const auto& [t, y] : samples[j].ty)
      f << j << "," << t << "," << y << "," << (t < samples[j].press_s - 1e-9 ? 1 : 0) << "," << samples[j].speed_px_s
        << "," << samples[j].press_s << "\n";
  return f ? Status::ok() : Status::error(path + ": write failed");
}

}  // namespace star::tools
