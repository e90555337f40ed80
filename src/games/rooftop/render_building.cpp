// Buildings at scroll factor 1: facades with windows, roof caps and props
// (decided by Building::art_seed), cracks for collapse buildings, hallway
// interiors, cranes, and the crates standing on them.
#include <algorithm>
#include <cmath>

#include "core/rng.h"
#include "games/rooftop/art.h"
#include "games/rooftop/render_parts.h"

namespace star::rooftop {

namespace {
using kit::Bitmap;
using kit::fill_rect;
using kit::hline;
using kit::line;
using kit::vline;

constexpr int kCraneBeamH = 32;  // the solid beam (fact sheet section 3)

// Window grid of a facade between canvas rows [top, bottom), world-aligned
// columns so the pattern scrolls with the building. Only visible columns are visited.
void draw_windows(Bitmap& c, int left, int width, int top, int bottom, uint32_t seed, bool cracked) {
  const int style = static_cast<int>(seed % 5);
  static constexpr int kStepX[5] = {14, 8, 9, 16, 12}, kStepY[5] = {16, 14, 16, 18, 15};
  static constexpr int kWinW[5] = {6, 6, 3, 10, 7}, kWinH[5] = {8, 4, 10, 8, 8};
  const int sx = kStepX[style], sy = kStepY[style], ww = kWinW[style], wh = kWinH[style];
  const int margin = 5;
  const int x0 = left + margin, x1 = left + width - margin - ww;
  if (x1 < x0) return;
  const int first_col = std::max(0, (0 - x0) / sx - 1);
  const int last_col = std::min((x1 - x0) / sx, (c.w - x0) / sx + 1);
  const int first_row = std::max(0, (0 - top) / sy - 1);
  for (int row = first_row;; ++row) {
    const int y = top + row * sy;
    if (y + wh > bottom || y >= c.h) break;
    if (style == 1) {  // ribbon windows: one long band per floor, with mullions
      fill_rect(c, std::max(x0, -1), y, std::min(x1 + ww, c.w + 1) - std::max(x0, -1), wh, kDark);
      continue;
    }
    for (int col = first_col; col <= last_col; ++col) {
      const int x = x0 + col * sx;
      uint32_t h = (seed ^ static_cast<uint32_t>(row * 73856093) ^ static_cast<uint32_t>(col * 19349663)) * 2654435761u;
      if (cracked && (h >> 28) < 3) continue;       // blown-out panes
      const uint8_t pane = (h >> 29) == 0 ? kProp : kDark;  // a few lit/curtained
      fill_rect(c, x, y, ww, wh, pane);
      if (style == 4) { c.set(x, y, kWhite); kit::hline(c, x, x + ww - 1, y + wh, kProp); }
    }
  }
  if (style == 1)  // mullions over the ribbons
    for (int col = first_col; col <= last_col; ++col) {
      const int x = x0 + col * sx;
      for (int row = first_row;; ++row) {
        const int y = top + row * sy;
        if (y + wh > bottom || y >= c.h) break;
        vline(c, x, y, y + wh - 1, kSky);
      }
    }
}

void draw_fire_escape(Bitmap& c, int x, int roof, int bottom) {
  constexpr int kW = 24, kFloor = 18;
  for (int y = roof + 10; y + kFloor < bottom && y < c.h; y += kFloor) {
    hline(c, x, x + kW, y, kDark);                          // landing
    for (int px = x; px <= x + kW; px += 4) vline(c, px, y - 4, y, kDark);  // railing bars
    hline(c, x, x + kW, y - 4, kDark);
    const bool right = ((y - roof) / kFloor) % 2 == 0;     // stairs zig-zag
    if (right) line(c, x + 4, y, x + kW - 2, y + kFloor, kDark);
    else line(c, x + kW - 4, y, x + 2, y + kFloor, kDark);
  }
}

void draw_cracks(Bitmap& c, int left, int width, int roof, int bottom, uint32_t seed) {
  Rng r(seed ^ 0xC7AC4ull);
  const int n = 3 + static_cast<int>(width / 90);
  for (int i = 0; i < n; ++i) {
    int x = left + 6 + static_cast<int>(r.uniform() * std::max(1, width - 12)), y = roof;
    for (int s = 0; s < 14 && y < bottom; ++s) {
      const int nx = x + r.range(-4, 4), ny = y + r.range(4, 9);
      line(c, x, y, nx, ny, kDark, s < 3 ? 2 : 1);
      if (r.chance(0.25)) line(c, nx, ny, nx + r.range(-7, 7), ny + r.range(2, 6), kDark);  // branch
      x = nx; y = ny;
    }
    // A broken notch in the roof edge above the crack.
    kit::Point notch[] = {{float(left + 6 + (i * 37 + static_cast<int>(seed)) % std::max(1, width - 12)), float(roof)},
                          {float(left + 12 + (i * 37 + static_cast<int>(seed)) % std::max(1, width - 12)), float(roof)},
                          {float(left + 9 + (i * 37 + static_cast<int>(seed)) % std::max(1, width - 12)), float(roof + 4)}};
    kit::fill_polygon(c, notch, 3, kDark);
  }
}

// Roof props stand on the roof line (canvas row `roof`); decoration only.
void draw_props(Bitmap& c, int left, int width, int roof, uint32_t seed) {
  const Art& a = art();
  Rng r(seed ^ 0x9E0F5ull);
  const int n = 1 + width / 70 + r.range(0, 2);
  for (int i = 0; i < n; ++i) {
    const int kind = r.range(0, 9);
    const int x = left + 8 + static_cast<int>(r.uniform() * std::max(1, width - 56));
    const int tall = r.range(20, 80);
    if (x > c.w + 40 || x < -90) continue;
    switch (kind) {
      case 0: case 1: kit::blit(c, a.ac_unit, x, roof - a.ac_unit.h); break;
      case 2: {  // antenna mast with cross bars and guy wires
        vline(c, x, roof - tall, roof - 1, kDark);
        for (int y = roof - tall + 4; y < roof - 6; y += 9) hline(c, x - 3, x + 3, y, kDark);
        line(c, x, roof - tall + 6, x - tall / 4, roof - 1, kProp);
        line(c, x, roof - tall + 6, x + tall / 4, roof - 1, kProp);
        break;
      }
      case 3: kit::blit(c, a.dish, x, roof - a.dish.h); break;
      case 4: kit::blit(c, a.skylight, x, roof - a.skylight.h); break;
      case 5: kit::blit(c, a.roof_access, x, roof - a.roof_access.h); break;
      case 6:
        if (width > 160) kit::blit(c, a.reservoir, x, roof - a.reservoir.h);
        break;
      case 7: {  // pipes along the roof with a riser and elbow
        const int len = r.range(20, 60);
        fill_rect(c, x, roof - 5, len, 3, kProp);
        hline(c, x, x + len - 1, roof - 5, kDark);
        for (int px = x + 3; px < x + len; px += 12) vline(c, px, roof - 2, roof - 1, kDark);
        fill_rect(c, x + len - 3, roof - 14, 3, 10, kProp);
        fill_rect(c, x + len - 5, roof - 15, 7, 2, kDark);
        break;
      }
      case 8: {  // chain-link fence: posts and a dithered mesh
        const int len = r.range(30, 90);
        kit::dither_rect(c, x, roof - 12, len, 11, kProp);
        hline(c, x, x + len, roof - 12, kDark);
        for (int px = x; px <= x + len; px += 15) vline(c, px, roof - 13, roof - 1, kDark);
        break;
      }
      default: {  // low block on the roof (a stepped or sloped top)
        const int bw = r.range(12, 40), bh = r.range(4, 10);
        if (r.chance(0.5)) fill_rect(c, x, roof - bh, bw, bh, kProp);
        else {
          kit::Point p[] = {{float(x), float(roof)}, {float(x), float(roof - bh)}, {float(x + bw), float(roof - 2)}, {float(x + bw), float(roof)}};
          kit::fill_polygon(c, p, 4, kProp);
        }
        break;
      }
    }
  }
}

// Roof cap and facade of an ordinary block from canvas row `roof` down.
void draw_block(Bitmap& c, int left, int width, int roof, int top_of_facade, uint32_t seed, bool cracked, bool escape) {
  const int bottom = c.h;
  fill_rect(c, left, top_of_facade, width, bottom - top_of_facade, kSky);
  draw_windows(c, left, width, roof + 9, bottom + 20, seed >> 3, cracked);
  // Edges: lit left side, dark right side.
  fill_rect(c, left, top_of_facade, 2, bottom - top_of_facade, kProp);
  vline(c, left + width - 1, top_of_facade, bottom - 1, kDark);
  // Roof cap: a dark rim and a cornice.
  fill_rect(c, left, roof, width, 3, kProp);
  hline(c, left, left + width - 1, roof, kDark);
  hline(c, left, left + width - 1, roof + 5, kProp);
  if (escape)
    draw_fire_escape(c, left + 6 + static_cast<int>((seed >> 9) % static_cast<uint32_t>(std::max(1, width / 2))), roof, bottom);
  if (cracked) draw_cracks(c, left, width, roof, bottom, seed);
}

void draw_crates(Bitmap& c, const View& v, const Building& b) {
  const Art& a = art();
  for (int i = 0; i < std::min(b.n_crates, kMaxCrates); ++i) {
    const Crate& k = b.crates[i];
    if (k.hit) continue;
    // The 12x2 hitbox sits at floor level; the 14x14 art stands on the floor above it.
    kit::blit(c, a.crates[k.kind % kCrateKinds], v.sx(k.x) - 1, v.sy(k.y) + 2 - kCrateArt);
  }
}

void draw_hallway(Bitmap& c, const View& v, const Building& b, int left, int width, int floor) {
  const int ceil = v.sy(b.y - b.hall_tiles * kTile);
  const int top = std::max(-1, v.sy(-128));
  // Upper storeys, the hall, then the storeys under the floor.
  fill_rect(c, left, top, width, ceil - top, kSky);
  draw_windows(c, left, width, top + 9, ceil - 6, b.art_seed >> 5, false);
  fill_rect(c, left, top, 2, ceil - top, kProp);
  vline(c, left + width - 1, top, ceil - 1, kDark);
  hline(c, left, left + width - 1, top, kDark);
  fill_rect(c, left, ceil - 4, width, 4, kProp);  // ceiling slab
  // Interior: a dim back wall with window bays onto the city, dark ceiling
  // beams and strip lights.
  fill_rect(c, left, ceil, width, floor - ceil, kProp);
  const int bay_top = ceil + 6, bay_bottom = floor - 12;
  const int x0 = v.sx(std::floor(b.x / 48) * 48);
  for (int x = std::max(x0, x0 + ((-x0) / 48 - 1) * 48); x < std::min(c.w, left + width); x += 48) {
    if (x + 30 < left + 4 || bay_bottom - bay_top < 6) continue;
    fill_rect(c, std::max(x + 4, left + 4), bay_top, std::min(40, left + width - 4 - (x + 4)), bay_bottom - bay_top, kMid);
    vline(c, x + 24, bay_top, bay_bottom - 1, kProp);
    hline(c, x + 4, x + 43, bay_top + (bay_bottom - bay_top) / 2, kProp);
    fill_rect(c, x + 14, ceil + 2, 12, 1, kWhite);  // strip light
  }
  fill_rect(c, left, ceil, width, 2, kDark);
  // Furniture along the floor (decoration): desks, chairs, plants, cabinets.
  Rng r(b.art_seed ^ 0xF0251ull);
  const int n = static_cast<int>(b.w / 40);
  for (int i = 0; i < n; ++i) {
    const int x = v.sx(b.x + 20 + r.uniform() * std::max(1.0, b.w - 60));
    const int kind = r.range(0, 3);
    if (x < -30 || x > c.w) continue;
    switch (kind) {
      case 0: fill_rect(c, x, floor - 9, 20, 2, kDark); vline(c, x + 1, floor - 8, floor - 1, kDark);
              vline(c, x + 18, floor - 8, floor - 1, kDark); fill_rect(c, x + 6, floor - 14, 7, 5, kDark); break;  // desk + monitor
      case 1: vline(c, x, floor - 12, floor - 5, kDark); hline(c, x, x + 5, floor - 6, kDark);
              vline(c, x + 3, floor - 5, floor - 1, kDark); hline(c, x + 1, x + 5, floor - 1, kDark); break;  // chair
      case 2: fill_rect(c, x + 1, floor - 5, 5, 5, kDark); kit::fill_circle(c, x + 3, floor - 9, 4, kDark); break;  // plant
      default: fill_rect(c, x, floor - 16, 10, 16, kDark); hline(c, x + 1, x + 8, floor - 11, kProp);
               hline(c, x + 1, x + 8, floor - 6, kProp); break;  // cabinet
    }
  }
  // Doors on the back wall, standing on the floor.
  for (int i = 0; i < std::min(b.n_doors, kMaxDoors); ++i) {
    const int x = v.sx(b.door_x[i]);
    fill_rect(c, x, floor - 24, 15, 24, kDark);
    kit::rect_outline(c, x - 1, floor - 25, 17, 25, kFar);
    fill_rect(c, x + 4, floor - 20, 7, 6, kMid);  // glass
    c.set(x + 12, floor - 11, kWhite);           // handle
  }
  // The end windows: bright strips until the runner smashes them.
  for (const HallWindow& hw : b.windows) {
    if (hw.x == 0 && !hw.broken) continue;  // no window set
    const int x = v.sx(hw.x);
    if (!hw.broken) fill_rect(c, x, ceil, 2, floor - ceil, kWhite);
    else for (int y = ceil; y < floor; y += 5) c.set(x + ((y / 5) & 1), y, kWhite);  // shards left in the frame
  }
  // The floor slab and the storeys below.
  fill_rect(c, left, floor, width, c.h - floor, kSky);
  draw_windows(c, left, width, floor + 9, c.h + 20, b.art_seed >> 5, false);
  fill_rect(c, left, floor, width, 3, kDark);
  fill_rect(c, left, floor, 2, c.h - floor, kProp);
  vline(c, left + width - 1, floor, c.h - 1, kDark);
}

void draw_lattice_mast(Bitmap& c, int x, int top, int bottom, int w) {
  fill_rect(c, x, top, 2, bottom - top, kDark);
  fill_rect(c, x + w - 2, top, 2, bottom - top, kDark);
  for (int y = std::max(top, top + ((0 - top) / w - 1) * w); y < std::min(bottom, c.h); y += w) {
    line(c, x + 1, y, x + w - 2, y + w, kDark);
    line(c, x + w - 2, y, x + 1, y + w, kDark);
  }
}

void draw_crane(Bitmap& c, const View& v, const Building& b, int left, int width, int beam_top) {
  const int beam_bottom = beam_top + kCraneBeamH;
  const int mast_x = v.sx(b.x + b.w * 0.72);
  // Mast to the ground, peak above the beam, cabin under the beam.
  draw_lattice_mast(c, mast_x, beam_bottom, c.h, 16);
  kit::Point peak[] = {{float(mast_x), float(beam_top)}, {float(mast_x + 8), float(beam_top - 14)}, {float(mast_x + 16), float(beam_top)}};
  kit::fill_polygon(c, peak, 3, kDark);
  fill_rect(c, mast_x - 22, beam_bottom, 22, 16, kProp);
  kit::rect_outline(c, mast_x - 22, beam_bottom, 22, 16, kDark);
  fill_rect(c, mast_x - 19, beam_bottom + 3, 10, 7, kSky);  // cabin glass
  // The jib: a lattice girder, top chord is the running surface.
  fill_rect(c, left, beam_top, width, 3, kDark);
  fill_rect(c, left, beam_bottom - 2, width, 2, kDark);
  const int step = 16;
  const int x0 = v.sx(b.x);
  for (int x = std::max(x0, x0 + ((-x0) / step - 1) * step); x < std::min(c.w, left + width); x += step) {
    line(c, x, beam_bottom - 1, x + step / 2, beam_top + 2, kDark);
    line(c, x + step / 2, beam_top + 2, x + step, beam_bottom - 1, kDark);
  }
  vline(c, left, beam_top, beam_bottom - 1, kDark);
  vline(c, left + width - 1, beam_top, beam_bottom - 1, kDark);
  // Counterweight blocks at the back end, a trolley and hook out on the jib.
  const int cw_x = left + width - 30;
  fill_rect(c, cw_x, beam_bottom, 26, 18, kDark);
  for (int y = beam_bottom + 6; y < beam_bottom + 18; y += 6) hline(c, cw_x, cw_x + 25, y, kProp);
  const int hook_x = v.sx(b.x + b.w * 0.3);
  fill_rect(c, hook_x - 4, beam_bottom, 9, 3, kDark);
  vline(c, hook_x, beam_bottom + 3, beam_bottom + 40, kDark);
  fill_rect(c, hook_x - 2, beam_bottom + 40, 5, 3, kDark);
  line(c, hook_x + 2, beam_bottom + 43, hook_x - 1, beam_bottom + 47, kDark);
}
}  // namespace

void draw_building(Bitmap& c, const View& v, const Building& b) {
  const double sink = b.sink;
  const int left = v.sx(b.x), right = v.sx(b.x + b.w);
  if (right <= 0 || left >= c.w) return;
  const int width = right - left;
  const int roof = v.sy(b.y + sink);
  switch (b.type) {
    case BuildingType::Crane:
      draw_crane(c, v, b, left, width, roof);
      break;
    case BuildingType::Hallway:
      draw_hallway(c, v, b, left, width, roof);
      break;
    default: {
      const bool cracked = b.type == BuildingType::Collapse;
      const bool escape = (b.art_seed >> 17) & 1;  // half the buildings (fact sheet: 50%)
      draw_props(c, left, width, roof, b.art_seed);
      draw_block(c, left, width, roof, roof, b.art_seed, cracked, escape);
      break;
    }
  }
  draw_crates(c, v, b);
}

}  // namespace star::rooftop
