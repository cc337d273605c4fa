// The CutFEM geometry engine: areas and moments of the fluid part against exact polygon
// formulas, interface pieces (length, closure, orientation), touching bodies, islands, ghost
// faces, re-cut skipping and the errors for bad bodies.
#include <gtest/gtest.h>

#include <cmath>

#include "fem/errors.hpp"
#include "fluid_solver/cut_geometry.hpp"

using namespace asperity;
using namespace asperity::cut;

namespace {
BackgroundGrid uniform_grid(double x0, double x1, int nx, double y0, double y1, int ny) {
  BackgroundGrid g;
  for (int i = 0; i <= nx; ++i) g.xs.push_back(x0 + (x1 - x0) * i / nx);
  for (int j = 0; j <= ny; ++j) g.ys.push_back(y0 + (y1 - y0) * j / ny);
  return g;
}

// Exact integrals of 1, x, y, x^2, x y over a counter-clockwise polygon (Green's theorem).
std::array<double, 5> polygon_moments(const std::vector<Vec2>& v) {
  std::array<double, 5> m{};
  for (size_t i = 0; i < v.size(); ++i) {
    const Vec2 p = v[i], q = v[(i + 1) % v.size()];
    const double c = p.x() * q.y() - q.x() * p.y();
    m[0] += c / 2;
    m[1] += (p.x() + q.x()) * c / 6;
    m[2] += (p.y() + q.y()) * c / 6;
    m[3] += (p.x() * p.x() + p.x() * q.x() + q.x() * q.x()) * c / 12;
    m[4] += (p.x() * q.y() + 2 * p.x() * p.y() + 2 * q.x() * q.y() + q.x() * p.y()) * c / 24;
  }
  return m;
}

// Integrals of the same monomials over the fluid, from the engine's quadrature.
std::array<double, 5> fluid_moments(const CutMesh& mesh) {
  std::array<double, 5> m{};
  const BackgroundGrid& g = mesh.grid();
  auto add = [&](const Vec2& x, double w) {
    m[0] += w, m[1] += w * x.x(), m[2] += w * x.y(), m[3] += w * x.x() * x.x(), m[4] += w * x.x() * x.y();
  };
  const double gp[3] = {-std::sqrt(0.6), 0, std::sqrt(0.6)}, gw[3] = {5. / 9, 8. / 9, 5. / 9};
  for (int c = 0; c < g.n_cells(); ++c) {
    const CellCut& cc = mesh.cell(c);
    if (cc.kind == CellKind::cut)
      for (const QuadraturePoint& q : cc.points) add(q.x, q.w);
    else if (cc.kind == CellKind::fluid) {
      const Vec2 lo = g.lower(c), hi = g.upper(c), mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) add(mid + Vec2(half.x() * gp[i], half.y() * gp[j]), gw[i] * gw[j] * half.prod());
    }
  }
  return m;
}
}  // namespace

TEST(CutGeometry, CircleMomentsAreExactAndInterfaceCloses) {
  CutMesh mesh(uniform_grid(0, 2, 16, 0, 1, 8));
  const std::vector<Vec2> circle = circle_polygon({0.73, 0.41}, 0.23, 97);
  ASSERT_TRUE(mesh.update({{"disc", circle}}));
  const auto box = polygon_moments({{0, 0}, {2, 0}, {2, 1}, {0, 1}});
  const auto body = polygon_moments(circle);
  const auto fluid = fluid_moments(mesh);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(fluid[size_t(k)], box[size_t(k)] - body[size_t(k)], 1e-13) << "moment " << k;
  // The fluid polygons of the cut cells carry the same area.
  double poly_area = 0;
  for (int c = 0; c < mesh.grid().n_cells(); ++c)
    if (mesh.cell(c).kind == CellKind::cut) {
      double a = 0;
      for (const auto& ring : mesh.cell(c).polygons) a += polygon_area(ring);
      EXPECT_NEAR(a, mesh.cell(c).fluid_fraction * (mesh.grid().upper(c) - mesh.grid().lower(c)).prod(), 1e-15);
      poly_area += a;
    }
  EXPECT_GT(poly_area, 0);
  // Interface: total length is the perimeter, pieces close up, and the fluid-outward normal
  // points into the body: the integral of x n_x over it is minus the body's area.
  double length = 0, x_nx = 0;
  Vec2 n_sum = Vec2::Zero();
  for (int c = 0; c < mesh.grid().n_cells(); ++c)
    for (const InterfacePiece& p : mesh.cell(c).interface) {
      length += p.length();
      n_sum += p.length() * p.normal;
      x_nx += p.length() * 0.5 * (p.a.x() + p.b.x()) * p.normal.x();
      EXPECT_EQ(mesh.cell(c).kind, CellKind::cut);
    }
  double perimeter = 0;
  for (size_t k = 0; k < circle.size(); ++k) perimeter += (circle[(k + 1) % circle.size()] - circle[k]).norm();
  EXPECT_NEAR(length, perimeter, 1e-13);
  EXPECT_NEAR(n_sum.norm(), 0, 1e-13);
  EXPECT_NEAR(x_nx, -body[0], 1e-13);
  EXPECT_EQ(mesh.statistics().regions, 1);
  EXPECT_GT(mesh.statistics().outside, 0);
}

TEST(CutGeometry, GhostFacesSurroundCutCellsOnly) {
  CutMesh mesh(uniform_grid(0, 1, 10, 0, 1, 10));
  mesh.update({{"disc", circle_polygon({0.5, 0.5}, 0.21, 64)}});
  for (int f : mesh.ghost_faces()) {
    const GridFace& g = mesh.faces()[size_t(f)];
    EXPECT_TRUE(mesh.active(g.first) && mesh.active(g.second));
    EXPECT_TRUE(mesh.cell(g.first).kind == CellKind::cut || mesh.cell(g.second).kind == CellKind::cut);
  }
  EXPECT_GT(mesh.statistics().ghost_faces, 0);
  EXPECT_LT(mesh.statistics().ghost_faces, int(mesh.active_faces().size()));
}

TEST(CutGeometry, TouchingBodiesShareNoInterface) {
  // Two squares sharing an edge (gap exactly 0), the edge inside a cell row.
  CutMesh mesh(uniform_grid(0, 1, 8, 0, 1, 8));
  std::vector<Vec2> lower = {{0.3, 0.2}, {0.7, 0.2}, {0.7, 0.45}, {0.3, 0.45}};
  std::vector<Vec2> upper = {{0.3, 0.45}, {0.7, 0.45}, {0.7, 0.8}, {0.3, 0.8}};
  mesh.update({{"lower", lower}, {"upper", upper}});
  double length = 0;
  for (int c = 0; c < mesh.grid().n_cells(); ++c)
    for (const InterfacePiece& p : mesh.cell(c).interface) {
      length += p.length();
      EXPECT_FALSE(std::abs(0.5 * (p.a.y() + p.b.y()) - 0.45) < 1e-12 && p.a.x() > 0.3 && p.b.x() < 0.7)
          << "piece on the shared edge";
    }
  EXPECT_NEAR(length, 2 * 0.4 + 2 * 0.6, 1e-12);  // the outline of the union
  EXPECT_NEAR(fluid_moments(mesh)[0], 1 - 0.4 * 0.6, 1e-13);
}

TEST(CutGeometry, BoundaryAlongAGridLineGoesToTheFluidSide) {
  CutMesh mesh(uniform_grid(0, 1, 4, 0, 1, 4));
  mesh.update({{"block", {{0.25, 0.25}, {0.75, 0.25}, {0.75, 0.75}, {0.25, 0.75}}}});
  double length = 0;
  for (int c = 0; c < mesh.grid().n_cells(); ++c)
    for (const InterfacePiece& p : mesh.cell(c).interface) {
      length += p.length();
      const Vec2 fluid_side = 0.5 * (p.a + p.b) - 1e-6 * p.normal;
      EXPECT_EQ(mesh.grid().locate(fluid_side), c);
      EXPECT_EQ(mesh.cell(c).kind, CellKind::cut);
    }
  EXPECT_NEAR(length, 2.0, 1e-14);
  EXPECT_EQ(mesh.statistics().outside, 4);
}

TEST(CutGeometry, ClosingGapMakesAnIslandThatIsDropped) {
  // A plate over a wall pocket: the fluid below it is connected to the rest through two thin
  // gaps; when the gaps close it is an island below the size threshold and is dropped.
  CutMesh mesh(uniform_grid(0, 1, 20, 0, 1, 20), CutOptions{3, 1e-12, 0.05, 1e-10});
  auto scene = [](double gap) {
    std::vector<BodyBoundary> b;
    b.push_back(
        {"wall", {{0.0, 0.0}, {1.0, 0.0}, {1.0, 0.2}, {0.6, 0.2}, {0.6, 0.15}, {0.4, 0.15}, {0.4, 0.2}, {0.0, 0.2}}});
    b.push_back({"plate", {{0.3, 0.2 + gap}, {0.7, 0.2 + gap}, {0.7, 0.4}, {0.3, 0.4}}});
    return b;
  };
  mesh.update(scene(0.013));
  EXPECT_EQ(mesh.statistics().regions, 1);
  EXPECT_EQ(mesh.statistics().dropped_islands, 0);
  mesh.update(scene(0.0));
  EXPECT_EQ(mesh.statistics().dropped_islands, 1);
  EXPECT_EQ(mesh.statistics().regions, 1);
  for (int c = 0; c < mesh.grid().n_cells(); ++c) {
    const Vec2 mid = 0.5 * (mesh.grid().lower(c) + mesh.grid().upper(c));
    if (mid.x() > 0.4 && mid.x() < 0.6 && mid.y() > 0.15 && mid.y() < 0.2) {
      EXPECT_FALSE(mesh.active(c));
    }
  }
}

TEST(CutGeometry, RecutIsSkippedWhenNothingMoved) {
  CutMesh mesh(uniform_grid(0, 1, 8, 0, 1, 8));
  auto disc = circle_polygon({0.5, 0.5}, 0.2, 40);
  EXPECT_TRUE(mesh.update({{"disc", disc}}));
  EXPECT_FALSE(mesh.update({{"disc", disc}}));
  for (Vec2& p : disc) p.x() += 1e-3;
  EXPECT_TRUE(mesh.update({{"disc", disc}}));
  EXPECT_EQ(mesh.n_cuts(), 2);
}

TEST(CutGeometry, TinyCutFractionsStayCut) {
  // A boundary a distance 1e-9 h inside a cell leaves a fluid sliver of that fraction.
  CutMesh mesh(uniform_grid(0, 1, 4, 0, 1, 4));
  const double s = 1e-9 * 0.25;
  mesh.update({{"block", {{0.0, 0.0}, {0.5 - s, 0.0}, {0.5 - s, 1.0}, {0.0, 1.0}}}});
  EXPECT_NEAR(mesh.statistics().smallest_fraction, 1e-9, 1e-15);
  EXPECT_NEAR(mesh.statistics().fluid_area, 0.5 + s, 1e-15);
}

TEST(CutGeometry, BadBodiesAreRefusedWithAReason) {
  CutMesh mesh(uniform_grid(0, 1, 4, 0, 1, 4));
  try {
    mesh.update({{"disc", circle_polygon({0.95, 0.5}, 0.1, 16)}});
    FAIL() << "no error for a body outside the box";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("body 'disc' leaves the fluid box"), std::string::npos) << e.what();
  }
  try {
    mesh.update({{"bowtie", {{0.2, 0.2}, {0.8, 0.8}, {0.8, 0.2}, {0.2, 0.8}}}});
    FAIL() << "no error for a self-intersecting body";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("crosses itself"), std::string::npos) << e.what();
  }
}

TEST(CutGeometry, PiecesReferToTheGivenVertexOrder) {
  // The same square given counter-clockwise and clockwise: every piece's (segment, s0, s1) must
  // reproduce its end points from the vertices as given.
  const std::vector<Vec2> ccw = {{0.3, 0.3}, {0.7, 0.32}, {0.68, 0.71}, {0.31, 0.69}};
  std::vector<Vec2> cw(ccw.rbegin(), ccw.rend());
  for (const auto& v : {ccw, cw}) {
    CutMesh mesh(uniform_grid(0, 1, 7, 0, 1, 7));
    mesh.update({{"square", v}});
    int pieces = 0;
    for (int c = 0; c < mesh.grid().n_cells(); ++c)
      for (const InterfacePiece& p : mesh.cell(c).interface) {
        const Vec2 A = v[size_t(p.segment)], B = v[(size_t(p.segment) + 1) % v.size()];
        const Vec2 pa = A + p.s0 * (B - A), pb = A + p.s1 * (B - A);
        EXPECT_LT(std::min((pa - p.a).norm() + (pb - p.b).norm(), (pa - p.b).norm() + (pb - p.a).norm()), 1e-12);
        ++pieces;
      }
    EXPECT_GT(pieces, 8);
  }
}

TEST(CutGeometry, RetainedCellsStayActiveAsGhostOnlyNextToTheFluid) {
  // A block whose bottom edge drops from just above a grid line (the row below is cut, 2 % fluid)
  // to just below it (the row is covered). Retaining the first cut's active cells keeps that row
  // active as ghost-only cells; cells deep inside the block were never active and stay outside.
  const BackgroundGrid g = uniform_grid(0, 1, 10, 0, 1, 10);
  auto block = [](double yb) { return std::vector<Vec2>{{0.25, yb}, {0.75, yb}, {0.75, 0.85}, {0.25, 0.85}}; };
  CutMesh mesh(g);
  mesh.update({{"block", block(0.402)}});
  std::vector<char> was(size_t(g.n_cells()), 0);
  for (int c = 0; c < g.n_cells(); ++c) was[size_t(c)] = mesh.active(c);
  const int row_cell = 4 * 10 + 5;  // cell (5, 4): [0.5, 0.6] x [0.4, 0.5]
  ASSERT_EQ(mesh.cell(row_cell).kind, CellKind::cut);
  CutMesh plain(g);
  plain.update({{"block", block(0.398)}});
  EXPECT_FALSE(plain.active(row_cell));
  EXPECT_EQ(plain.statistics().retained, 0);
  mesh.retain(was);
  mesh.update({{"block", block(0.398)}});
  const CellCut& kept = mesh.cell(row_cell);
  EXPECT_TRUE(mesh.active(row_cell));
  EXPECT_TRUE(kept.ghost_only);
  EXPECT_EQ(kept.fluid_fraction, 0.0);
  EXPECT_TRUE(kept.points.empty());
  EXPECT_TRUE(kept.interface.empty());
  EXPECT_EQ(mesh.statistics().retained, 4);  // the four covered cells of row 4 under the block
  EXPECT_EQ(mesh.statistics().dropped_islands, 0);
  EXPECT_EQ(mesh.statistics().cut, plain.statistics().cut);  // ghost-only cells are not counted as cut
  EXPECT_NEAR(mesh.statistics().fluid_area, plain.statistics().fluid_area, 1e-14);
  EXPECT_FALSE(mesh.active(6 * 10 + 5));  // inside the block, never active
  bool ghost = false;                     // its face to the fluid below carries the ghost penalty
  for (int f : mesh.ghost_faces()) {
    const GridFace& gf = mesh.faces()[size_t(f)];
    if (gf.first == row_cell - 10 && gf.second == row_cell) ghost = true;
  }
  EXPECT_TRUE(ghost);
}

TEST(CutGeometry, BodiesAHairOffGridLinesAndNodesAreCutExactly) {
  // A layer whose top starts on a grid line and whose vertices moved by 1e-11 ... 1e-7 cell
  // sizes (a coupled body at rest that moved a hair; the floating-point overlay returned full or
  // empty cells there), and a wedge whose edge passes that close to a grid node: every cell's
  // fluid area against the exact polygon's.
  const double h = 1e-4;
  for (double d : {1e-11, 1e-10, 1e-9, 1e-8, 1e-7}) {
    CutMesh mesh(uniform_grid(0, 20 * h, 20, 0, 6 * h, 6));
    std::vector<Vec2> layer = {{0, 0}, {20 * h, 0}};
    for (int i = 20; i >= 0; --i) {
      const double x = i * h + (i % 3 == 1 ? d * h : i % 3 == 2 ? -d * h : 0);
      layer.push_back({x, 2.5 * h - 3e-7 * h + 1e-8 * h * (i % 2)});
    }
    // A wedge whose lower edge passes d h beside the grid node (10 h, 4 h).
    const Vec2 node(10 * h, 4 * h), t = Vec2(1, 0.4).normalized(), n(-t.y(), t.x());
    const Vec2 a = node + d * h * n - 3 * h * t, b = node + d * h * n + 3 * h * t;
    const std::vector<Vec2> wedge = {a, b, b + 0.5 * h * n};
    ASSERT_TRUE(mesh.update({{"layer", layer}, {"wedge", wedge}}));
    const BackgroundGrid& g = mesh.grid();
    double worst = 0;
    for (int c = 0; c < g.n_cells(); ++c) {
      const Vec2 lo = g.lower(c), hi = g.upper(c);
      // the reference: the cell minus each body (they do not overlap), by scanlines
      auto clipped_area = [&](const std::vector<Vec2>& poly) {
        double area = 0;
        const int N = 400;  // midpoint sampling is too coarse; clip with a fine scanline instead
        for (int k = 0; k < N; ++k) {
          const double y = lo.y() + (k + 0.5) * (hi.y() - lo.y()) / N;
          std::vector<double> xs;
          for (size_t i = 0; i < poly.size(); ++i) {
            const Vec2 p = poly[i], q = poly[(i + 1) % poly.size()];
            if ((p.y() <= y) != (q.y() <= y)) xs.push_back(p.x() + (y - p.y()) / (q.y() - p.y()) * (q.x() - p.x()));
          }
          std::sort(xs.begin(), xs.end());
          for (size_t i = 0; i + 1 < xs.size(); i += 2)
            area += std::max(0.0, std::min(xs[i + 1], hi.x()) - std::max(xs[i], lo.x())) * (hi.y() - lo.y()) / N;
        }
        return area;
      };
      const double cell = (hi - lo).prod();
      const double exact = (cell - clipped_area(layer) - clipped_area(wedge)) / cell;
      worst = std::max(worst, std::abs(mesh.cell(c).fluid_fraction - exact));
    }
    // The scanline reference is exact to ~1/N^2 of a cell where an edge is slanted.
    EXPECT_LT(worst, 1e-4) << "offset " << d << " cell sizes";
  }
}
