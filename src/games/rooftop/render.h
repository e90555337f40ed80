// The look of `rooftop`: palette indices (Particle::shade uses them), the
// cosmetic schedules the simulation may want to agree with (the jet's shake),
// and hand-built scenes shared by tests, the benchmark and `star-rt render`.
#pragma once
#include <cstdint>
#include <string_view>

#include "games/rooftop/world.h"

namespace star::rooftop {

// The six greys of the fact sheet (section 4), as canvas indices.
enum Shade : uint8_t {
  kWhite = 0,   // #ffffff  doves, glass, flash, HUD text
  kSky = 1,     // #b0b0bf  sky, also the foreground facades
  kFar = 2,     // #868696  far city, robots, mothership
  kMid = 3,     // #646a7d  midground city, jet
  kProp = 4,    // #4d4d59  roof props, roof caps
  kDark = 5,    // #35353d  runner, window panes, hall interior, girders
};
inline constexpr int kShades = 6;
// RGB of each Shade.
inline constexpr uint8_t kShadeRgb[kShades][3] = {
    {0xff, 0xff, 0xff}, {0xb0, 0xb0, 0xbf}, {0x86, 0x86, 0x96},
    {0x64, 0x6a, 0x7d}, {0x4d, 0x4d, 0x59}, {0x35, 0x35, 0x3d}};

inline constexpr int kJetW = 256, kJetH = 128;  // the fly-by jet (drawn from World::jet)

// Hand-built scenes (not from play) for tests, benchmarks and docs:
// "start", "hallway", "bomb", "speed", "crane", "collapse", "gameover".
// Returns false for an unknown name.
bool build_scene(std::string_view name, World& w);
inline constexpr const char* kSceneNames = "start, hallway, bomb, speed, crane, collapse, gameover";

}  // namespace star::rooftop
