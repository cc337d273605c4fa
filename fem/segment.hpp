#pragma once
// Where a point projects onto a segment: the parameter along it (0 at a, 1 at b), clamped to the
// segment, and the nearest point. A segment of zero length gives a.
#include <Eigen/Dense>

#include <algorithm>

namespace asperity {

inline double segment_parameter(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  const double len2 = (b - a).squaredNorm();
  return len2 > 0 ? std::clamp((p - a).dot(b - a) / len2, 0.0, 1.0) : 0.0;
}

inline Eigen::Vector2d nearest_on_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                          const Eigen::Vector2d& p) {
  return a + segment_parameter(a, b, p) * (b - a);
}

}  // namespace asperity
