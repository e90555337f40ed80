// The dino game's course as the evaluator sees it, from pixels only: a game
// starts when the picture starts moving and is over when it has stood still
// for `still_s` with GAME OVER shown; the score is read from the canvas digits
// (DigitReader) on the still frame, else the highest clean read while running
// (the digits blank during the 100-point flashes).
#pragma once
#include "core/image.h"
#include "run/dino_canvas.h"

namespace star::run {

class DinoGameTracker {
 public:
  enum class Event { None, Started, Over };
  DinoGameTracker(int scale, const DigitReader* digits, double still_s = 0.25)
      : scale_(scale), digits_(digits), still_s_(still_s) {}
  // Feed every captured canvas frame (t_s: its capture time).
  Event update(const ImageView& canvas, double t_s);
  bool running() const { return running_; }
  double started_s() const { return started_s_; }
  double last_move_s() const { return last_move_s_; }
  int score() const { return score_; }            // the current game's (last) score; -1 unknown
  const DinoPalette& palette() const { return pal_; }
  int night_frames() const { return night_frames_; }

 private:
  int scale_;
  const DigitReader* digits_;
  double still_s_;
  RgbImage prev_;
  bool have_prev_ = false, running_ = false;
  double started_s_ = 0, last_move_s_ = 0;
  int score_ = -1, night_frames_ = 0;
  DinoPalette pal_;
};

}  // namespace star::run

namespace star::run {
class ScreenRunner;
// Before the first game the page shows a small dino and no ground line; the
// first Space starts the game and the intro widens the canvas to its arcade
// size. Presses Space, waits for that first game to end by itself (the
// game-over picture is still), finds the canvas in it (up to timeout_s), and
// captures only the canvas from then on. The next game is the caller's.
Result<DinoCanvas> start_dino_and_find_canvas(ScreenRunner& runner, double timeout_s = 12);
}  // namespace star::run
