// The whole state of a `unicorn` game, as one trivially copyable value: save
// and restore are a byte copy, and the per-frame path never allocates.
// World coordinates are pixels at the camera's closest zoom (scale 1), y down.
// The frame is 512x512 (the paper's window); the camera shows
// 512 / scale world pixels and pulls back (scale falls) as the speed rises.
// The simulation (sim.cpp, generation.cpp) owns every field; the renderer only reads.
#pragma once
#include <cstdint>
#include <type_traits>

#include "core/rng.h"
#include "games/unicorn/physics.h"

namespace star::unicorn {

inline constexpr int kFrameW = 512, kFrameH = 512;
inline constexpr int kWishes = 3;
inline constexpr int kMaxPlatforms = 10, kMaxStars = 12, kMaxFairies = 32;
inline constexpr int kMaxExplosions = 8, kMaxParticles = 256, kMaxDolphins = 6, kTrail = 40;

enum class PlatformKind : uint8_t { Slab, Arch, Ramp, StepUp, Ledge, Pillar };
enum class Cause : uint8_t { None, Fall, Wall, Star };

struct Platform {
  bool exists = false;
  PlatformKind kind = PlatformKind::Slab;
  uint32_t art_seed = 0;  // rock strata and grass tufts: drawn, never solid
  physics::Surface s;     // top and bottom edges, world px
};

struct Star {
  bool exists = false;
  bool broken = false;    // dashed through: it explodes and no longer kills
  bool passed = false;    // left behind unbroken (the chain of stars was reset)
  double x = 0, y = 0;    // world centre
  double phase = 0;       // cosmetic shimmer
};

struct Fairy {
  bool exists = false;
  bool taken = false;
  bool passed = false;    // left behind untaken (the chain of fairies was reset)
  double x = 0, y = 0;    // world centre (it bobs around this, cosmetic)
  double phase = 0;
};

struct Explosion {
  bool active = false;
  bool big = false;       // the unicorn's own (a death)
  bool carried = false;   // a dashed star's: carried along with the unicorn at first
  double x = 0, y = 0;    // world centre; drifts with vx
  double vx = 0;
  double age = 0;         // seconds
};

enum class ParticleKind : uint8_t { Sparkle, Debris, Chrome };

struct Particle {
  ParticleKind kind = ParticleKind::Sparkle;
  float x = 0, y = 0, vx = 0, vy = 0, ay = 0;  // world px, px/s, px/s^2
  float life = 0, max_life = 1;                // seconds
  uint8_t colour = 0;                          // palette index
  uint8_t size = 1;
};

struct Dolphin {
  bool active = false;
  float x = 0;            // screen x of the leap's start (frame px)
  float t = 0;            // seconds into the leap
  float dur = 1.2f;       // leap length, seconds
  float height = 120;     // frame px above the bottom
  float dx = 260;         // frame px covered by a leap
};

struct Popup {
  double age = 10;        // seconds shown; hidden after kPopupSeconds
  int points = 0;
};

struct World {
  uint32_t version = 1;
  uint64_t seed = 0;      // the game's seed; each wish derives its own level seed
  Rng rng;                // level generation: the only randomness that changes play
  Rng fx_rng;             // cosmetic randomness (sparkles, debris, dolphins)
  int64_t tick = 0;       // ticks since reset (all wishes)
  physics::Body body;
  double time = 0;        // seconds into the current wish
  double cam_x = 0, cam_y = 0;  // world top-left of the view
  double cam_vx = 0;            // camera speed, world px/s
  double scale = 1;             // frame px per world px
  double ground_y = 0;          // hooves' y when last on the ground (the camera frames the ground, not the jump)
  Platform platforms[kMaxPlatforms];
  double gen_x = 0;             // right end of the last generated platform
  double gen_y = 0;             // its top at the right end
  int pieces = 0;               // platforms generated in this wish
  Star stars[kMaxStars];
  Fairy fairies[kMaxFairies];
  Explosion explosions[kMaxExplosions];
  int n_particles = 0;
  Particle particles[kMaxParticles];
  Dolphin dolphins[kMaxDolphins];
  float trail_x[kTrail] = {}, trail_y[kTrail] = {};  // the unicorn's recent tail points, world px
  int trail_head = 0, trail_n = 0;
  Popup popup;
  int fairy_chain = 0, star_chain = 0;   // in a row; a miss resets to 0
  int fairies_taken = 0, stars_broken = 0;
  double bonus = 0;                       // this wish's bonus points
  double wish_scores[kWishes] = {};       // finished wishes
  int wish = 0;                           // 0..2: the wish being played
  bool dead = false;                      // this wish ended; waiting for the next
  double dead_t = 0;                      // seconds since the death
  Cause cause = Cause::None;              // what ended the current (or last) wish
  bool over = false;                      // all three wishes spent
  bool jump_was_down = false;             // for the restart press
};

static_assert(std::is_trivially_copyable_v<World>, "World must stay a plain value");

}  // namespace star::unicorn
