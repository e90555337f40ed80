// Chromium's dino game seen from its pixels only (facts sheet sections 1-5):
// where the 600x150 canvas lies in a window capture, its palette (day, night,
// or the 1.5 s fade between), whether the scene is moving, and the score read
// from the canvas digits with templates of our own (learned from the counter
// itself, see DigitReader). No DevTools, no page state.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/image.h"
#include "core/status.h"

namespace star::run {

// The canvas in window pixels. Logical canvas units (600x150) times `scale`.
struct DinoCanvas {
  int x = 0, y = 0, width = 0, height = 0;
  int scale = 1;          // window pixels per canvas pixel (arcade mode: 1 or 2)
};

// The ground line's canvas row: measured on Chromium 156 (2x: window row 424
// with the score digits' top at row 157 = canvas y 5). Everything standing
// (the dino's feet, cacti) reaches it.
constexpr double kDinoGroundY = 138.5;

// Finds the canvas from the ground line: the lowest long horizontal run of the
// sprite grey (#535353, or its inversion at night) spanning >= 40% of the window.
Result<DinoCanvas> find_dino_canvas(const ImageView& window);

// Grey levels of one canvas frame: the background (the most common level) and
// the sprites (the most common level far from it). Day: 255 / 83 (page white
// behind a transparent canvas, #535353); night: inverted; `contrast` drops
// towards 0 in the middle of the fade.
struct DinoPalette {
  uint8_t background = 255, sprite = 83;
  int contrast = 172;   // |sprite - background|
  bool night = false;   // background darker than the sprites
};
DinoPalette dino_palette(const ImageView& canvas);

// Grey level of one RGB pixel (integer BT.601 weights, as cv::COLOR_RGB2GRAY).
inline uint8_t grey_of(const uint8_t* p) { return static_cast<uint8_t>((77 * p[0] + 150 * p[1] + 29 * p[2] + 128) >> 8); }

// Whether two canvas frames differ below the score (the score flashes while
// the world runs; a crashed or not yet started game is a still picture).
// Counts pixels whose grey differs by more than 24, on a 2-pixel lattice.
int dino_scene_changes(const ImageView& a, const ImageView& b, int scale);

// Reads the 5-digit score (the rightmost five ink runs of the top band).
// Templates: one 10x13 binary glyph per digit, learned from the running
// counter: its last digit steps 0,1,...,9 (10-20 points per second), and
// every 100 points the digits blink frozen on the round number, so the glyph
// after a blank is 0; ten distinct glyphs in a row from a 0 are 0..9.
class DigitReader {
 public:
  static constexpr int kW = 10, kH = 13, kDigits = 5;
  using Glyph = std::array<uint8_t, kW * kH>;  // 1 = sprite pixel

  // Cuts the glyph of place `i` (0 = leftmost) out of a canvas frame.
  static Glyph glyph(const ImageView& canvas, int scale, const DinoPalette& pal, int i);
  // Learning: feed frames of a fresh game; true once all ten are known.
  bool learn(const ImageView& canvas, int scale);
  bool complete() const;
  // The score, or -1 when a place matches no template (blank during a flash).
  int read(const ImageView& canvas, int scale) const;
  // 10 glyphs as text rows ("0"/"1"), one digit per block: data/models/dino/digits.txt.
  Status save(const std::string& path) const;
  static Result<DigitReader> load(const std::string& path);
  int known() const;

 private:
  std::array<Glyph, 10> t_{};
  std::array<bool, 10> have_{};
  // Learning: the last place's glyph each time it changed, and the glyph
  // known to be 0 (seen right after a blink).
  std::vector<Glyph> seq_;
  Glyph last_{}, zero_{};
  bool have_zero_ = false;
  bool started_ = false, blank_ = false;
};

}  // namespace star::run

namespace star::run {
// The game-over screen: "GAME OVER" (191x11 at canvas (205,42)) shows as at
// least six separate letter runs of sprite pixels in the rows 42..52 between
// x 200 and 400 (a bird there is one run of ~46 px).
bool dino_game_over_shown(const ImageView& canvas, int scale, const DinoPalette& pal);
}  // namespace star::run
