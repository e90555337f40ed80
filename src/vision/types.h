// What the visual hierarchy writes to the blackboard each frame. All
// coordinates are in the agent's frame pixels (after frame preparation).
#pragma once
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "vision/curves.h"

namespace star::vision {

struct LineSegment {
  float x1 = 0, y1 = 0, x2 = 0, y2 = 0;  // endpoints, x1 <= x2
  // What lies at and under it (line_surface.h): 0 not judged, 1 figure, -1 ground.
  int8_t surface = 0;
  float length() const;
};

struct SalientPoint {
  float x = 0, y = 0;
  float saliency = 0;  // self-information, nats (natural log), after priming
};

// A localised object: the mean-shift centroid of one class's patch votes.
struct Detection {
  int class_id = 0;     // index into the game's classifier classes
  float x = 0, y = 0;   // centroid
  float confidence = 0; // share of the cluster's points voting for class_id
  int votes = 0;        // points in the cluster
};

// One patch centre sampled around a salient point, with the CNN's verdict.
struct SampledPoint {
  float x = 0, y = 0;
  int maximum = 0;       // index into VisionOutput::maxima it was drawn around
  int class_id = -1;     // -1 when no classifier ran
  float confidence = 0;  // the classifier's probability for class_id
};

// Wall-clock time of each feed-forward stage of one frame, milliseconds.
struct StageTimings {
  double prep = 0, foveate = 0, edges_lines = 0, saliency = 0, maxima = 0, classify = 0,
         cluster = 0, total = 0;
};

// Everything one feed-forward pass produces. Buffers are reused frame to frame.
struct VisionOutput {
  std::vector<LineSegment> lines;
  std::vector<TracedCurve> curves;  // platform tops, when the pass traces curves (left to right)
  std::vector<SalientPoint> maxima;
  std::vector<SampledPoint> samples;
  std::vector<Detection> detections;
  // AIM self-information (CV_32F, nats) at the AIM working scale: one cell
  // covers saliency_scale prepared-frame pixels in each direction.
  cv::Mat saliency;
  float saliency_scale = 1;
  StageTimings timings;
};

}  // namespace star::vision
