#include "solid_solver/state_transfer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "fem/errors.hpp"
#include "fem/segment.hpp"

namespace asperity::solid {
namespace {

constexpr double kXi[4] = {-1, 1, 1, -1}, kEta[4] = {-1, -1, 1, 1};

std::array<double, 4> shape(double xi, double eta) {
  std::array<double, 4> N;
  for (int a = 0; a < 4; ++a) N[size_t(a)] = 0.25 * (1 + kXi[a] * xi) * (1 + kEta[a] * eta);
  return N;
}

// Reference coordinates of p in cell c (Newton on the bilinear map; outside the cell they lie
// outside [-1, 1]^2) and the distance from p to the cell (0 inside).
struct Location {
  double xi = 0, eta = 0, gap = std::numeric_limits<double>::infinity();
};

Location locate_in(const QuadMesh& m, int c, const Vec2& p) {
  const auto& cell = m.cells[size_t(c)];
  auto map = [&](double xi, double eta) {
    const auto N = shape(xi, eta);
    Vec2 x = Vec2::Zero();
    for (int a = 0; a < 4; ++a) x += N[size_t(a)] * m.nodes[size_t(cell[size_t(a)])];
    return x;
  };
  Location l;
  for (int it = 0; it < 30; ++it) {
    Eigen::Matrix2d J = Eigen::Matrix2d::Zero();
    for (int a = 0; a < 4; ++a) {
      const Vec2& X = m.nodes[size_t(cell[size_t(a)])];
      J.col(0) += 0.25 * kXi[a] * (1 + kEta[a] * l.eta) * X;
      J.col(1) += 0.25 * kEta[a] * (1 + kXi[a] * l.xi) * X;
    }
    const Vec2 step = J.partialPivLu().solve(p - map(l.xi, l.eta));
    l.xi += step.x(), l.eta += step.y();
    if (!std::isfinite(l.xi) || !std::isfinite(l.eta)) return {};
    if (step.norm() < 1e-13) break;
  }
  const double cx = std::clamp(l.xi, -1.0, 1.0), ce = std::clamp(l.eta, -1.0, 1.0);
  const double tol = 1e-10;
  l.gap = std::abs(l.xi) <= 1 + tol && std::abs(l.eta) <= 1 + tol ? 0.0 : (map(cx, ce) - p).norm();
  l.xi = cx, l.eta = ce;
  return l;
}

// Cells binned by their bounding boxes on a uniform grid of about one cell per bin.
class CellBins {
 public:
  explicit CellBins(const QuadMesh& m) {
    lo_ = hi_ = m.nodes.front();
    for (const Vec2& x : m.nodes) lo_ = lo_.cwiseMin(x), hi_ = hi_.cwiseMax(x);
    Vec2 mean = Vec2::Zero();
    for (const auto& c : m.cells) mean += box_hi(m, c) - box_lo(m, c);
    mean /= double(m.cells.size());
    const Vec2 ext = hi_ - lo_;
    nx_ = std::clamp(int(ext.x() / std::max(mean.x(), 1e-300)), 1, 4096);
    ny_ = std::clamp(int(ext.y() / std::max(mean.y(), 1e-300)), 1, 4096);
    bins_.resize(size_t(nx_ * ny_));
    for (int c = 0; c < int(m.cells.size()); ++c) {
      const auto [i0, j0] = bin(box_lo(m, m.cells[size_t(c)]));
      const auto [i1, j1] = bin(box_hi(m, m.cells[size_t(c)]));
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) bins_[size_t(j * nx_ + i)].push_back(c);
    }
  }
  // Cells whose bins are within one bin of p's.
  std::vector<int> near(const Vec2& p) const {
    const auto [pi, pj] = bin(p);
    std::vector<int> out;
    for (int j = std::max(pj - 1, 0); j <= std::min(pj + 1, ny_ - 1); ++j)
      for (int i = std::max(pi - 1, 0); i <= std::min(pi + 1, nx_ - 1); ++i)
        out.insert(out.end(), bins_[size_t(j * nx_ + i)].begin(), bins_[size_t(j * nx_ + i)].end());
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

 private:
  static Vec2 box_lo(const QuadMesh& m, const std::array<int, 4>& c) {
    Vec2 v = m.nodes[size_t(c[0])];
    for (int a : c) v = v.cwiseMin(m.nodes[size_t(a)]);
    return v;
  }
  static Vec2 box_hi(const QuadMesh& m, const std::array<int, 4>& c) {
    Vec2 v = m.nodes[size_t(c[0])];
    for (int a : c) v = v.cwiseMax(m.nodes[size_t(a)]);
    return v;
  }
  std::pair<int, int> bin(const Vec2& p) const {
    const Vec2 ext = (hi_ - lo_).cwiseMax(Vec2::Constant(1e-300));
    const int i = std::clamp(int((p.x() - lo_.x()) / ext.x() * nx_), 0, nx_ - 1);
    const int j = std::clamp(int((p.y() - lo_.y()) / ext.y() * ny_), 0, ny_ - 1);
    return {i, j};
  }
  Vec2 lo_, hi_;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> bins_;
};

// Half the length of the facets at every node: the share of the boundary a nodal force acts on.
std::vector<double> node_lengths(const std::vector<Vec2>& nodes, const std::vector<std::array<int, 2>>& facets) {
  std::vector<double> w(nodes.size(), 0.0);
  for (const auto& f : facets) {
    const double half = 0.5 * (nodes[size_t(f[1])] - nodes[size_t(f[0])]).norm();
    w[size_t(f[0])] += half, w[size_t(f[1])] += half;
  }
  return w;
}

}  // namespace

std::vector<double> interpolate_nodal(const QuadMesh& from, std::span<const double> values, int comps,
                                      const std::vector<Vec2>& points, double max_gap) {
  if (from.cells.empty() || values.size() != from.nodes.size() * size_t(comps))
    throw UserError("the old mesh has " + std::to_string(from.cells.size()) + " cells and " +
                    std::to_string(from.nodes.size()) + " nodes but " + std::to_string(values.size()) + " values for " +
                    std::to_string(comps) + " components per node");
  const CellBins bins(from);
  std::vector<double> out(points.size() * size_t(comps), 0.0);
  for (size_t k = 0; k < points.size(); ++k) {
    const Vec2& p = points[k];
    int best = -1;
    Location where;
    auto consider = [&](int c) {
      const Location l = locate_in(from, c, p);
      if (l.gap < where.gap) where = l, best = c;
    };
    for (int c : bins.near(p)) {
      consider(c);
      if (where.gap == 0) break;
    }
    if (where.gap > 0)  // outside every nearby cell: the nearest of all
      for (int c = 0; c < int(from.cells.size()); ++c) consider(c);
    if (best < 0 || where.gap > max_gap) {
      char buf[240];
      std::snprintf(buf, sizeof buf, "the new node (%.6g, %.6g) is %.3g from the old mesh (at most %.3g, half a cell)",
                    p.x(), p.y(), where.gap, max_gap);
      throw UserError(std::string(buf) + "; the new mesh must cover the same body");
    }
    const auto N = shape(where.xi, where.eta);
    for (int a = 0; a < 4; ++a)
      for (int i = 0; i < comps; ++i)
        out[k * size_t(comps) + size_t(i)] +=
            N[size_t(a)] * values[size_t(from.cells[size_t(best)][size_t(a)]) * size_t(comps) + size_t(i)];
  }
  return out;
}

std::vector<Vec2> transfer_boundary_forces(const BoundaryLoad& from, const std::vector<Vec2>& to_nodes,
                                           const std::vector<std::array<int, 2>>& to_facets, double max_gap) {
  const std::vector<double> w_old = node_lengths(from.nodes, from.facets);
  std::vector<Vec2> traction(from.nodes.size(), Vec2::Zero());
  for (size_t i = 0; i < from.nodes.size(); ++i)
    if (w_old[i] > 0) traction[i] = from.force[i] / w_old[i];
  const std::vector<double> w_new = node_lengths(to_nodes, to_facets);
  std::vector<Vec2> out(to_nodes.size(), Vec2::Zero());
  for (size_t j = 0; j < to_nodes.size(); ++j) {
    double best = std::numeric_limits<double>::infinity();
    Vec2 t = Vec2::Zero();
    for (const auto& f : from.facets) {
      const Vec2 &a = from.nodes[size_t(f[0])], &b = from.nodes[size_t(f[1])];
      const double s = segment_parameter(a, b, to_nodes[j]);
      const double d = (a + s * (b - a) - to_nodes[j]).norm();
      if (d < best) best = d, t = (1 - s) * traction[size_t(f[0])] + s * traction[size_t(f[1])];
    }
    if (!(best <= max_gap)) {
      char buf[240];
      std::snprintf(buf, sizeof buf,
                    "the new boundary node (%.6g, %.6g) is %.3g from the old boundary of that name "
                    "(at most %.3g)",
                    to_nodes[j].x(), to_nodes[j].y(), best, max_gap);
      throw UserError(std::string(buf) + "; the new mesh must put the boundary where the old one had it");
    }
    out[j] = t * w_new[j];
  }
  return out;
}

}  // namespace asperity::solid
