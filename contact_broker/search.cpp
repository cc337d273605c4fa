#include "contact_broker/search.hpp"

#include <algorithm>

namespace asperity::contact {

SegmentTree::SegmentTree(const std::vector<Eigen::Vector2d>& x, const std::vector<std::array<int, 2>>& segments) {
  std::vector<Eigen::Vector2d> centres;
  for (const auto& s : segments) {
    Box b;
    b.add(x[size_t(s[0])]);
    b.add(x[size_t(s[1])]);
    boxes_.push_back(b);
    centres.push_back(0.5 * (x[size_t(s[0])] + x[size_t(s[1])]));
    order_.push_back(int(order_.size()));
  }
  if (!segments.empty()) build(0, int(segments.size()), centres, 0);
}

int SegmentTree::build(int first, int count, std::vector<Eigen::Vector2d>& centres, int depth) {
  Node n;
  for (int i = first; i < first + count; ++i) {
    n.box.add(boxes_[size_t(order_[size_t(i)])].lo);
    n.box.add(boxes_[size_t(order_[size_t(i)])].hi);
  }
  const int id = int(nodes_.size());
  nodes_.push_back(n);
  if (count <= 4) {
    nodes_[size_t(id)].first = first;
    nodes_[size_t(id)].count = count;
    return id;
  }
  // Split at the median of the longer side of the box.
  Eigen::Vector2d ext = n.box.hi - n.box.lo;
  int axis = ext.x() >= ext.y() ? 0 : 1;
  auto begin = order_.begin() + first, mid = begin + count / 2, end = begin + count;
  std::nth_element(begin, mid, end, [&](int a, int b) { return centres[size_t(a)][axis] < centres[size_t(b)][axis]; });
  int left = build(first, count / 2, centres, depth + 1);
  int right = build(first + count / 2, count - count / 2, centres, depth + 1);
  nodes_[size_t(id)].left = left;
  nodes_[size_t(id)].right = right;
  return id;
}

void SegmentTree::query(const Box& q, std::vector<int>& out) const {
  if (nodes_.empty()) return;
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const Node& n = nodes_[size_t(stack.back())];
    stack.pop_back();
    if (!n.box.overlaps(q)) continue;
    if (n.left < 0) {
      for (int i = n.first; i < n.first + n.count; ++i)
        if (boxes_[size_t(order_[size_t(i)])].overlaps(q)) out.push_back(order_[size_t(i)]);
    } else {
      stack.push_back(n.left);
      stack.push_back(n.right);
    }
  }
}

}  // namespace asperity::contact
