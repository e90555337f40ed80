// `star-rt eval --screen dino`: plays Chromium's dino game in real time through
// the screen adapter and scores each game from the canvas digits (pixels only).
// Launches Chromium (a private Xvfb when DISPLAY is unset), finds the canvas,
// and lets the agent play: restarting after a crash is the agent's job (its
// program); if it has not restarted `restart_wait_s` after a crash, the
// evaluator presses Space itself and counts it. A game that reaches
// `max_minutes` is truncated there and the page reloaded for the next one.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "agent/frame_agent.h"
#include "core/json.h"
#include "core/status.h"

namespace star::run {

struct DinoEvalDef {
  int games = 5;
  double max_minutes = 10;        // per game
  std::string chromium = "chromium";
  std::string digits_path;        // default: <data>/models/dino/digits.txt
  double restart_wait_s = 4;
  // The first game starts this long after Chromium was launched: ~44 s after
  // its start Chromium 156 froze the page for ~0.4 s, every time (4 of 4
  // first games, session 9: the obstacles jumped 350 px and the game ended
  // at 250-270 points, 26-28 s in).
  double settle_s = 60;
  std::function<void(const Frame&)> show;  // each captured frame (a window); may be empty
  std::function<void(const Json&)> on_game;  // each finished game's record
};

struct DinoGameRecord {
  int game = 0;
  int score = -1;         // read from the digits; -1 if unreadable
  double seconds = 0;     // wall clock from the first movement to the crash
  bool truncated = false;
  int night_frames = 0;
};
Json to_json(const DinoGameRecord& r);

// Returns the summary: per-game records, best, mean, capture and stage times.
Result<Json> eval_dino_screen(FrameAgent& agent, const DinoEvalDef& def);

}  // namespace star::run
