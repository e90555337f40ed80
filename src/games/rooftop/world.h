// The whole state of a `rooftop` game, as one trivially copyable value: save
// and restore are a byte copy, and the per-frame path never allocates.
// World coordinates are the Flash game's logical pixels (480x160 view, y down,
// building bottoms at y = 320); the frame is drawn at 2x (960x320).
// The simulation (sim.cpp) owns every field; the renderer only reads.
#pragma once
#include <cstdint>
#include <type_traits>

#include "core/rng.h"

namespace star::rooftop {

inline constexpr int kViewW = 480, kViewH = 160, kPixelScale = 2;
inline constexpr int kFrameW = kViewW * kPixelScale, kFrameH = kViewH * kPixelScale;
inline constexpr double kTick = 1.0 / 60.0;
inline constexpr int kTile = 16;
inline constexpr int kMaxCrates = 4, kMaxDoors = 16, kMaxParticles = 512, kMaxDoves = 64;

enum class BuildingType : uint8_t { Roof, Hallway, Collapse, Bomb, Crane };
enum class RunnerAnim : uint8_t { Run, Jump, Fall, Stumble, Dead };
enum class Cause : uint8_t { None, Fall, Wall, Ceiling, Bomb };
enum class ParticleKind : uint8_t { Shard, Gib, Crate, Smoke };

struct Crate {
  double x = 0, y = 0;  // world top-left of the 12x2 hitbox at floor level; art is 14x14 above it
  uint8_t kind = 0;     // art variant 0..6 (hallway/office set and roof set)
  bool hit = false;     // knocked away (it then flies as a particle and no longer collides)
};

struct HallWindow {
  double x = 0;         // world x of the strip
  bool broken = false;  // shattered into shards
};

struct Building {
  bool exists = false;
  BuildingType type = BuildingType::Roof;
  int index = 0;         // sequence number since the run began
  double x = 0, y = 0;   // art's left edge and roof top (world)
  double w = 0;          // art width; the collision block is w + 8 (the invisible ledge)
  int hall_tiles = 0;    // hallway interior height in tiles; the ceiling ends at y - hall_tiles * 16
  uint32_t art_seed = 0; // decides props, windows, cracks: drawn, never solid
  bool collapsing = false;
  double sink = 0, sink_vy = 0;  // collapse: how far it has sunk and how fast
  int n_crates = 0;
  Crate crates[kMaxCrates];
  int n_doors = 0;
  double door_x[kMaxDoors] = {};
  HallWindow windows[2];
  int gibs_left = 0;     // collapse debris still to be emitted (one per 0.02 s)
  double gib_t = 0;
};

struct Bomb {
  bool active = false;   // a bomb building exists ahead
  bool falling = false;
  bool landed = false;
  double x = 0, y = 0;   // world top-left of the 20x40 (logical) sprite
  double tilt = 0;       // degrees, after landing
  double roof_y = 0;     // roof it lands on; it stops with its top at roof_y - 24
  int building = 0;      // slot of the bomb building
  double tilt_target = 0;
};

// The fly-by jet (scroll factor (0, 0.3)): decides the jet shake; the
// renderer may draw it from these fields.
struct Jet {
  bool active = false;
  double x = 0;          // screen x (logical px) of its left edge; moves at -1200 px/s
  double y = 0;          // world y before the 0.3 parallax factor
  double next_t = 0;     // game time (s since the run began) of the next fly-by
};

struct Particle {
  ParticleKind kind = ParticleKind::Shard;
  float x = 0, y = 0, vx = 0, vy = 0, ay = 0;
  float w = 1, h = 1;
  float angle = 0, spin = 0;
  float life = 0;        // seconds left; removed at 0
  uint8_t shade = 0;     // palette index in the sheet's order: 0 #ffffff .. 5 #35353d
  uint8_t variant = 0;   // crate art or gib frame
};

struct Dove {
  float x = 0, y = 0, vx = 0, vy = 0, ax = 0, ay = 0;
  float trigger_x = 0;   // takes off once the runner passes this world x
  bool flying = false;
  uint8_t phase = 0;     // wing-flap phase
};

struct Runner {
  double x = 0, y = 0;   // world top-left of the 12x14 hitbox
  double vx = 0, vy = 0, ax = 0;
  double max_vy = 300;
  double jump = 0;       // seconds the current jump has been held; < 0: hold over
  bool on_floor = false;
  bool key_was_down = false;
  RunnerAnim anim = RunnerAnim::Run;
  double anim_t = 0;     // seconds in the current animation
  double fall_t = 0;     // seconds at terminal fall speed (hard landing)
  double stumble_t = 0;  // seconds left of a stumble
  bool alive = true;     // false after a wall/ceiling hit (it then drops) or a bomb
  Cause hit_cause = Cause::None;  // what killed it, reported when it is over
  int crate_hits = 0;    // crates run into this run (each took 30% of vx)
};

struct World {
  uint32_t version = 2;
  uint64_t seed = 0;
  Rng rng;               // level generation: the only randomness that changes play
  Rng fx_rng;            // cosmetic randomness (doves, shards, gibs)
  int64_t tick = 0;
  Runner runner;
  double cam_x = 0, cam_y = 0;   // world top-left of the view
  double cam_vx = 0;             // camera speed, world px/s (the true scroll speed)
  double time = 0;               // game seconds since this run began
  double shake_intensity = 0, shake_left = 0, shake_y = 0;  // shake_y: world px offset now
  Building buildings[2];
  int next_index = 0;            // index the next generated building gets
  int next_special = 0;          // building index of the next special
  BuildingType pending_special = BuildingType::Collapse;
  Bomb bomb;
  Jet jet;
  int n_particles = 0;
  Particle particles[kMaxParticles];
  int n_doves = 0;
  Dove doves[kMaxDoves];
  bool over = false;
  Cause cause = Cause::None;
  double over_t = 0;             // seconds since game over
  double flash = 0;              // white flash left (bomb death), seconds
  double distance_m = 0;         // int(runner.x / 10)
  bool key_was_down = false;     // jump key during the previous tick (retry needs a fresh press)
  int runs = 0;                  // retries since the first reset
};

static_assert(std::is_trivially_copyable_v<World>, "World must stay a plain value");

}  // namespace star::rooftop
