// The procedurally drawn sprites of `rooftop`, built once on first use and
// read-only afterwards (the only cache the pure renderer keeps). All art is
// our own, drawn in code from the fact sheet's sizes (section 5), scaled to
// the Flash game's 480x160 logical view.
#pragma once
#include <array>
#include <cstdint>

#include "games/kit/bitmap.h"
#include "games/rooftop/render.h"

namespace star::rooftop {

// Runner frame layout (fact sheet section 5: 38 frames).
inline constexpr int kRunnerArt = 24;  // square frame, logical px
inline constexpr int kRunFrames = 16, kJumpFrames = 4, kFallFrames = 7, kStumbleFrames = 11;
inline constexpr int kRunFirst = 0, kJumpFirst = 16, kFallFirst = 20, kStumbleFirst = 27;
inline constexpr int kRunnerFrames = 38;
// Where the 12x14 hitbox sits inside a frame.
inline constexpr int kRunnerOffX = 4, kRunnerOffY = 10;

inline constexpr int kCrateArt = 14, kCrateKinds = 7;  // kinds 0-3 office set, 4-6 roof set
inline constexpr int kDoveArt = 8, kDoveFlapFrames = 4;
inline constexpr int kBombW = 20, kBombH = 40;
inline constexpr int kGibArt = 10, kGibFrames = 6;
inline constexpr int kRobotW = 120, kRobotH = 80, kRobotWalkFrames = 6, kRobotFireFrames = 6;
inline constexpr int kGirderW = 32;

struct Art {
  std::array<kit::Bitmap, kRunnerFrames> runner;
  std::array<kit::Bitmap, kCrateKinds> crates;
  std::array<kit::Bitmap, kDoveFlapFrames> dove_flap;
  kit::Bitmap dove_perched;
  kit::Bitmap bomb;
  std::array<kit::Bitmap, kGibFrames> gibs;
  std::array<kit::Bitmap, kRobotWalkFrames> robot_walk;
  std::array<kit::Bitmap, kRobotFireFrames> robot_fire;
  kit::Bitmap jet;          // kJetW x kJetH, nose to the left
  kit::Bitmap mothership;   // 240 x 40
  kit::Bitmap tower;        // 128 x 128
  kit::Bitmap far_city;     // repeating strip, transparent above the skyline
  kit::Bitmap mid_city;
  kit::Bitmap girder;       // kGirderW x kViewH lattice
  kit::Bitmap smoke[3];     // puffs of growing size
  // Roof props (decoration only).
  kit::Bitmap ac_unit, dish, skylight, roof_access, reservoir;
};

const Art& art();

// Builders, one per art file.
void build_runner_frames(Art& a);
void build_object_art(Art& a);   // crates, doves, bomb, gibs, props
void build_backdrop_art(Art& a); // robots, jet, mothership, tower, cities, girder, smoke

}  // namespace star::rooftop
