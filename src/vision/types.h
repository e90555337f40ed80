// What the visual hierarchy writes to the blackboard each frame. All
// coordinates are in the agent's frame pixels (after frame preparation).
#pragma once
#include <cstdint>

namespace star::vision {

struct LineSegment {
  float x1 = 0, y1 = 0, x2 = 0, y2 = 0;  // endpoints, x1 <= x2
  float length() const;
};

struct SalientPoint {
  float x = 0, y = 0;
  float saliency = 0;  // self-information, bits
};

// A localised object: the mean-shift centroid of one class's patch votes.
struct Detection {
  int class_id = 0;     // index into the game's classifier classes
  float x = 0, y = 0;   // centroid
  float confidence = 0; // share of the cluster's points voting for class_id
  int votes = 0;        // points in the cluster
};

}  // namespace star::vision
