// Crates, doves, the bomb, debris and roof props.
#include <cmath>

#include "core/rng.h"
#include "games/rooftop/art.h"

namespace star::rooftop {

namespace {
using kit::Bitmap;
using kit::fill_rect;
using kit::hline;
using kit::line;
using kit::rect_outline;
using kit::vline;

// Office set (hallways): light bodies that read against the dark interior.
Bitmap crate_cardboard() {
  Bitmap b(kCrateArt, kCrateArt);
  fill_rect(b, 0, 3, 14, 11, kFar);
  rect_outline(b, 0, 3, 14, 11, kDark);
  fill_rect(b, 6, 3, 2, 11, kSky);      // packing tape
  hline(b, 1, 12, 6, kProp);            // flap fold
  line(b, 0, 3, 3, 0, kDark); line(b, 13, 3, 10, 0, kDark);  // open flaps
  hline(b, 3, 10, 0, kDark);
  return b;
}
Bitmap crate_cabinet() {
  Bitmap b(kCrateArt, kCrateArt);
  fill_rect(b, 1, 0, 12, 14, kSky);
  rect_outline(b, 1, 0, 12, 14, kDark);
  for (int y : {1, 5, 9}) { rect_outline(b, 2, y, 10, 4, kProp); hline(b, 5, 8, y + 2, kDark); }
  return b;
}
Bitmap crate_copier() {
  Bitmap b(kCrateArt, kCrateArt);
  fill_rect(b, 0, 5, 14, 9, kFar);
  rect_outline(b, 0, 5, 14, 9, kDark);
  fill_rect(b, 1, 2, 12, 3, kSky); rect_outline(b, 1, 2, 12, 3, kDark);  // lid
  hline(b, 2, 11, 9, kDark); hline(b, 2, 11, 11, kProp);                 // paper trays
  fill_rect(b, 10, 6, 2, 2, kWhite);                                   // panel light
  return b;
}
Bitmap crate_watercooler() {
  Bitmap b(kCrateArt, kCrateArt);
  fill_rect(b, 3, 6, 8, 8, kFar); rect_outline(b, 3, 6, 8, 8, kDark);
  kit::fill_circle(b, 7, 3, 3, kSky); kit::circle_outline(b, 7, 3, 3, kDark);  // the jug
  b.set(5, 9, kWhite); b.set(8, 9, kDark);                                       // taps
  return b;
}
// Roof set: weathered wood and steel in the prop grey.
Bitmap crate_wood() {
  Bitmap b(kCrateArt, kCrateArt);
  fill_rect(b, 0, 0, 14, 14, kProp);
  rect_outline(b, 0, 0, 14, 14, kDark);
  rect_outline(b, 1, 1, 12, 12, kFar);
  line(b, 1, 1, 12, 12, kFar); line(b, 12, 1, 1, 12, kDark);
  return b;
}
Bitmap crate_drum() {
  Bitmap b(kCrateArt, kCrateArt);
  fill_rect(b, 2, 0, 10, 14, kProp);
  vline(b, 2, 0, 13, kDark); vline(b, 11, 0, 13, kDark);
  for (int y : {0, 4, 9, 13}) hline(b, 2, 11, y, kDark);
  vline(b, 4, 1, 12, kFar);  // highlight
  return b;
}
Bitmap crate_vents() {
  Bitmap b(kCrateArt, kCrateArt);
  fill_rect(b, 0, 4, 14, 10, kProp); rect_outline(b, 0, 4, 14, 10, kDark);
  fill_rect(b, 3, 1, 8, 3, kDark);                                    // stacked second box
  for (int x = 2; x < 12; x += 3) vline(b, x, 6, 11, kDark);          // louvres
  hline(b, 1, 12, 5, kFar);
  return b;
}

Bitmap dove(int frame) {  // 8x8, white, facing left; frame -1 = perched
  Bitmap b(kDoveArt, kDoveArt);
  fill_rect(b, 2, 4, 4, 2, kWhite);  // body
  b.set(1, 3, kWhite); b.set(2, 3, kWhite); b.set(1, 4, kWhite);  // head
  b.set(0, 4, kProp);  // beak
  b.set(6, 5, kWhite); b.set(7, 5, kWhite);  // tail
  switch (frame) {
    case -1: fill_rect(b, 3, 3, 3, 1, kWhite); b.set(3, 6, kProp); b.set(5, 6, kProp); break;
    case 0: line(b, 3, 3, 5, 0, kWhite); line(b, 4, 3, 6, 1, kWhite); break;          // wings up
    case 1: fill_rect(b, 3, 2, 3, 2, kWhite); b.set(6, 2, kWhite); break;              // level
    case 2: line(b, 3, 6, 5, 7, kWhite); line(b, 4, 6, 6, 7, kWhite); break;          // down
    default: fill_rect(b, 3, 3, 4, 1, kWhite); b.set(6, 4, kWhite); break;             // tucked
  }
  return b;
}

// The bomb: a drill-headed shell, nose down, tail fins up.
Bitmap bomb() {
  Bitmap b(kBombW, kBombH);
  // Fins.
  kit::Point fin_l[] = {{2, 0}, {8, 6}, {8, 10}, {2, 8}};
  kit::Point fin_r[] = {{18, 0}, {12, 6}, {12, 10}, {18, 8}};
  kit::fill_polygon(b, fin_l, 4, kProp);
  kit::fill_polygon(b, fin_r, 4, kProp);
  fill_rect(b, 9, 0, 2, 8, kProp);
  // Body.
  fill_rect(b, 5, 6, 10, 22, kDark);
  vline(b, 7, 7, 26, kProp);               // highlight
  hline(b, 5, 14, 11, kFar); hline(b, 5, 14, 20, kFar);  // bands
  fill_rect(b, 11, 14, 2, 3, kWhite);      // warning light
  // Drill nose with spiral grooves.
  kit::Point nose[] = {{5, 28}, {15, 28}, {10, 40}};
  kit::fill_polygon(b, nose, 3, kProp);
  for (int y = 29; y < 39; y += 3) line(b, 6 + (y - 28) / 3, y, 14 - (y - 28) / 3, y + 2, kDark);
  return b;
}

Bitmap gib(int f) {  // broken concrete and rebar
  Bitmap b(kGibArt, kGibArt);
  Rng r(0x61b + static_cast<uint64_t>(f) * 7919);
  kit::Point pts[6];
  int n = 4 + f % 3;
  for (int i = 0; i < n; ++i) {
    float a = 6.2831853f * i / n + static_cast<float>(r.uniform(-0.3, 0.3));
    float rad = static_cast<float>(r.uniform(2.5, 4.8));
    pts[i] = {5 + rad * std::cos(a), 5 + rad * std::sin(a)};
  }
  kit::fill_polygon(b, pts, n, f % 2 ? kProp : kMid);
  if (f % 3 == 0) line(b, 2, 7, 8, 2, kDark);  // rebar
  b.set(4, 4, kDark);
  return b;
}

Bitmap ac_unit() {  // 15x12
  Bitmap b(15, 12);
  fill_rect(b, 0, 2, 15, 10, kProp); rect_outline(b, 0, 2, 15, 10, kDark);
  kit::circle_outline(b, 5, 7, 3, kDark); line(b, 3, 5, 7, 9, kDark); line(b, 7, 5, 3, 9, kDark);  // fan
  for (int y = 4; y < 11; y += 2) hline(b, 10, 13, y, kDark);  // grille
  fill_rect(b, 2, 0, 3, 2, kDark);  // pipe stub
  return b;
}
Bitmap dish() {  // 16x16 satellite dish on a stand, facing up-left
  Bitmap b(16, 16);
  kit::Point bowl[] = {{0, 4}, {6, 0}, {12, 6}, {9, 9}, {4, 9}};
  kit::fill_polygon(b, bowl, 5, kProp);
  line(b, 0, 4, 6, 0, kDark);
  line(b, 6, 5, 2, 2, kDark);  // feed arm
  line(b, 7, 8, 8, 15, kDark); line(b, 8, 15, 4, 15, kDark); line(b, 8, 15, 12, 15, kDark);
  return b;
}
Bitmap skylight() {  // 40x10 ridge of glass panes
  Bitmap b(40, 10);
  kit::Point roof[] = {{2, 9}, {8, 1}, {32, 1}, {38, 9}};
  kit::fill_polygon(b, roof, 4, kDark);
  for (int x = 9; x < 32; x += 5) line(b, x, 2, x - 3, 8, kFar);
  hline(b, 0, 39, 9, kProp);
  return b;
}
Bitmap roof_access() {  // 30x20 stair hut with a door
  Bitmap b(30, 20);
  fill_rect(b, 0, 3, 30, 17, kProp); rect_outline(b, 0, 3, 30, 17, kDark);
  fill_rect(b, 0, 0, 30, 3, kDark);           // overhanging lid
  fill_rect(b, 18, 7, 8, 13, kDark);          // door
  b.set(24, 13, kFar);
  fill_rect(b, 4, 7, 8, 4, kFar); rect_outline(b, 4, 7, 8, 4, kDark);  // vent
  return b;
}
Bitmap reservoir() {  // 38x60 water tower on stilts
  Bitmap b(38, 60);
  kit::Point cap[] = {{3, 8}, {19, 0}, {35, 8}};
  kit::fill_polygon(b, cap, 3, kDark);
  fill_rect(b, 3, 8, 32, 26, kProp);
  for (int x = 7; x < 34; x += 6) vline(b, x, 9, 33, kMid);  // staves
  for (int y : {12, 22, 31}) hline(b, 3, 34, y, kDark);       // hoops
  vline(b, 3, 8, 33, kDark); vline(b, 34, 8, 33, kDark);
  // Stilts and cross-bracing.
  for (int x : {6, 18, 31}) fill_rect(b, x, 34, 2, 26, kDark);
  line(b, 7, 36, 19, 58, kDark); line(b, 19, 36, 7, 58, kDark);
  line(b, 19, 36, 32, 58, kDark); line(b, 32, 36, 19, 58, kDark);
  hline(b, 5, 33, 46, kDark);
  return b;
}
}  // namespace

void build_object_art(Art& a) {
  a.crates = {crate_cardboard(), crate_cabinet(), crate_copier(), crate_watercooler(),
              crate_wood(), crate_drum(), crate_vents()};
  for (int i = 0; i < kDoveFlapFrames; ++i) a.dove_flap[i] = dove(i);
  a.dove_perched = dove(-1);
  a.bomb = bomb();
  for (int i = 0; i < kGibFrames; ++i) a.gibs[i] = gib(i);
  a.ac_unit = ac_unit();
  a.dish = dish();
  a.skylight = skylight();
  a.roof_access = roof_access();
  a.reservoir = reservoir();
}

}  // namespace star::rooftop
