#include "run/dino_game.h"

#include <algorithm>
#include <cstring>

namespace star::run {

DinoGameTracker::Event DinoGameTracker::update(const ImageView& c, double t) {
  if (prev_.width != c.width || prev_.height != c.height) {
    prev_ = RgbImage(c.width, c.height);
    have_prev_ = false;
  }
  Event ev = Event::None;
  pal_ = dino_palette(c);
  if (pal_.night) ++night_frames_;
  // A moving picture: the ground, clouds and obstacles scroll at >= 6 px per 60 Hz frame.
  const bool moving = have_prev_ && dino_scene_changes(prev_.view(), c, scale_) > 12;
  if (moving) {
    last_move_s_ = t;
    // GAME OVER appearing is a change too: a new game only once it is gone.
    if (!running_ && !dino_game_over_shown(c, scale_, pal_)) {
      running_ = true;
      started_s_ = t;
      score_ = -1;
      ev = Event::Started;
    }
  }
  if (running_ && digits_) {
    const int s = digits_->read(c, scale_);
    if (s >= 0) score_ = std::max(score_, s);
  }
  if (running_ && !moving && t - last_move_s_ >= still_s_ && dino_game_over_shown(c, scale_, pal_)) {
    running_ = false;
    ev = Event::Over;
  }
  for (int y = 0; y < c.height; ++y) std::memcpy(prev_.view().row(y), c.row(y), static_cast<size_t>(c.width) * 3);
  have_prev_ = true;
  return ev;
}

}  // namespace star::run

#include <chrono>
#include <thread>

#include "run/screen_runner.h"

namespace star::run {
Result<DinoCanvas> start_dino_and_find_canvas(ScreenRunner& runner, double timeout_s) {
  if (Status s = runner.focus(); !s) return s;
  if (Status s = runner.keyboard().tap("space", 0.05); !s) return s;
  // The first game ends at the first cactus (2-3 s): its still game-over
  // picture shows the canvas at its final place and scale. Two looks 300 ms
  // apart must agree, pixels included.
  RgbImage whole, before;
  Result<DinoCanvas> c = Status::error("dino canvas: not found");
  const auto t0 = std::chrono::steady_clock::now();
  bool settled = false;
  while (!settled && std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < timeout_s) {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    if (Status s = runner.set_region({}); !s) return s;
    if (Status s = runner.grab_window(whole); !s) return s;
    auto found = find_dino_canvas(whole.view());
    settled = found && c && found->x == c->x && found->y == c->y && found->scale == c->scale &&
              before.width == whole.width && before.height == whole.height && before.pixels == whole.pixels;
    c = found;
    std::swap(before, whole);
  }
  if (!c) return c.status();
  if (!settled) return Status::error("dino canvas: the game did not come to rest within " + std::to_string(timeout_s) + " s");
  if (Status s = runner.set_region({c->x, c->y, c->width, c->height}); !s) return s;
  return c;
}
}  // namespace star::run
