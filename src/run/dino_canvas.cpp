#include "run/dino_canvas.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace star::run {

namespace {
bool sprite_like(uint8_t g) { return std::abs(g - 83) < 30 || std::abs(g - 172) < 30; }
}  // namespace

Result<DinoCanvas> find_dino_canvas(const ImageView& w) {
  if (!w.data || w.width < 300 || w.height < 75)
    return Status::error("dino canvas: window capture " + std::to_string(w.width) + "x" + std::to_string(w.height) +
                         " (expected at least 300x75)");
  // The lowest row that is mostly sprite grey is the bottom of the ground line.
  int bottom = -1;
  for (int y = w.height - 1; y >= 0 && bottom < 0; --y) {
    const uint8_t* r = w.row(y);
    int n = 0;
    for (int x = 0; x < w.width; ++x) n += sprite_like(grey_of(r + 3 * x));
    if (n >= w.width * 2 / 5) bottom = y;
  }
  if (bottom < 0)
    return Status::error("dino canvas: no ground line in the " + std::to_string(w.width) + "x" +
                         std::to_string(w.height) + " window (expected the chrome://dino page, game visible)");
  int top = bottom;
  auto long_row = [&](int y) {
    const uint8_t* r = w.row(y);
    int n = 0;
    for (int x = 0; x < w.width; ++x) n += sprite_like(grey_of(r + 3 * x));
    return n >= w.width * 2 / 5;
  };
  while (top > 0 && long_row(top - 1)) --top;
  int x0 = w.width, x1 = -1;
  const uint8_t* r = w.row(top);
  for (int x = 0; x < w.width; ++x)
    if (sprite_like(grey_of(r + 3 * x))) { x0 = std::min(x0, x); x1 = std::max(x1, x); }
  DinoCanvas c;
  c.scale = std::max(1, static_cast<int>(std::lround((x1 - x0 + 1) / 600.0)));
  const int thickness = bottom - top + 1;
  if (thickness != c.scale)
    return Status::error("dino canvas: ground line " + std::to_string(thickness) + " px thick and " +
                         std::to_string(x1 - x0 + 1) + " px long (expected scale x 1 px and scale x 600 px)");
  c.width = 600 * c.scale;
  c.height = 150 * c.scale;
  c.x = x0;
  c.y = top - static_cast<int>(std::lround(kDinoGroundY * c.scale - 0.5));
  if (c.x < 0 || c.y < 0 || c.x + c.width > w.width || c.y + c.height > w.height)
    return Status::error("dino canvas: " + std::to_string(c.width) + "x" + std::to_string(c.height) + " at " +
                         std::to_string(c.x) + "," + std::to_string(c.y) + " is not inside the " +
                         std::to_string(w.width) + "x" + std::to_string(w.height) +
                         " window (expected arcade mode: a window of 600x300 or more)");
  return c;
}

DinoPalette dino_palette(const ImageView& c) {
  std::array<int, 256> h{};
  for (int y = 0; y < c.height; y += 3) {
    const uint8_t* r = c.row(y);
    for (int x = 0; x < c.width; x += 3) ++h[grey_of(r + 3 * x)];
  }
  DinoPalette p;
  p.background = static_cast<uint8_t>(std::max_element(h.begin(), h.end()) - h.begin());
  int best = 0, sprite = p.background;
  for (int v = 0; v < 256; ++v)
    if (std::abs(v - p.background) > 40 && h[v] > best) { best = h[v]; sprite = v; }
  p.sprite = static_cast<uint8_t>(sprite);
  p.contrast = std::abs(sprite - p.background);
  p.night = p.background < p.sprite;
  return p;
}

int dino_scene_changes(const ImageView& a, const ImageView& b, int scale) {
  if (a.width != b.width || a.height != b.height) return a.width * a.height;
  int n = 0;
  const int y0 = 20 * scale;  // below the score and the HI score
  for (int y = y0; y < a.height; y += 2) {
    const uint8_t *ra = a.row(y), *rb = b.row(y);
    for (int x = 0; x < a.width; x += 2) n += std::abs(grey_of(ra + 3 * x) - grey_of(rb + 3 * x)) > 24;
  }
  return n;
}

namespace {
// The score's digits, found from the pixels: the ink columns of the top band
// (canvas rows 0..20) form runs; the rightmost five are the score (the HI
// score is further left). Each glyph is resampled from its own run's box, so
// a narrow "1" is the same glyph wherever it is drawn. (Chromium 156 draws the
// digits at canvas x ~528 every 12 px, not where the 2014 code put them.)
struct Cells {
  bool ok = false;
  std::array<int, 5> x0{}, x1{};  // capture pixels, leftmost digit first
  int top = 0, bottom = 0;
};
Cells digit_cells(const ImageView& c, int s, const DinoPalette& pal) {
  Cells k;
  const int band = std::min(c.height, 20 * s);
  const int half = std::max(1, pal.contrast / 2);
  int top = band, bottom = -1, runs = 0, run_end = 0;
  bool in = false;
  for (int x = c.width - 1; x >= 0 && runs < 5; --x) {
    bool ink = false;
    for (int y = 0; y < band; ++y)
      if (std::abs(grey_of(c.row(y) + 3 * x) - pal.background) > half) {
        ink = true;
        top = std::min(top, y);
        bottom = std::max(bottom, y);
      }
    if (ink && !in) { in = true; run_end = x; }
    if ((!ink || x == 0) && in) {
      in = false;
      k.x0[4 - runs] = ink ? x : x + 1;
      k.x1[4 - runs] = run_end;
      ++runs;
    }
  }
  if (runs < 5 || bottom < top) return k;
  // While the score blinks, the rightmost runs are the HI score's: the score
  // ends within 24 canvas px of the right edge (at ~586 of 600).
  if (k.x1[4] < c.width - 24 * s) return k;
  // Five digits within 5 pitches of 16 canvas px at most: else it is not the score.
  if (k.x1[4] - k.x0[0] > 80 * s || k.x1[4] - k.x0[0] < 40 * s) return k;
  k.top = top;
  k.bottom = bottom;
  k.ok = true;
  return k;
}
}  // namespace

DigitReader::Glyph DigitReader::glyph(const ImageView& c, int s, const DinoPalette& pal, int i) {
  Glyph g{};
  const Cells k = digit_cells(c, s, pal);
  if (!k.ok) return g;
  const int half = std::max(1, pal.contrast / 2);
  // Resampled from the run's box: the arcade scale is not exactly 2 (pixels
  // double unevenly), so the same digit in another place differs by a few
  // bits; in the same place it is the same bits.
  const double cw = k.x1[i] - k.x0[i] + 1, ch = k.bottom - k.top + 1;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const int px = k.x0[i] + static_cast<int>((x + 0.5) * cw / kW);
      const int py = k.top + static_cast<int>((y + 0.5) * ch / kH);
      if (px >= c.width || py >= c.height) continue;
      g[y * kW + x] = std::abs(grey_of(c.row(py) + 3 * px) - pal.background) > half;
    }
  return g;
}

namespace {
int distance(const DigitReader::Glyph& a, const DigitReader::Glyph& b) {
  int d = 0;
  for (size_t i = 0; i < a.size(); ++i) d += a[i] != b[i];
  return d;
}
int ink(const DigitReader::Glyph& a) {
  int n = 0;
  for (auto v : a) n += v;
  return n;
}
// Of 130 bits: the same glyph in the same place differs by a few at most (kSame);
// the same digit in another place by up to ~kNear (uneven pixel doubling).
constexpr int kSame = 4, kNear = 22;
}  // namespace

bool DigitReader::complete() const { return known() == 10; }
int DigitReader::known() const { return static_cast<int>(std::count(have_.begin(), have_.end(), true)); }

bool DigitReader::learn(const ImageView& c, int s) {
  if (complete()) return true;
  const DinoPalette pal = dino_palette(c);
  if (pal.contrast < 100) return false;  // fading: not a clean glyph
  const Glyph last = glyph(c, s, pal, kDigits - 1), tens = glyph(c, s, pal, kDigits - 2);
  // Every 100 points the digits blink, frozen on the round number: the first
  // glyph the last place shows after a blank is a 0.
  if (ink(last) < 10 || ink(tens) < 10) {
    blank_ = true;
    return false;
  }
  if (blank_) {
    zero_ = last;
    have_zero_ = true;
    blank_ = false;
  }
  if (started_ && distance(last, last_) <= kSame) return false;
  started_ = true;
  last_ = last;
  if (seq_.size() >= 256) seq_.erase(seq_.begin());  // a window of the latest changes (learning only)
  seq_.push_back(last);
  if (!have_zero_) return false;
  // Ten distinct glyphs in a row from a 0 (counting without a skip) are 0..9.
  for (size_t i = 0; i + 10 <= seq_.size(); ++i) {
    if (distance(seq_[i], zero_) > kSame) continue;
    bool distinct = true;
    for (size_t a = i; a < i + 10 && distinct; ++a)
      for (size_t b = a + 1; b < i + 10; ++b) distinct &= distance(seq_[a], seq_[b]) > kSame;
    if (!distinct) continue;  // a skipped digit (a slow frame, or the jump after a blink)
    for (int d = 0; d < 10; ++d) {
      t_[d] = seq_[i + d];
      have_[d] = true;
    }
    return true;
  }
  return false;
}

int DigitReader::read(const ImageView& c, int s) const {
  if (!complete()) return -1;
  const DinoPalette pal = dino_palette(c);
  if (pal.contrast < 60) return -1;
  int v = 0;
  for (int i = 0; i < kDigits; ++i) {
    const Glyph g = glyph(c, s, pal, i);
    int best = -1, bd = kNear + 1;
    for (int d = 0; d < 10; ++d) {
      const int dd = distance(g, t_[d]);
      if (dd < bd) { bd = dd; best = d; }
    }
    if (best < 0) return -1;
    v = v * 10 + best;
  }
  return v;
}

Status DigitReader::save(const std::string& path) const {
  if (!complete()) return Status::error("digits: only " + std::to_string(known()) + " of 10 templates learned");
  std::ofstream f(path);
  if (!f) return Status::error("digits: cannot write " + path);
  f << "# dino score digit templates, 10x13 each, learned from the counter by star-rt collect screen\n";
  for (int d = 0; d < 10; ++d) {
    f << "digit " << d << "\n";
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW; ++x) f << static_cast<int>(t_[d][y * kW + x]);
      f << "\n";
    }
  }
  return f ? Status::ok() : Status::error("digits: writing " + path + " failed");
}

Result<DigitReader> DigitReader::load(const std::string& path) {
  std::ifstream f(path);
  if (!f) return Status::error("digits: cannot read " + path + " (expected a file written by star-rt collect screen)");
  DigitReader r;
  std::string line;
  int d = -1, y = 0, lineno = 0;
  while (std::getline(f, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#') continue;
    if (line.rfind("digit ", 0) == 0) {
      d = std::atoi(line.c_str() + 6);
      y = 0;
      if (d < 0 || d > 9) return Status::error(path + ":" + std::to_string(lineno) + ": digit " + line.substr(6) + " (expected 0-9)");
      continue;
    }
    if (d < 0 || y >= kH || static_cast<int>(line.size()) != kW)
      return Status::error(path + ":" + std::to_string(lineno) + ": expected 'digit N' then 13 rows of 10 0/1");
    for (int x = 0; x < kW; ++x) r.t_[d][y * kW + x] = line[x] == '1';
    if (++y == kH) r.have_[d] = true;
  }
  if (!r.complete()) return Status::error(path + ": " + std::to_string(r.known()) + " of 10 digits (expected all ten)");
  return r;
}

}  // namespace star::run

namespace star::run {
bool dino_game_over_shown(const ImageView& c, int s, const DinoPalette& pal) {
  if (pal.contrast < 60 || c.width < 400 * s || c.height < 53 * s) return false;
  std::array<bool, 200> col{};
  for (int y = 42; y <= 52; ++y) {
    const uint8_t* r = c.row(y * s + s / 2);
    for (int x = 200; x < 400; ++x)
      col[x - 200] = col[x - 200] || std::abs(grey_of(r + 3 * (x * s + s / 2)) - pal.background) > pal.contrast / 2;
  }
  int runs = 0, width = 0;
  for (int i = 0; i < 200; ++i) {
    if (col[i]) ++width;
    if ((!col[i] || i == 199) && width > 0) { runs += width <= 14; width = 0; }
  }
  return runs >= 6;
}
}  // namespace star::run
