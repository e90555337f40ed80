// The one interface every game implements (ALE style: one small class per game).
// A game knows nothing of the agent. Time advances only through step(), one
// fixed tick (1/60 s) per call, so a seed fixes every frame bit for bit.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/image.h"
#include "core/keys.h"
#include "core/status.h"

namespace star {

struct GroundTruth;

class Game {
 public:
  virtual ~Game() = default;
  virtual std::string_view name() const = 0;
  virtual int frame_width() const = 0;   // pixels of the rendered frame
  virtual int frame_height() const = 0;
  virtual double tick_seconds() const { return 1.0 / 60.0; }

  virtual void reset(uint64_t seed) = 0;
  // Advances one tick with `keys` held during it.
  virtual void step(KeySet keys) = 0;
  // Draws the current state into `out` (frame_width x frame_height RGB).
  // Pure: rendering twice gives the same pixels and changes no state.
  virtual void render(ImageView out) const = 0;

  virtual double score() const = 0;          // the game's own score (rooftop: metres)
  virtual bool over() const = 0;             // terminated (the runner died)
  virtual std::string cause() const = 0;     // why it is over ("fall", "wall", ...); "" while alive
  virtual int64_t ticks() const = 0;

  virtual std::vector<uint8_t> save() const = 0;
  virtual Status restore(const std::vector<uint8_t>& bytes) = 0;

  // Ground truth for evaluation and training only (never linked by the agent).
  virtual void truth(GroundTruth& out) const = 0;
};

// Makes a game by name; unknown names give an error listing the known ones.
Result<std::unique_ptr<Game>> make_game(std::string_view name);
std::vector<std::string> game_names();

}  // namespace star
