#include "vision/types.h"

#include <cmath>

namespace star::vision {
float LineSegment::length() const { return std::hypot(x2 - x1, y2 - y1); }
}  // namespace star::vision
