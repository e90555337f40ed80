// Converting captured X11 pixels into the agent's RGB view. This is the one
// copy of a capture: the server writes the shared segment, we convert from it.
#pragma once
#include <cstddef>  // core/image.h uses size_t
#include <cstdint>

#include "core/image.h"

namespace star::screen {

// Byte offsets of R, G and B inside a 4-byte pixel (little-endian BGRX: 2,1,0).
struct Pixel32Layout {
  int r = 2, g = 1, b = 0;
};

// Converts a w x h block of 4-byte pixels (rows src_stride bytes apart) into
// out's top-left w x h (out must be at least that big). The BGRX layout takes a
// fast path; any other byte layout a plain one.
void convert_pixel32_to_rgb(const uint8_t* src, int src_stride, int w, int h, Pixel32Layout layout,
                            ImageView out);

}  // namespace star::screen
