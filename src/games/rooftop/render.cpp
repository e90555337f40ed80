// PLACEHOLDER until the renderer lands (being written now).
#include <cstring>
#include "games/rooftop/rooftop.h"
namespace star::rooftop {
void render_world(const World&, ImageView out) {
  for (int y = 0; y < out.height; ++y) std::memset(out.row(y), 0xb0, out.width * 3);
}
}  // namespace star::rooftop
