#include "fluid_solver/cut_geometry.hpp"

#include <algorithm>
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/linestring.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <cmath>
#include <limits>
#include <numeric>

#include "fem/errors.hpp"
#include "fem/quadrature.hpp"

namespace asperity::cut {
namespace bg = boost::geometry;
using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint, false, true>;  // counter-clockwise, closed
using BMulti = bg::model::multi_polygon<BPolygon>;
using BLine = bg::model::linestring<BPoint>;
using BMultiLine = bg::model::multi_linestring<BLine>;
using BBox = bg::model::box<BPoint>;

namespace {
BPoint bp(const Vec2& p) { return {p.x(), p.y()}; }
Vec2 ev(const BPoint& p) { return {p.x(), p.y()}; }

BPolygon box_polygon(const Vec2& lo, const Vec2& hi) {
  BPolygon poly;
  for (Vec2 p : {lo, Vec2(hi.x(), lo.y()), hi, Vec2(lo.x(), hi.y()), lo}) poly.outer().push_back(bp(p));
  return poly;
}

// Liang-Barsky clip of the segment a + s (b - a), s in [0, 1], to the box; false if it misses.
bool clip_segment(const Vec2& a, const Vec2& b, const Vec2& lo, const Vec2& hi, double& s0, double& s1) {
  s0 = 0, s1 = 1;
  const Vec2 d = b - a;
  for (int k = 0; k < 2; ++k) {
    const double p[2] = {-d[k], d[k]}, q[2] = {a[k] - lo[k], hi[k] - a[k]};
    for (int e = 0; e < 2; ++e) {
      if (p[e] == 0) {
        if (q[e] < 0) return false;
        continue;
      }
      const double r = q[e] / p[e];
      if (p[e] < 0) s0 = std::max(s0, r);
      else s1 = std::min(s1, r);
    }
  }
  return s1 > s0;
}

// Integration points of f over the region bounded by the ring edges (region on the left), by the
// divergence theorem with F(x, y) = integral of f from x_ref to x (Sudhakar & Wall 2013).
void divergence_rule(const std::vector<Vec2>& ring, double x_ref, int order, std::vector<QuadraturePoint>& out) {
  const QuadratureRule<1> g = gauss_1d(order);
  const size_t n = ring.size();
  for (size_t e = 0; e < n; ++e) {
    const Vec2 p = ring[e], q = ring[(e + 1) % n];
    const double dy = q.y() - p.y();
    if (dy == 0) continue;
    for (int i = 0; i < g.size(); ++i) {
      const double s = 0.5 * (1 + g.points[size_t(i)][0]), ws = 0.5 * g.weights[size_t(i)];
      const Vec2 x = p + s * (q - p);
      const double len = x.x() - x_ref;
      if (len == 0) continue;
      for (int j = 0; j < g.size(); ++j) {
        const double xi = x_ref + 0.5 * (1 + g.points[size_t(j)][0]) * len;
        out.push_back({Vec2(xi, x.y()), ws * dy * 0.5 * len * g.weights[size_t(j)]});
      }
    }
  }
}

std::vector<Vec2> ring_points(const BPolygon::ring_type& r) {
  std::vector<Vec2> v;
  for (size_t i = 0; i + 1 < r.size(); ++i) v.push_back(ev(r[i]));  // drop the closing point
  return v;
}

void snap_to_grid(const BackgroundGrid& g, Vec2& p) {
  const std::vector<double>* axes[2] = {&g.xs, &g.ys};
  for (int k = 0; k < 2; ++k) {
    const std::vector<double>& v = *axes[k];
    auto it = std::lower_bound(v.begin(), v.end(), p[k]);
    for (auto j : {it, it == v.begin() ? it : it - 1}) {
      if (j == v.end()) continue;
      const size_t i = size_t(j - v.begin());
      const double h = i + 1 < v.size() ? v[i + 1] - v[i] : v[i] - v[i - 1];
      if (std::abs(p[k] - *j) <= 1e-10 * h) p[k] = *j;
    }
  }
}

struct Dsu {
  std::vector<int> parent;
  explicit Dsu(int n) : parent(size_t(n)) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int a) { return parent[size_t(a)] == a ? a : parent[size_t(a)] = find(parent[size_t(a)]); }
  void join(int a, int b) { parent[size_t(find(a))] = find(b); }
};

// Area of the polygon (ccw) inside the box [lo, hi], by Sutherland-Hodgman against its four
// sides: only coordinate comparisons and axis-line intersections, robust at any degeneracy.
// A concave polygon's clip has zero-area bridges along the box, which leave the area exact.
double area_in_box(const std::vector<Vec2>& poly, const Vec2& lo, const Vec2& hi) {
  std::vector<Vec2> cur = poly, next;
  for (int side = 0; side < 4 && !cur.empty(); ++side) {
    const int k = side % 2;  // the coordinate the side bounds
    const bool upper = side >= 2;
    const double bound = upper ? hi[k] : lo[k];
    auto inside = [&](const Vec2& p) { return upper ? p[k] <= bound : p[k] >= bound; };
    next.clear();
    for (size_t i = 0; i < cur.size(); ++i) {
      const Vec2 &a = cur[i], &b = cur[(i + 1) % cur.size()];
      const bool ia = inside(a), ib = inside(b);
      if (ia) next.push_back(a);
      if (ia != ib) {
        const double t = (bound - a[k]) / (b[k] - a[k]);
        Vec2 x = a + t * (b - a);
        x[k] = bound;
        next.push_back(x);
      }
    }
    std::swap(cur, next);
  }
  return cur.size() < 3 ? 0.0 : polygon_area(cur);
}
}  // namespace

std::array<int, 4> BackgroundGrid::cell_nodes(int c) const {
  const int i = c % nx(), j = c / nx();
  return {node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)};
}

Vec2 BackgroundGrid::node_point(int n) const {
  const int i = n % (nx() + 1), j = n / (nx() + 1);
  return {xs[size_t(i)], ys[size_t(j)]};
}

double BackgroundGrid::h(int c) const {
  const Vec2 d = upper(c) - lower(c);
  return std::min(d.x(), d.y());
}

double BackgroundGrid::min_h() const {
  double h = std::numeric_limits<double>::infinity();
  for (const std::vector<double>* axis : {&xs, &ys})
    for (size_t i = 0; i + 1 < axis->size(); ++i) h = std::min(h, (*axis)[i + 1] - (*axis)[i]);
  return h;
}

int BackgroundGrid::locate(const Vec2& p) const {
  auto index = [](const std::vector<double>& v, double x) {
    int k = int(std::upper_bound(v.begin(), v.end(), x) - v.begin()) - 1;
    return std::clamp(k, 0, int(v.size()) - 2);
  };
  return cell(index(xs, p.x()), index(ys, p.y()));
}

double polygon_area(const std::vector<Vec2>& ring) {
  double a = 0;
  for (size_t i = 0; i < ring.size(); ++i) {
    const Vec2& p = ring[i];
    const Vec2& q = ring[(i + 1) % ring.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

std::vector<Vec2> circle_polygon(const Vec2& centre, double radius, int n) {
  std::vector<Vec2> v;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * M_PI * k / n;
    v.push_back(centre + radius * Vec2(std::cos(t), std::sin(t)));
  }
  return v;
}

std::vector<std::pair<Vec2, Vec2>> side_fluid_parts(const CellCut& cell, const Vec2& a, const Vec2& b, const Vec2& n,
                                                    double tol) {
  std::vector<std::pair<Vec2, Vec2>> parts;
  const double len = (b - a).norm();
  for (const std::vector<Vec2>& ring : cell.polygons)
    for (size_t k = 0; k < ring.size(); ++k) {
      const Vec2 &p = ring[k], &q = ring[(k + 1) % ring.size()];
      if (std::abs((p - a).dot(n)) > tol || std::abs((q - a).dot(n)) > tol) continue;
      if ((q - p).norm() <= tol * len) continue;
      parts.push_back({p, q});
    }
  return parts;
}

CutMesh::CutMesh(BackgroundGrid grid, CutOptions options) : grid_(std::move(grid)), options_(options) {
  cells_.assign(size_t(grid_.n_cells()), CellCut{});
  const int nx = grid_.nx(), ny = grid_.ny();
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (i + 1 < nx) faces_.push_back({grid_.cell(i, j), grid_.cell(i + 1, j), true});
      if (j + 1 < ny) faces_.push_back({grid_.cell(i, j), grid_.cell(i, j + 1), false});
    }
}

struct CutMesh::Outlines {
  std::vector<BPolygon> polys;
  std::vector<BBox> boxes;
};

// The bodies' outlines counter-clockwise (reversed[b]: given clockwise), inside the box, snapped to
// grid lines within round-off, and simple.
std::vector<BodyBoundary> CutMesh::checked_outlines(const std::vector<BodyBoundary>& input,
                                                    std::vector<char>& reversed) const {
  std::vector<BodyBoundary> bodies = input;
  const Vec2 box_lo(grid_.xs.front(), grid_.ys.front()), box_hi(grid_.xs.back(), grid_.ys.back());
  reversed.assign(bodies.size(), 0);
  for (size_t bi = 0; bi < bodies.size(); ++bi) {
    BodyBoundary& b = bodies[bi];
    if (b.vertices.size() < 3)
      throw UserError("body '" + b.name + "' has a boundary of " + std::to_string(b.vertices.size()) +
                      " vertices; a closed boundary needs at least 3");
    if (polygon_area(b.vertices) < 0) {
      std::reverse(b.vertices.begin(), b.vertices.end());
      reversed[bi] = 1;
    }
    for (const Vec2& p : b.vertices)
      if (!b.beyond_box && (p.x() < box_lo.x() || p.x() > box_hi.x() || p.y() < box_lo.y() || p.y() > box_hi.y()))
        throw OutlineError(b.name, "body '" + b.name + "' leaves the fluid box: vertex (" + std::to_string(p.x()) +
                                       ", " + std::to_string(p.y()) + ") is outside [" + std::to_string(box_lo.x()) +
                                       ", " + std::to_string(box_hi.x()) + "] x [" + std::to_string(box_lo.y()) + ", " +
                                       std::to_string(box_hi.y()) +
                                       "]; enlarge the box, move the body, or set beyond_box: true on it (its "
                                       "interface) if it reaches beyond the box by design");
    // Vertices within 1e-10 of a cell size from a grid line are put on it: round-off in the
    // coordinates must not leave an edge a hair off a grid line, between two cells.
    for (Vec2& p : b.vertices) snap_to_grid(grid_, p);
    BPolygon poly;
    for (const Vec2& p : b.vertices) poly.outer().push_back(bp(p));
    poly.outer().push_back(bp(b.vertices.front()));
    std::string why;
    if (bg::intersects(poly))
      throw OutlineError(b.name, "body '" + b.name +
                                     "': its boundary crosses itself; list the vertices in order around "
                                     "the body so that no two edges cross");
    if (!bg::is_valid(poly, why))
      throw OutlineError(b.name, "body '" + b.name + "': its boundary is not a simple closed polygon (" + why +
                                     "); check the vertex order and that no edges cross");
  }
  return bodies;
}

// No vertex moved more than recut_tolerance of the smallest cell since the last cut (and the
// retained set is the same): the cut stands.
bool CutMesh::unchanged(const std::vector<BodyBoundary>& bodies) const {
  if (n_cuts_ == 0 || bodies.size() != bodies_.size() || retain_ != applied_retain_) return false;
  const double hmin = grid_.min_h();
  for (size_t b = 0; b < bodies.size(); ++b) {
    if (bodies[b].vertices.size() != bodies_[b].vertices.size()) return false;
    for (size_t k = 0; k < bodies[b].vertices.size(); ++k)
      if ((bodies[b].vertices[k] - bodies_[b].vertices[k]).norm() > options_.recut_tolerance * hmin) return false;
  }
  return true;
}

bool CutMesh::update(const std::vector<BodyBoundary>& input) {
  std::vector<char> reversed;
  std::vector<BodyBoundary> bodies = checked_outlines(input, reversed);
  if (unchanged(bodies)) return false;
  bodies_ = std::move(bodies);
  reversed_ = std::move(reversed);
  applied_retain_ = retain_;
  ++n_cuts_;
  for (CellCut& c : cells_) c = CellCut{};
  Outlines o{std::vector<BPolygon>(bodies_.size()), std::vector<BBox>(bodies_.size())};
  for (size_t b = 0; b < bodies_.size(); ++b) {
    for (const Vec2& p : bodies_[b].vertices) o.polys[b].outer().push_back(bp(p));
    o.polys[b].outer().push_back(bp(bodies_[b].vertices.front()));
    bg::envelope(o.polys[b], o.boxes[b]);
  }
  // Interface pieces, segment by segment, then every cell classified.
  std::vector<char> has_piece(cells_.size(), 0);
  for (size_t b = 0; b < bodies_.size(); ++b)
    for (size_t k = 0; k < bodies_[b].vertices.size(); ++k) add_segment_pieces(b, k, o, has_piece);
  classify_cells(o, has_piece);
  apply_retention();
  find_regions();
  return true;
}

// The pieces of segment k of body b in the cells its box overlaps: the parts not covered by other
// bodies (touching bodies share no fluid) and not on a cell face whose fluid side is elsewhere.
void CutMesh::add_segment_pieces(size_t b, size_t k, const Outlines& o, std::vector<char>& has_piece) {
  const auto& V = bodies_[b].vertices;
  const Vec2 a = V[k], e = V[(k + 1) % V.size()];
  const Vec2 t = (e - a).normalized(), n(-t.y(), t.x());  // into the body (it is counter-clockwise)
  const int c0 = grid_.locate(a.cwiseMin(e)), c1 = grid_.locate(a.cwiseMax(e));
  for (int j = std::max(c0 / grid_.nx() - 1, 0); j <= std::min(c1 / grid_.nx() + 1, grid_.ny() - 1); ++j)
    for (int i = std::max(c0 % grid_.nx() - 1, 0); i <= std::min(c1 % grid_.nx() + 1, grid_.nx() - 1); ++i) {
      const int c = grid_.cell(i, j);
      const Vec2 lo = grid_.lower(c), hi = grid_.upper(c);
      double s0, s1;
      if (!clip_segment(a, e, lo, hi, s0, s1)) continue;
      std::vector<std::pair<double, double>> parts = {{s0, s1}};
      for (size_t other = 0; other < bodies_.size(); ++other) {
        if (other == b) continue;
        BLine line{bp(a + s0 * (e - a)), bp(a + s1 * (e - a))};
        if (!bg::intersects(line, o.boxes[other])) continue;
        BMultiLine rest;
        bg::difference(line, o.polys[other], rest);
        std::vector<std::pair<double, double>> kept;
        const double L = (e - a).norm();
        for (const BLine& l : rest) {
          if (l.size() < 2) continue;
          double u0 = (ev(l.front()) - a).dot(t) / L, u1 = (ev(l.back()) - a).dot(t) / L;
          if (u0 > u1) std::swap(u0, u1);
          kept.push_back({u0, u1});
        }
        parts = kept;
        break;  // a segment rarely meets two other bodies; the fluid-side test below catches the rest
      }
      const double h = grid_.h(c), eps = 1e-8 * h, tol = 1e-14 * h;
      for (auto [u0, u1] : parts) {
        if ((u1 - u0) * (e - a).norm() <= 1e-14 * h) continue;
        const Vec2 pa = a + u0 * (e - a), pb = a + u1 * (e - a), fluid_side = 0.5 * (pa + pb) - eps * n;
        // A piece lying on a face of the cell belongs to the cell on its fluid side.
        bool elsewhere = false;
        for (int k2 = 0; k2 < 2; ++k2) {
          if (std::abs(pa[k2] - lo[k2]) <= tol && std::abs(pb[k2] - lo[k2]) <= tol && -n[k2] < 0) elsewhere = true;
          if (std::abs(pa[k2] - hi[k2]) <= tol && std::abs(pb[k2] - hi[k2]) <= tol && -n[k2] > 0) elsewhere = true;
        }
        if (elsewhere) continue;
        bool in_other = false;
        for (size_t other = 0; other < bodies_.size() && !in_other; ++other)
          if (other != b && bg::covered_by(bp(fluid_side), o.polys[other])) in_other = true;
        if (in_other) continue;
        // Segment and parameters in the caller's vertex order (we may have reversed it).
        int seg = int(k);
        double s_a = u0, s_b = u1;
        if (reversed_[b]) {
          const int nv = int(V.size());
          seg = ((nv - 2 - int(k)) % nv + nv) % nv;
          s_a = 1 - u1, s_b = 1 - u0;
        }
        cells_[size_t(c)].interface.push_back({int(b), seg, s_a, s_b, pa, pb, n});
        has_piece[size_t(c)] = 1;
      }
    }
}

// Every cell: cut where a boundary passes (Booleans only there), else wholly fluid or wholly
// inside a body (its centre decides).
void CutMesh::classify_cells(const Outlines& o, const std::vector<char>& has_piece) {
  for (int c = 0; c < grid_.n_cells(); ++c) {
    std::vector<int> candidates;
    const BBox cb(bp(grid_.lower(c)), bp(grid_.upper(c)));
    for (size_t b = 0; b < bodies_.size(); ++b)
      if (bg::intersects(cb, o.boxes[b])) candidates.push_back(int(b));
    if (candidates.empty()) continue;
    if (has_piece[size_t(c)]) {
      cut_cell(c, candidates);
      continue;
    }
    const Vec2 centre = 0.5 * (grid_.lower(c) + grid_.upper(c));
    for (int b : candidates)
      if (bg::covered_by(bp(centre), o.polys[size_t(b)])) {
        cells_[size_t(c)].kind = CellKind::outside;
        cells_[size_t(c)].fluid_fraction = 0;
      }
  }
}

// Boost.Geometry's floating-point overlay (rescaling is off, see CMakeLists.txt) can return a
// wrong difference when a vertex lies within ~1e-11 ... 1e-7 cell sizes of a grid line, or an
// edge passes that close to a grid node: a body that starts on grid lines and moves a hair does
// exactly that. The fluid area is therefore checked against the robust clip of each body
// (area_in_box), and a failed cell is cut again with the bodies shifted by 1e-6 cell sizes,
// out of the near-degenerate range (its volume then lies 1e-6 h off its interface pieces).
namespace {
BMulti cell_fluid(const BackgroundGrid& grid, const std::vector<BodyBoundary>& bodies, int c,
                  const std::vector<int>& candidates) {
  const Vec2 lo = grid.lower(c), hi = grid.upper(c);
  const double cell_area = (hi - lo).prod(), h = grid.h(c);
  for (int attempt = 0; attempt < 9; ++attempt) {
    const double angle = 2.39996 * attempt, size = attempt == 0 ? 0.0 : 1e-6 * h * (1 + attempt / 3);
    const Vec2 shift = size * Vec2(std::cos(angle), std::sin(angle));
    BMulti fluid{box_polygon(lo, hi)};
    double covered_sum = 0, covered_max = 0;
    for (int b : candidates) {
      std::vector<Vec2> moved = bodies[size_t(b)].vertices;
      for (Vec2& p : moved) p += shift;
      const double covered = area_in_box(moved, lo, hi);
      covered_sum += covered, covered_max = std::max(covered_max, covered);
      BPolygon poly;
      for (const Vec2& p : moved) poly.outer().push_back(bp(p));
      poly.outer().push_back(bp(moved.front()));
      BMulti rest;
      bg::difference(fluid, poly, rest);
      fluid = std::move(rest);
    }
    // Touching or overlapping bodies cover between the largest and the sum of their areas.
    const double area = bg::area(fluid), tol = 1e-6 * cell_area;  // failures are gross (a cell full or empty)
    if (area <= cell_area - covered_max + tol && area >= cell_area - covered_sum - tol) return fluid;
  }
  throw std::runtime_error("fluid grid cell " + std::to_string(c) +
                           ": the cut geometry is inconsistent even after shifting the bodies by "
                           "1e-6 cell sizes (please report this case)");
}
}  // namespace

void CutMesh::cut_cell(int c, const std::vector<int>& candidates) {
  CellCut& cc = cells_[size_t(c)];
  const Vec2 lo = grid_.lower(c), hi = grid_.upper(c);
  const BMulti fluid = cell_fluid(grid_, bodies_, c, candidates);
  const double cell_area = (hi - lo).prod();
  const double area = bg::area(fluid);
  cc.fluid_fraction = std::clamp(area / cell_area, 0.0, 1.0);
  if (cc.fluid_fraction < options_.min_fraction) {
    cc.kind = CellKind::outside;
    cc.interface.clear();
    return;
  }
  cc.kind = CellKind::cut;
  for (const BPolygon& poly : fluid) {
    cc.polygons.push_back(ring_points(poly.outer()));
    for (const auto& inner : poly.inners()) cc.polygons.push_back(ring_points(inner));
  }
  for (const std::vector<Vec2>& ring : cc.polygons) divergence_rule(ring, lo.x(), options_.order, cc.points);
}

void CutMesh::apply_retention() {
  if (retain_.empty()) return;
  std::vector<int> keep;
  for (int c = 0; c < grid_.n_cells(); ++c) {
    if (!retain_[size_t(c)] || cells_[size_t(c)].kind != CellKind::outside) continue;
    bool next_to_fluid = false;  // a kept cell must hang on to the fluid
    const int i = c % grid_.nx(), j = c / grid_.nx();
    const int nb[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
    for (const auto& q : nb)
      if (q[0] >= 0 && q[1] >= 0 && q[0] < grid_.nx() && q[1] < grid_.ny() &&
          cells_[size_t(q[1] * grid_.nx() + q[0])].kind != CellKind::outside)
        next_to_fluid = true;
    if (next_to_fluid) keep.push_back(c);
  }
  for (int c : keep) {
    CellCut& cc = cells_[size_t(c)];
    cc = CellCut{};
    cc.kind = CellKind::cut;
    cc.fluid_fraction = 0;
    cc.ghost_only = true;
  }
}

void CutMesh::find_regions() {
  const int n = grid_.n_cells();
  Dsu dsu(n);
  std::vector<BPolygon> polys(bodies_.size());
  for (size_t b = 0; b < bodies_.size(); ++b) {
    for (const Vec2& p : bodies_[b].vertices) polys[b].outer().push_back(bp(p));
    polys[b].outer().push_back(bp(bodies_[b].vertices.front()));
  }
  auto passage = [&](const GridFace& f) {
    const CellCut &a = cells_[size_t(f.first)], &b = cells_[size_t(f.second)];
    if (a.kind == CellKind::outside || b.kind == CellKind::outside) return false;
    if (a.kind == CellKind::fluid && b.kind == CellKind::fluid) return true;
    if (a.ghost_only || b.ghost_only) return true;  // kept cells belong to the fluid beside them
    // The shared face minus the bodies: is any of it fluid?
    const Vec2 hi = grid_.upper(f.first);
    const Vec2 p = f.vertical ? Vec2(hi.x(), grid_.lower(f.first).y()) : Vec2(grid_.lower(f.first).x(), hi.y());
    BMultiLine rest{BLine{bp(p), bp(hi)}};
    for (const BPolygon& poly : polys) {
      BMultiLine next;
      bg::difference(rest, poly, next);
      rest = std::move(next);
    }
    return bg::length(rest) > 1e-12 * grid_.h(f.first);
  };
  for (const GridFace& f : faces_)
    if (passage(f)) dsu.join(f.first, f.second);
  // Region areas; drop small islands.
  std::vector<double> area(size_t(n), 0.0);
  double total = 0;
  for (int c = 0; c < n; ++c) {
    if (!active(c)) continue;
    const double a = cells_[size_t(c)].fluid_fraction * (grid_.upper(c) - grid_.lower(c)).prod();
    area[size_t(dsu.find(c))] += a;
    total += a;
  }
  stats_ = CutStatistics{};
  std::vector<int> region_id(size_t(n), -1);
  region_touches_box_.clear();
  int regions = 0;
  for (int c = 0; c < n; ++c) {
    if (!active(c)) continue;
    const int root = dsu.find(c);
    if (area[size_t(root)] < options_.island_fraction * total) {
      if (region_id[size_t(root)] != -2 && area[size_t(root)] > 0) ++stats_.dropped_islands;
      region_id[size_t(root)] = -2;
      cells_[size_t(c)] = CellCut{CellKind::outside, 0, {}, {}, {}, -1};
      continue;
    }
    if (region_id[size_t(root)] < 0) {
      region_id[size_t(root)] = regions++;
      region_touches_box_.push_back(0);
    }
    const int r = region_id[size_t(root)];
    cells_[size_t(c)].region = r;
    const int i = c % grid_.nx(), j = c / grid_.nx();
    if (i == 0 || j == 0 || i == grid_.nx() - 1 || j == grid_.ny() - 1) region_touches_box_[size_t(r)] = 1;
  }
  ghost_faces_.clear();
  active_faces_.clear();
  for (size_t f = 0; f < faces_.size(); ++f) {
    const GridFace& g = faces_[f];
    if (!active(g.first) || !active(g.second)) continue;
    active_faces_.push_back(int(f));
    if (cells_[size_t(g.first)].kind == CellKind::cut || cells_[size_t(g.second)].kind == CellKind::cut)
      ghost_faces_.push_back(int(f));
  }
  stats_.regions = regions;
  stats_.ghost_faces = int(ghost_faces_.size());
  for (int c = 0; c < n; ++c) {
    const CellCut& cc = cells_[size_t(c)];
    if (cc.kind == CellKind::fluid) ++stats_.fluid;
    else if (cc.ghost_only) ++stats_.retained;
    else if (cc.kind == CellKind::cut) {
      ++stats_.cut;
      stats_.smallest_fraction = std::min(stats_.smallest_fraction, cc.fluid_fraction);
    } else ++stats_.outside;
    if (cc.kind != CellKind::outside) stats_.fluid_area += cc.fluid_fraction * (grid_.upper(c) - grid_.lower(c)).prod();
  }
}

}  // namespace asperity::cut
