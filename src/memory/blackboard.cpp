#include "memory/blackboard.h"

namespace star::memory {

Blackboard::Blackboard() {
  lines.reserve(kMaxLines);
  maxima.reserve(kMaxMaxima);
  detections.reserve(kMaxDetections);
}

void Blackboard::clear() {
  frame_index = -1;
  time_s = 0.0;
  lines.clear();
  maxima.clear();
  detections.clear();
}

void Blackboard::assign(const Blackboard& o) {
  frame_index = o.frame_index;
  time_s = o.time_s;
  width = o.width;
  height = o.height;
  gaze_x = o.gaze_x;
  gaze_y = o.gaze_y;
  // vector::assign reuses the existing buffer when it is large enough.
  lines.assign(o.lines.begin(), o.lines.end());
  maxima.assign(o.maxima.begin(), o.maxima.end());
  detections.assign(o.detections.begin(), o.detections.end());
}

}  // namespace star::memory
