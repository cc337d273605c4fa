#pragma once
// Contact search: a bounding-volume tree (axis-aligned boxes, median split) over the segments of a
// surface, queried with the inflated box of another segment.
#include <Eigen/Dense>

#include <array>
#include <vector>

namespace asperity::contact {

struct Box {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = Eigen::Vector2d::Constant(-1e300);
  void add(const Eigen::Vector2d& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); }
  void inflate(double d) { lo.array() -= d, hi.array() += d; }
  bool overlaps(const Box& o) const { return (lo.array() <= o.hi.array()).all() && (o.lo.array() <= hi.array()).all(); }
};

class SegmentTree {
 public:
  SegmentTree(const std::vector<Eigen::Vector2d>& x, const std::vector<std::array<int, 2>>& segments);
  // Segments whose box overlaps `query` (appended to `out`).
  void query(const Box& query, std::vector<int>& out) const;

 private:
  struct Node {
    Box box;
    int left = -1, right = -1;  // children, or -1 for a leaf
    int first = 0, count = 0;   // leaf: range in order_
  };
  int build(int first, int count, std::vector<Eigen::Vector2d>& centres, int depth);
  std::vector<Box> boxes_;
  std::vector<int> order_;
  std::vector<Node> nodes_;
};

}  // namespace asperity::contact
