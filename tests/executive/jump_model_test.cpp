// The jump model fit recovers known parameters from synthetic logged jumps.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/rng.h"
#include "executive/jump_model.h"
#include "primitive_fixture.h"

using namespace star::executive;

namespace {
using star::executive::testing::rooftop_like_model;

std::vector<JumpSample> synthetic(const JumpModel& m, int n, double noise_px, uint64_t seed) {
  star::Rng rng(seed);
  const double tick = 1.0 / 60;
  std::vector<JumpSample> out;
  for (int i = 0; i < n; ++i) {
    JumpSample s;
    s.press_s = tick * rng.range(1, 30);
    s.speed_px_s = rng.uniform(200, 1800);
    // Holds last whole ticks in a game: a limit cuts at the last whole tick below it.
    const double limit = std::min(m.press_cap_s, m.limit_s_per_px_s * s.speed_px_s);
    const double hold_ticks =
        s.press_s <= limit ? s.press_s : std::max(1.0, std::floor(limit / tick + 1e-6)) * tick;
    for (int k = 0; k < 60; ++k) {
      const double t = k * tick;
      const double y = m.height(t, hold_ticks) + (k ? noise_px * rng.normal() : 0);
      s.ty.emplace_back(t, y);
      if (y < -40) break;
    }
    out.push_back(s);
  }
  return out;
}
}  // namespace

TEST(JumpFit, RecoversKnownParameters) {
  const JumpModel t = rooftop_like_model();
  auto fit = fit_jump_model(synthetic(t, 300, 0.0, 3), 1.0 / 60, "synthetic");
  ASSERT_TRUE(fit.is_ok()) << fit.message();
  const JumpModel& m = *fit;
  EXPECT_NEAR(m.gravity_px_s2, 2400, 24);
  EXPECT_NEAR(m.rise_px_s, 600, 6);
  EXPECT_NEAR(m.early_rise_px_s, 390, 4);
  EXPECT_NEAR(m.early_s, 0.08, 1.0 / 60);
  EXPECT_NEAR(m.max_fall_px_s, 600, 6);
  EXPECT_NEAR(m.press_cap_s, 0.35, 1.0 / 60);
  EXPECT_NEAR(m.limit_s_per_px_s, 1.0 / 4000, 0.1 / 4000);
  EXPECT_LT(m.rms_px, 3.0) << m.to_json().dump();
  EXPECT_EQ(m.jumps, 300);
  // The paper's relations: apex grows with the hold, and with speed at a full press.
  EXPECT_GT(m.height_vs_press[1], 0);
  EXPECT_GT(m.height_vs_speed[1], 0);
}

TEST(JumpFit, ToleratesSmallNoise) {
  auto fit = fit_jump_model(synthetic(rooftop_like_model(), 300, 0.05, 5), 1.0 / 60, "synthetic");
  ASSERT_TRUE(fit.is_ok()) << fit.message();
  EXPECT_NEAR(fit->gravity_px_s2, 2400, 100);
  EXPECT_NEAR(fit->rise_px_s, 600, 20);
}

TEST(JumpFit, RefusesTooFewJumps) {
  auto fit = fit_jump_model(synthetic(rooftop_like_model(), 3, 0, 1), 1.0 / 60, "x");
  ASSERT_FALSE(fit.is_ok());
  EXPECT_EQ(fit.message(), "jump fit: 3 jumps (expected >= 5)");
}

TEST(JumpModelFile, RoundTripsAndNamesBadFields) {
  namespace fs = std::filesystem;
  const std::string path = (fs::temp_directory_path() / "star_jump_model_test.json").string();
  JumpModel m = rooftop_like_model();
  m.game = "rooftop";
  ASSERT_TRUE(save_jump_model(m, path).is_ok());
  auto back = load_jump_model(path);
  ASSERT_TRUE(back.is_ok()) << back.message();
  EXPECT_DOUBLE_EQ(back->gravity_px_s2, 2400);
  EXPECT_DOUBLE_EQ(back->limit_s_per_px_s, 1.0 / 4000);
  EXPECT_EQ(back->game, "rooftop");
  std::ofstream(path) << R"({"gravity_px_s2": -3})";
  EXPECT_EQ(load_jump_model(path).message(), path + ": 'gravity_px_s2' is -3.000000 (expected > 0)");
  std::ofstream(path) << "{not json";
  EXPECT_EQ(load_jump_model(path).message(), path + ": not valid JSON (expected a jump model)");
  auto j = m.to_json();
  j["press_cap_s"] = 0.5;
  EXPECT_EQ(jump_model_from_json(j, "m").message(), "m: 'press_cap_s' is 0.500000 (expected <= 0.35)");
  fs::remove(path);
  EXPECT_NE(load_jump_model(path).message().find("cannot open"), std::string::npos);
}
