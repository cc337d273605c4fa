#pragma once
// The geometry engine of the CutFEM fluid: a structured axis-aligned background grid cut by the
// closed boundary polylines of embedded bodies. The fluid domain is the box minus the union of
// the bodies. For every cell: fluid / cut / outside; for cut cells the fluid part as polygons
// (Boost.Geometry Booleans), a quadrature on it (divergence theorem, exact for polynomials) and
// the interface pieces clipped to the cell with their fluid-outward normals; the faces that get
// ghost penalty; connected fluid regions, islands below a size threshold dropped.
//
// Knows nothing of the flow equations; unit-tested on its own (tests/unit/test_cut_geometry.cpp).
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "fem/errors.hpp"

namespace asperity::cut {

using Vec2 = Eigen::Vector2d;

// A body outline the grid cannot be cut with (it leaves the box or crosses itself). Names the
// body, so that the fluid can tell bad input from an overshooting coupling iterate.
class OutlineError : public UserError {
 public:
  OutlineError(std::string body, const std::string& what) : UserError(what), body(std::move(body)) {}
  const std::string body;
};

// Node coordinates of the background grid: cell (i, j) spans [xs[i], xs[i+1]] x [ys[j], ys[j+1]]
// and has index j * nx + i; node (i, j) has index j * (nx + 1) + i.
struct BackgroundGrid {
  std::vector<double> xs, ys;
  int nx() const { return int(xs.size()) - 1; }
  int ny() const { return int(ys.size()) - 1; }
  int n_cells() const { return nx() * ny(); }
  int n_nodes() const { return int(xs.size() * ys.size()); }
  int cell(int i, int j) const { return j * nx() + i; }
  int node(int i, int j) const { return j * (nx() + 1) + i; }
  // Nodes counter-clockwise from the lower left.
  std::array<int, 4> cell_nodes(int c) const;
  Vec2 node_point(int n) const;
  Vec2 lower(int c) const { return {xs[size_t(c % nx())], ys[size_t(c / nx())]}; }
  Vec2 upper(int c) const { return {xs[size_t(c % nx() + 1)], ys[size_t(c / nx() + 1)]}; }
  double h(int c) const;  // shortest edge of the cell
  double min_h() const;   // the shortest over all cells
  // The cell containing p (clamped to the grid), by bisection on xs / ys.
  int locate(const Vec2& p) const;
};

// A closed boundary polyline of one body (first vertex not repeated; any orientation).
struct BodyBoundary {
  std::string name;
  std::vector<Vec2> vertices;
  bool beyond_box = false;  // the box ends at it: only its part inside is wetted
};

enum class CellKind { fluid, cut, outside };

struct QuadraturePoint {
  Vec2 x;
  double w;
};

// A piece of a body boundary inside one cell. The body segment index and the parameters along
// it (0 at vertex `segment`, 1 at the next vertex, in the vertex order the caller gave) let the
// caller interpolate body data.
struct InterfacePiece {
  int body = 0, segment = 0;
  double s0 = 0, s1 = 1;
  Vec2 a, b;
  Vec2 normal;  // unit, out of the fluid (into the body)
  double length() const { return (b - a).norm(); }
};

struct CellCut {
  CellKind kind = CellKind::fluid;
  double fluid_fraction = 1;                // fluid area / cell area
  std::vector<QuadraturePoint> points;      // cut cells only (uncut cells use Gauss rules)
  std::vector<std::vector<Vec2>> polygons;  // cut cells: the fluid part (rings, outer ones ccw)
  std::vector<InterfacePiece> interface;    // cut cells only
  int region = -1;                          // connected fluid region; -1 outside
  // A covered cell kept active on request (CutMesh::retain): kind cut without fluid, only the
  // ghost penalty on its faces acts on its unknowns.
  bool ghost_only = false;
};

// An interior face of the grid between cells `first` (left / below) and `second`.
struct GridFace {
  int first = 0, second = 0;
  bool vertical = true;  // normal along x
};

struct CutOptions {
  int order = 3;                   // Gauss points per direction in the divergence rule
  double min_fraction = 1e-12;     // a cell with less fluid than this (area fraction) is outside
  double island_fraction = 1e-3;   // regions smaller than this share of the fluid are dropped
  double recut_tolerance = 1e-10;  // re-cut only if a vertex moved more than this * min h
};

struct CutStatistics {
  int fluid = 0, cut = 0, outside = 0, ghost_faces = 0, regions = 0, dropped_islands = 0;
  int retained = 0;              // covered cells kept active (ghost_only), counted in neither cut nor outside
  double smallest_fraction = 1;  // over cut cells
  double fluid_area = 0;
};

class CutMesh {
 public:
  CutMesh(BackgroundGrid grid, CutOptions options = {});

  // Cuts the grid with the bodies; returns false (and keeps everything) when no vertex moved
  // more than the re-cut tolerance since the last cut. Throws OutlineError for a body outside
  // the box or a self-intersecting boundary, UserError for one of fewer than 3 vertices.
  bool update(const std::vector<BodyBoundary>& bodies);
  // Cells to keep active from the next update on even when a body covers them wholly (they
  // become ghost_only cells next to the fluid): the fluid keeps the cells it had during a
  // coupling window, so that its discrete operator does not switch back and forth between
  // iterations. Only cells next to an active cell are kept. Empty: none.
  void retain(std::vector<char> cells) { retain_ = std::move(cells); }

  const BackgroundGrid& grid() const { return grid_; }
  const CellCut& cell(int c) const { return cells_[size_t(c)]; }
  bool active(int c) const { return cells_[size_t(c)].kind != CellKind::outside; }
  const std::vector<GridFace>& faces() const { return faces_; }  // every interior face
  // Interior faces between two active cells of which at least one is cut.
  const std::vector<int>& ghost_faces() const { return ghost_faces_; }
  // Interior faces between two active cells.
  const std::vector<int>& active_faces() const { return active_faces_; }
  const CutStatistics& statistics() const { return stats_; }
  int n_cuts() const { return n_cuts_; }  // how many times update() actually cut
  // Does region r touch the outer box boundary?
  bool region_touches_box(int r) const { return region_touches_box_[size_t(r)] != 0; }

 private:
  struct Outlines;  // the bodies as Boost.Geometry polygons and their boxes (cut_geometry.cpp)
  // The named steps of update().
  std::vector<BodyBoundary> checked_outlines(const std::vector<BodyBoundary>& input, std::vector<char>& reversed) const;
  bool unchanged(const std::vector<BodyBoundary>& bodies) const;
  void add_segment_pieces(size_t body, size_t segment, const Outlines& o, std::vector<char>& has_piece);
  void classify_cells(const Outlines& o, const std::vector<char>& has_piece);
  void cut_cell(int c, const std::vector<int>& candidate_bodies);
  void apply_retention();
  void find_regions();

  BackgroundGrid grid_;
  CutOptions options_;
  std::vector<BodyBoundary> bodies_;           // counter-clockwise copies
  std::vector<char> reversed_;                 // body given clockwise (pieces refer to the given order)
  std::vector<char> retain_, applied_retain_;  // see retain(); the set of the last cut
  std::vector<CellCut> cells_;
  std::vector<GridFace> faces_;
  std::vector<int> ghost_faces_, active_faces_;
  std::vector<char> region_touches_box_;
  CutStatistics stats_;
  int n_cuts_ = 0;
};

// Area-weighted polygon helpers, also used by the tests.
double polygon_area(const std::vector<Vec2>& ring);  // signed, counter-clockwise positive
// Closed polygon approximating a circle by n segments whose vertices lie on the circle.
std::vector<Vec2> circle_polygon(const Vec2& centre, double radius, int n);
// The fluid parts of the side a-b (outer normal n) of a cut cell: its fluid polygons' edges on
// that side (within tol of it), each as a segment.
std::vector<std::pair<Vec2, Vec2>> side_fluid_parts(const CellCut& cell, const Vec2& a, const Vec2& b, const Vec2& n,
                                                    double tol);

}  // namespace asperity::cut
