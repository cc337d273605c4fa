#include "fluid_solver/contact_closure.hpp"

#include <algorithm>
#include <cmath>

#include "fluid_solver/cut_geometry.hpp"

namespace asperity::fluid {
using Vec2 = Eigen::Vector2d;

Vec2 nearest_point(const Vec2& p, const std::vector<Vec2>& x) {
  Vec2 best = x.front();
  const size_t n = x.size();
  for (size_t k = 0; k < n; ++k) {
    const Vec2 &a = x[k], e = x[(k + 1) % n] - a;
    const double s = e.squaredNorm() > 0 ? std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0) : 0.0;
    if ((a + s * e - p).norm() < (best - p).norm()) best = a + s * e;
  }
  return best;
}

double signed_distance(const Vec2& p, const std::vector<Vec2>& x) {
  double d = 1e300;
  bool inside = false;
  const size_t n = x.size();
  for (size_t k = 0; k < n; ++k) {
    const Vec2 &a = x[k], &b = x[(k + 1) % n];
    const Vec2 e = b - a;
    const double s = e.squaredNorm() > 0 ? std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0) : 0.0;
    d = std::min(d, (a + s * e - p).norm());
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < a.x() + (p.y() - a.y()) / (b.y() - a.y()) * e.x())
      inside = !inside;  // crossing number
  }
  return inside ? -d : d;
}

void close_contact_gap(const ContactClosure& c, std::vector<Vec2>& slave_x, const std::vector<Vec2>& master_x) {
  const size_t n = slave_x.size();
  const double sign = cut::polygon_area(slave_x) > 0 ? 1 : -1;  // outward = sign * (e_y, -e_x)
  const std::vector<Vec2> x = slave_x;                           // normals and gaps of the unmoved outline
  std::vector<char> on(n, 0);
  for (int k : c.vertices) on[size_t(k)] = 1;
  for (int k : c.vertices) {
    // The normal of the contact boundary: its segments at the vertex only.
    const size_t kp = (size_t(k) + n - 1) % n, kn = (size_t(k) + 1) % n;
    Vec2 normal = Vec2::Zero(), along = Vec2::Zero();
    int segments = 0;
    for (auto [a, b] : {std::pair{kp, size_t(k)}, std::pair{size_t(k), kn}}) {
      const Vec2 e = x[b] - x[a];
      if (!on[a] || !on[b] || e.norm() == 0) continue;
      normal += sign * Vec2(e.y(), -e.x()).normalized(), ++segments;
      along = (a == size_t(k) ? e : Vec2(-e)).normalized();  // into the contact boundary
    }
    if (segments == 0 || normal.norm() == 0) continue;
    normal.normalize();
    const bool active = !c.active.empty() && c.active[size_t(k)];
    // Flags known: the broker decides what is closed (it carries the pore pressure there); an
    // open node is wetted where it is, so that no gap is left where neither pushes.
    if (c.flags_known && !active) continue;
    const double g = signed_distance(x[size_t(k)], master_x);
    const double by = active ? c.reach : std::clamp(c.reach - g, 0.0, c.reach);
    if (segments == 1) {
      // An end, where a wetted side meets the contact boundary: into the master diagonally, so
      // that the side keeps its length and no wedge of fluid opens under the master's edge; when
      // active, onto the master and only `end_overlap` into it (what it moves exposes or covers
      // the master's edge: the force error is the ambient pressure times that length).
      const Vec2 diagonal = (normal + along).normalized();
      if (active) slave_x[size_t(k)] = nearest_point(x[size_t(k)], master_x) + c.end_overlap * diagonal;
      else slave_x[size_t(k)] += by * diagonal;
    } else if (active) {
      slave_x[size_t(k)] = nearest_point(x[size_t(k)], master_x) + c.reach * normal;
    } else {
      slave_x[size_t(k)] += by * normal;
    }
  }
}

}  // namespace asperity::fluid
