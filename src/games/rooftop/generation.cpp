// Level generation: two buildings used alternately, each regenerated when it
// leaves the screen, by the fact sheet's rules (section 3, Flash column).
// Everything that changes play draws from w.rng; art, doors and doves from
// w.fx_rng, so that cosmetic changes never alter a level.
#include <algorithm>
#include <cmath>

#include "games/rooftop/rooftop.h"
#include "games/rooftop/sim_internal.h"

namespace star::rooftop {

using namespace physics;
using detail::zero;

namespace {

constexpr int kWorldTiles = static_cast<int>(kWorldBottom) / kTile;  // 20

// Hall height in tiles by speed (Flash: 3/4/5/6).
int hall_tiles_for(double vx) {
  if (vx > 640) return 6;
  if (vx > 480) return 5;
  if (vx > 320) return 4;
  return 3;
}

// How far a collapse building will have sunk when its successor is planned,
// in tiles: min(wTiles/2, hTiles - 1).
int collapse_sink_tiles(const Building& b) {
  int w_tiles = static_cast<int>(b.w) / kTile;
  int h_tiles = static_cast<int>(kWorldBottom - b.y) / kTile;
  return std::max(0, std::min(w_tiles / 2, h_tiles - 1));
}

bool passes_check(BuildingType t, double w_px, double y, double vx) {
  double h_px = kWorldBottom - y;
  switch (t) {
    case BuildingType::Collapse: return h_px > 0 && (w_px / kTile) / (h_px / kTile) <= vx / 75.0;
    case BuildingType::Bomb: return w_px >= vx;
    case BuildingType::Crane: return h_px >= 32 && w_px >= 400;
    default: return true;
  }
}

void add_crates(World& w, Building& b, int tries, double p, uint8_t first_kind, uint8_t kinds) {
  for (int i = 0; i < tries && b.n_crates < kMaxCrates; ++i) {
    bool place = w.rng.chance(p);
    double x = b.x + b.w / 8 + w.rng.uniform() * b.w / 2;
    if (!place) continue;
    Crate& c = b.crates[b.n_crates++];
    zero(c);
    c.x = std::floor(x);
    c.y = b.y - kCrateH;
    c.kind = static_cast<uint8_t>(first_kind + w.fx_rng.range(0, kinds - 1));
  }
}

void add_doors(World& w, Building& b) {
  int slots = static_cast<int>(b.w) / (4 * kTile);
  for (int i = 0; i < slots && b.n_doors < kMaxDoors; ++i)
    if (w.fx_rng.chance(0.65)) b.door_x[b.n_doors++] = b.x + i * 4 * kTile + 8;
}

void set_windows(Building& b) {
  b.windows[0].x = b.x;
  b.windows[1].x = b.x + b.w - 2;
  b.windows[0].broken = b.windows[1].broken = false;
}

}  // namespace

void generate_building(World& w, int slot, double vx) {
  Building& b = w.buildings[slot];
  const Building& p = w.buildings[1 - slot];
  if (w.bomb.active && w.bomb.building == slot) zero(w.bomb);
  zero(b);
  b.exists = true;
  b.index = w.next_index++;

  BuildingType type = BuildingType::Roof;
  bool special = b.index == w.next_special;
  if (special) type = w.pending_special;

  // Gap (tiles): Flash divisor 16, no floor; hallways take at most 12.
  int max_gap = static_cast<int>(0.75 * (0.75 * vx / 16));
  int min_gap = static_cast<int>(0.4 * max_gap);
  double r_gap = w.rng.uniform();
  int gap = static_cast<int>(min_gap + r_gap * (max_gap - min_gap));
  if (type == BuildingType::Hallway) gap = std::min(gap, 12);

  // Width (tiles) in [minW, 3 minW).
  int min_w = 32 - gap;
  if (min_w < 12) min_w = vx < 0.8 * kMaxVx ? 12 : std::max(min_w, 6);
  int w_tiles = static_cast<int>(min_w + w.rng.uniform() * 2 * min_w);

  int hall = type == BuildingType::Hallway ? hall_tiles_for(vx) : 0;

  // Height: rise limited by the top of the world and by what a jump at this
  // speed can climb; a wider gap allows less rise.
  double prev_y = p.y + (p.type == BuildingType::Collapse ? collapse_sink_tiles(p) * kTile : 0);
  int prev_y_tiles = static_cast<int>(std::lround(prev_y / kTile));
  int prev_h_tiles = kWorldTiles - prev_y_tiles;
  double rise_cap = std::min<double>(prev_y_tiles - 2 - hall, 6 * jump_limit(vx) / kJumpCap);
  int max_rise = std::max(0, static_cast<int>(std::ceil(rise_cap * (1 - r_gap))));
  int max_drop = std::min(10, prev_h_tiles - 1);
  int drop = static_cast<int>(w.rng.uniform() * max_drop - max_rise);
  if (drop == 0) drop = -1;  // consecutive roofs never share a height
  if (type == BuildingType::Hallway && gap > 10) drop = -1;
  int y_tiles = std::clamp(prev_y_tiles + drop, 2 + hall, kWorldTiles - 1);

  b.x = p.x + p.w + gap * kTile;
  b.y = y_tiles * kTile;
  b.w = w_tiles * kTile;

  if (special) {
    if (!passes_check(type, b.w, b.y, vx)) {
      type = BuildingType::Roof;          // the same type is retried next time
      w.next_special = b.index + 1;
      hall = 0;
    } else {
      w.next_special = b.index + w.rng.range(3, 8);
      w.pending_special = static_cast<BuildingType>(w.rng.range(1, 4));  // hallway, collapse, bomb, crane
    }
  }
  b.type = type;
  b.hall_tiles = hall;
  if (type == BuildingType::Crane) b.w = std::ceil(b.w / 32) * 32;
  b.art_seed = static_cast<uint32_t>(w.fx_rng.next_u64());

  switch (type) {
    case BuildingType::Hallway:
      set_windows(b);
      add_crates(w, b, 3, 0.65, 0, 4);
      add_doors(w, b);
      break;
    case BuildingType::Roof:
      if (b.index >= 2) add_crates(w, b, 3, 0.15, 4, 3);
      break;
    case BuildingType::Bomb:
      zero(w.bomb);
      w.bomb.active = true;
      w.bomb.x = b.x + b.w / 2 - kBombW / 2;
      w.bomb.y = kBombStartY;
      w.bomb.roof_y = b.y;
      w.bomb.building = slot;
      break;
    default: break;
  }
  if (type != BuildingType::Hallway) detail::spawn_doves(w, b);
}

void place_first_buildings(World& w) {
  // Building 0: the hallway the run starts in; building 1: the roof below it.
  Building& a = w.buildings[0];
  a.exists = true;
  a.index = 0;
  a.type = BuildingType::Hallway;
  a.x = -64;
  a.y = 80;
  a.w = 960;
  a.hall_tiles = 3;
  a.art_seed = static_cast<uint32_t>(w.fx_rng.next_u64());
  set_windows(a);
  a.windows[0].broken = true;  // behind the runner from the start
  for (double cx : {512.0, 768.0}) {
    Crate& c = a.crates[a.n_crates++];
    c.x = cx;
    c.y = a.y - kCrateH;
    c.kind = static_cast<uint8_t>(w.fx_rng.range(0, 3));
  }
  add_doors(w, a);

  Building& b = w.buildings[1];
  b.exists = true;
  b.index = 1;
  b.type = BuildingType::Roof;
  b.x = a.x + a.w + 8 * kTile;
  b.y = 240;
  b.w = 42 * kTile;
  b.art_seed = static_cast<uint32_t>(w.fx_rng.next_u64());
  detail::spawn_doves(w, b);

  w.next_index = 2;
  w.next_special = w.rng.range(3, 6);
  w.pending_special = BuildingType::Collapse;
}

}  // namespace star::rooftop
