// Ground truth, in screen (frame pixel) coordinates, for evaluation and
// training tools only. The agent's targets never include this header.
#pragma once
#include <string>
#include <vector>

namespace star {

struct Box {
  double x = 0, y = 0, w = 0, h = 0;  // top-left corner and size, frame pixels
  double cx() const { return x + w / 2; }
  double cy() const { return y + h / 2; }
  bool contains(double px, double py) const { return px >= x && px < x + w && py >= y && py < y + h; }
};

struct TruthObject {
  std::string kind;   // "crate", "bomb", "star", "fairy", ...
  int class_id = 0;   // index into the game's classifier classes
  Box box;            // the drawn contour's bounding box
  Box hitbox;         // what collides (may be much smaller than the art)
  bool active = true; // false for flying/destroyed ones that no longer matter
};

struct TruthSurface {
  // A walkable top edge from left to right. Rooftop roofs are two points;
  // curved platforms have many.
  std::vector<std::pair<double, double>> top;
  // The rock's underside at the same x as `top` (unicorn platforms float);
  // empty where a surface has no visible underside (rooftop roofs).
  std::vector<std::pair<double, double>> bottom;
  bool solid_left_wall = true;  // its left end is a wall one can hit
  std::string kind;             // "roof", "hallway", "crane", "collapse", "bomb"...
};

struct GroundTruth {
  Box player;                    // runner / unicorn / dino draw box
  Box player_hitbox;
  // The drawn torso (unicorn: the barrel, without head, neck, legs and tail);
  // w == 0 where a game gives none. The paper finds the player "within 1/4 of
  // its height from the centre of its torso": perceive measures from this
  // box's centre when given, else from the draw box's.
  Box player_torso;
  std::string player_state;      // "run", "jump", "fall", "stumble", "dead"
  bool player_visible = true;    // false while hidden (explosions)
  std::vector<TruthObject> objects;
  std::vector<TruthSurface> surfaces;
  double scroll_speed = 0;       // true scroll speed, frame pixels per second (leftward)
  // The player's running speed in frame px/s: the scroll less what a camera
  // that springs back to the player adds (equal to scroll_speed where none does).
  double run_speed = 0;
  double shake_y = 0;            // vertical shake offset, frame pixels
  // Obstacles the player has run into and survived this run (rooftop: crates,
  // each a 30% loss of speed); -1 where a game does not count them.
  int obstacle_hits = -1;
  double camera_x = 0, camera_y = 0;  // world coordinates of the view's top-left
  double scale = 1;              // frame pixels per world pixel
};

}  // namespace star
