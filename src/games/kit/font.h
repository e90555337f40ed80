// A small bitmap font of our own (5x7 cells, 1 px spacing) for HUDs and
// game-over text: A-Z, 0-9, lower-case 'm' (metres), space and . , ! - : ' ?
// Other lower-case letters draw as capitals; unknown characters as a box.
#pragma once
#include <string_view>

#include "games/kit/bitmap.h"

namespace star::kit {

inline constexpr int kGlyphW = 5, kGlyphH = 7, kGlyphAdvance = 6;

// Width in pixels of `text` drawn at `scale` (no trailing spacing).
int text_width(std::string_view text, int scale = 1);
// Draws text with its top-left at (x, y), each font pixel a scale x scale block.
void draw_text(Bitmap& dst, std::string_view text, int x, int y, uint8_t c, int scale = 1);
// As draw_text with a 1-font-pixel outline in `outline` around every stroke.
void draw_text_outlined(Bitmap& dst, std::string_view text, int x, int y, uint8_t c, uint8_t outline, int scale = 1);

}  // namespace star::kit
