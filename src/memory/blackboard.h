// vWM blackboard: this frame's attentional sample (paper, "vWM"): the lines and
// objects the VH found, the salient maxima, and where the gaze was. Every
// executive reads it. Capacities are the paper's bounds (10 lines, 100 maxima)
// with headroom; clear() keeps the storage, so refilling it each frame does not
// allocate once the first frame has sized it.
#pragma once
#include <cstdint>
#include <vector>

#include "vision/types.h"

namespace star::memory {

struct Blackboard {
  static constexpr int kMaxLines = 32;       // paper: at most 10 lines >= 100 px
  static constexpr int kMaxMaxima = 128;     // paper: at most 100 salient points
  static constexpr int kMaxDetections = 64;  // paper: flocks give up to 50

  int64_t frame_index = -1;   // -1: empty
  double time_s = 0.0;        // observation time of the frame
  int width = 0, height = 0;  // frame pixels
  float gaze_x = 0, gaze_y = 0;  // fixation the frame was foveated at
  std::vector<vision::LineSegment> lines;
  std::vector<vision::SalientPoint> maxima;
  std::vector<vision::Detection> detections;

  Blackboard();
  void clear();  // empties the sample, keeps capacity
  // Copies another record into this one without allocating when capacities suffice.
  void assign(const Blackboard& other);
  bool empty() const { return frame_index < 0; }
};

}  // namespace star::memory
