// Hand-built scenes (Box2D style: shared by tests, the benchmark and the
// `star-rt render --scene` docs frames). They only fill a World; they do not
// simulate, so they exercise the renderer even without the simulation.
#include <algorithm>
#include <cstring>
#include <string_view>

#include "games/rooftop/render.h"

namespace star::rooftop {

namespace {
Building make_building(BuildingType type, int index, double x, double y, double w, uint32_t art_seed) {
  Building b;
  b.exists = true;
  b.type = type;
  b.index = index;
  b.x = x;
  b.y = y;
  b.w = w;
  b.art_seed = art_seed;
  return b;
}

void add_crate(Building& b, double x, uint8_t kind) {
  if (b.n_crates >= kMaxCrates) return;
  Crate& c = b.crates[b.n_crates++];
  c.x = x;
  c.y = b.y - 2;
  c.kind = kind;
}

void place_runner(World& w, double x, double roof_y, double vx, RunnerAnim anim, double anim_t) {
  w.runner.x = x;
  w.runner.y = roof_y - 14;
  w.runner.vx = vx;
  w.runner.on_floor = anim == RunnerAnim::Run || anim == RunnerAnim::Stumble;
  w.runner.anim = anim;
  w.runner.anim_t = anim_t;
  // The camera as the sim leaves it in steady state: hitbox at screen x ~ v/12, y 51.
  w.cam_x = x - vx / 12.0;
  w.cam_y = std::clamp(w.runner.y - 51, 0.0, 160.0);
  w.distance_m = static_cast<int>(x / 10);
}

Particle particle(ParticleKind k, float x, float y, float w, float h, uint8_t shade, uint8_t variant, float angle) {
  Particle p;
  p.kind = k;
  p.x = x; p.y = y; p.w = w; p.h = h;
  p.shade = shade;
  p.variant = variant;
  p.angle = angle;
  p.life = 1;
  return p;
}

void add_particle(World& w, const Particle& p) {
  if (w.n_particles < kMaxParticles) w.particles[w.n_particles++] = p;
}
}  // namespace

bool build_scene(std::string_view name, World& w) {
  std::memset(static_cast<void*>(&w), 0, sizeof(World));  // padding too: scenes hash the same everywhere
  w = World{};
  w.seed = 7;
  if (name == "start") {
    w.tick = 40;
    w.buildings[0] = make_building(BuildingType::Roof, 0, -64, 200, 720, 0x5eed1234);
    w.buildings[1] = make_building(BuildingType::Roof, 1, 704, 216, 600, 0x0badf00d);
    place_runner(w, 30, 200, 110, RunnerAnim::Run, 0.43);
    add_crate(w.buildings[0], 420, 4);
    w.n_doves = 5;
    for (int i = 0; i < 5; ++i) {
      w.doves[i].x = static_cast<float>(300 + i * 13 + (i % 2) * 4);
      w.doves[i].y = 200 - 8;
      w.doves[i].phase = static_cast<uint8_t>(i);
    }
    w.shake_y = 1;
    return true;
  }
  if (name == "hallway") {
    w.tick = 1337;
    Building h = make_building(BuildingType::Hallway, 6, 2000, 232, 900, 0x4a11ca7e);
    h.hall_tiles = 4;
    h.windows[0].x = 2000;
    h.windows[0].broken = true;
    h.windows[1].x = 2000 + 900 - 2;
    add_crate(h, 2230, 0);
    add_crate(h, 2330, 2);
    add_crate(h, 2480, 3);
    h.n_doors = 0;
    for (double x = 2040; x < 2880 && h.n_doors < kMaxDoors; x += 64) h.door_x[h.n_doors++] = x;
    w.buildings[0] = h;
    w.buildings[1] = make_building(BuildingType::Roof, 7, 1700, 240, 240, 0x12345678);
    place_runner(w, 2150, 232, 330, RunnerAnim::Run, 0.61);
    // Glass from the smashed entry window.
    Rng r(3);
    for (int i = 0; i < 30; ++i)
      add_particle(w, particle(ParticleKind::Shard, static_cast<float>(2040 + r.uniform() * 120), static_cast<float>(180 + r.uniform() * 50),
                               static_cast<float>(1 + r.range(0, 3)), static_cast<float>(1 + r.range(0, 4)), kWhite, 0, 0));
    return true;
  }
  if (name == "bomb") {
    w.tick = 3000;
    w.buildings[0] = make_building(BuildingType::Roof, 10, 5000, 248, 500, 0x77bb0011);
    w.buildings[1] = make_building(BuildingType::Bomb, 11, 5560, 236, 820, 0xb0b0b0b0);
    place_runner(w, 5420, 248, 420, RunnerAnim::Jump, 0.1);
    w.runner.y -= 30;
    w.cam_y = std::clamp(w.runner.y - 31, 0.0, 160.0);
    w.bomb.active = true;
    w.bomb.landed = true;
    w.bomb.x = 5700;
    w.bomb.y = 236 - 24;
    w.bomb.tilt = 14;
    Rng r(9);
    for (int i = 0; i < 24; ++i)
      add_particle(w, particle(ParticleKind::Gib, static_cast<float>(w.bomb.x - 60 + r.uniform() * 140), static_cast<float>(170 + r.uniform() * 60),
                               10, 10, kProp, static_cast<uint8_t>(r.range(0, 5)), static_cast<float>(r.uniform() * 360)));
    w.shake_y = -2;
    return true;
  }
  if (name == "speed") {
    w.tick = 60 * 85;
    w.buildings[0] = make_building(BuildingType::Roof, 40, 70000, 216, 420, 0xfeedbeef);
    w.buildings[1] = make_building(BuildingType::Collapse, 41, 70420 + 300, 232, 700, 0xc011a95e);
    place_runner(w, 70380, 216, 800, RunnerAnim::Jump, 0.05);
    w.runner.y -= 12;
    w.buildings[0].n_crates = 0;
    add_crate(w.buildings[1], 70980, 5);
    w.jet.active = true;  // mid fly-by
    w.jet.x = 140;
    w.jet.y = 20;
    return true;
  }
  if (name == "crane") {
    w.tick = 2222;
    w.buildings[0] = make_building(BuildingType::Roof, 20, 12000, 240, 380, 0x1111aaaa);
    w.buildings[1] = make_building(BuildingType::Crane, 21, 12560, 200, 512, 0xc4a9e000);
    place_runner(w, 12300, 240, 520, RunnerAnim::Fall, 0.3);
    w.runner.y -= 40;
    return true;
  }
  if (name == "collapse") {
    w.tick = 4100;
    Building b = make_building(BuildingType::Collapse, 30, 30000, 220, 560, 0xdeadd00d);
    b.collapsing = true;
    b.sink = 18;
    w.buildings[0] = b;
    w.buildings[1] = make_building(BuildingType::Roof, 31, 30700, 250, 500, 0xabcabc12);
    place_runner(w, 30200, 220 + 18, 600, RunnerAnim::Stumble, 0.2);
    Rng r(5);
    for (int i = 0; i < 16; ++i)
      add_particle(w, particle(ParticleKind::Gib, static_cast<float>(30000 + r.uniform() * 560), static_cast<float>(220 + r.uniform() * 30),
                               10, 10, kProp, static_cast<uint8_t>(r.range(0, 5)), static_cast<float>(r.uniform() * 360)));
    add_particle(w, particle(ParticleKind::Crate, 30290, 200, 14, 14, kProp, 4, 35));
    w.shake_y = 1;
    return true;
  }
  if (name == "gameover") {
    w.tick = 5000;
    w.buildings[0] = make_building(BuildingType::Roof, 12, 8000, 200, 600, 0x600d600d);
    w.buildings[1] = make_building(BuildingType::Roof, 13, 8800, 180, 600, 0x0ddba11);
    place_runner(w, 8650, 200, 0, RunnerAnim::Dead, 0.8);
    w.runner.y = 300;
    w.cam_y = 160;
    w.over = true;
    w.cause = Cause::Fall;
    w.over_t = 1.0;
    w.distance_m = 865;
    return true;
  }
  return false;
}

}  // namespace star::rooftop
