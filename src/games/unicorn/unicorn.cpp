#include "games/unicorn/unicorn.h"

#include <cstring>

namespace star::unicorn {

Unicorn::Unicorn() { reset(0); }

void Unicorn::reset(uint64_t seed) { reset_world(world_, seed); }
void Unicorn::step(KeySet keys) { step_world(world_, keys); }
void Unicorn::render(ImageView out) const { render_world(world_, out); }

double Unicorn::score() const {
  double total = 0;
  for (int i = 0; i < world_.wish; ++i) total += world_.wish_scores[i];
  return total + wish_score(world_);
}

std::string Unicorn::cause() const {
  switch (world_.cause) {
    case Cause::None: return "";
    case Cause::Fall: return "fall";
    case Cause::Wall: return "wall";
    case Cause::Star: return "star";
  }
  return "";
}

// Saved bytes: a magic tag, the World's size, then the World itself.
namespace {
constexpr uint32_t kMagic = 0x4E43494E;  // "NICN"
}

std::vector<uint8_t> Unicorn::save() const {
  std::vector<uint8_t> out(8 + sizeof(World));
  uint32_t size = sizeof(World);
  std::memcpy(out.data(), &kMagic, 4);
  std::memcpy(out.data() + 4, &size, 4);
  std::memcpy(out.data() + 8, &world_, sizeof(World));
  return out;
}

Status Unicorn::restore(const std::vector<uint8_t>& bytes) {
  uint32_t magic = 0, size = 0;
  if (bytes.size() >= 8) {
    std::memcpy(&magic, bytes.data(), 4);
    std::memcpy(&size, bytes.data() + 4, 4);
  }
  if (bytes.size() != 8 + sizeof(World) || magic != kMagic || size != sizeof(World))
    return Status::error("unicorn save state: expected " + std::to_string(8 + sizeof(World)) +
                         " bytes from this build, got " + std::to_string(bytes.size()));
  World w;
  std::memcpy(static_cast<void*>(&w), bytes.data() + 8, sizeof(World));
  if (w.version != World{}.version) return Status::error("unicorn save state: unknown version " + std::to_string(w.version));
  world_ = w;
  return Status::ok();
}

}  // namespace star::unicorn
