#include "fluid_solver/fluid_field.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "fem/errors.hpp"
#include "fem/petsc.hpp"
#include "fem/segment.hpp"
#include "fem/quadrature.hpp"

namespace asperity::fluid {
namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }


// Which box side a condition names: 0 left, 1 right, 2 bottom, 3 top.
int side_index(const std::string& s) {
  if (s == "left") return 0;
  if (s == "right") return 1;
  if (s == "bottom") return 2;
  if (s == "top") return 3;
  throw UserError("unknown side '" + s + "' of the fluid box; use left, right, bottom or top");
}

template <int N>
void unpack(const Dual<N>* R, int n, double* Re, double* Ke) {
  for (int i = 0; i < n; ++i) {
    Re[i] = R[i].v;
    if (Ke)
      for (int j = 0; j < n; ++j) Ke[i * n + j] = R[i].d[j];
  }
}
}  // namespace

std::vector<Vec2> EmbeddedBody::vertices_at(double t) const {
  if (driven) return vertices;
  const double a = angle(t);
  const Eigen::Rotation2Dd R(a);
  std::vector<Vec2> v;
  for (const Vec2& X : vertices) v.push_back(centre + offset(t) + R * (X - centre));
  return v;
}

Vec2 EmbeddedBody::velocity_at(const Vec2& x, double t) const {
  if (velocity) return velocity(x, t);
  const double dt = 1e-7;  // rigid velocity by central differences of the prescribed motion
  const Vec2 c_dot = (offset(t + dt) - offset(t - dt)) / (2 * dt);
  const double w = (angle(t + dt) - angle(t - dt)) / (2 * dt);
  const Vec2 r = x - (centre + offset(t));
  return c_dot + w * Vec2(-r.y(), r.x());
}

FluidField::FluidField(FluidSetup setup)
    : setup_(std::move(setup)), cut_(setup_.grid, setup_.cut), solver_(setup_.linear), log_("fluid") {
  const cut::BackgroundGrid& g = setup_.grid;
  if (g.nx() < 1 || g.ny() < 1) throw UserError("the fluid grid needs at least one cell in each direction");
  for (int n = 0; n < g.n_nodes(); ++n) mesh_.nodes.push_back(g.node_point(n));
  for (int c = 0; c < g.n_cells(); ++c) mesh_.cells.push_back(g.cell_nodes(c));
  mesh_.cell_subdomain.assign(size_t(g.n_cells()), 0);
  mesh_.subdomain_names = {"fluid"};
  for (int i = 0; i < g.nx(); ++i) {
    mesh_.boundaries["bottom"].push_back({g.cell(i, 0), 0});
    mesh_.boundaries["top"].push_back({g.cell(i, g.ny() - 1), 2});
  }
  for (int j = 0; j < g.ny(); ++j) {
    mesh_.boundaries["right"].push_back({g.cell(g.nx() - 1, j), 1});
    mesh_.boundaries["left"].push_back({g.cell(0, j), 3});
  }
  for (const SideCondition& s : setup_.sides) side_index(s.side);
  x_.assign(size_t(3 * g.n_nodes()), 0.0);
  x_old_ = x_older_ = x_;
}

FluidField::~FluidField() = default;

kernels::StepParameters FluidField::step_parameters() const {
  kernels::StepParameters sp{setup_.steady, dt_};
  if (setup_.bdf2 && have_older_) {
    // BDF2 on possibly varying steps: omega = dt / dt_old.
    const double w = dt_ / dt_old_;
    sp.c0 = (1 + 2 * w) / (1 + w), sp.c1 = -(1 + w), sp.c2 = w * w / (1 + w);
  }
  return sp;
}

void FluidField::initialize(double t0) {
  t_ = t_new_ = t0;
  dt_ = 1;
  std::fill(x_.begin(), x_.end(), 0.0);
  update_geometry(t0);
  set_dirichlet_values(t0);
  x_old_ = x_;
  x_older_ = x_;
  have_older_ = false;
  accepted_active_node_ = active_node_;
  accepted_active_cell_ = active_cell_;
}

void FluidField::set_initial_velocity(const VectorField& u0) {
  for (int n = 0; n < setup_.grid.n_nodes(); ++n) {
    const Vec2 v = u0(setup_.grid.node_point(n), t_);
    x_[size_t(3 * n)] = v.x(), x_[size_t(3 * n + 1)] = v.y();
  }
  set_dirichlet_values(t_);
  x_old_ = x_older_ = x_;
}

void FluidField::update_geometry(double t) {
  auto t0 = Clock::now();
  std::vector<cut::BodyBoundary> bodies;
  for (const EmbeddedBody& b : setup_.bodies) bodies.push_back({b.name, b.vertices_at(t)});
  cut_body_vertices_.clear();
  for (const cut::BodyBoundary& b : bodies) cut_body_vertices_.push_back(b.vertices);
  // Retention engages once the active set has changed twice between iterations of this step:
  // one change is the solid settling (a steady window starts from the undeformed body), a second
  // one is the start of flipping back and forth.
  retaining_ = retain_in_window_ && step_changes_ >= 2;
  cut_.retain(retaining_ ? window_cells_ : std::vector<char>{});
  const bool recut = cut_.update(bodies);
  if (retain_in_window_) {
    window_cells_.resize(size_t(setup_.grid.n_cells()), 0);
    for (int c = 0; c < setup_.grid.n_cells(); ++c)
      if (cut_.active(c)) window_cells_[size_t(c)] = 1;
  }
  auto ghost_pattern = [&] {
    std::vector<char> on(ghost_weight_.size());
    for (size_t f = 0; f < on.size(); ++f) on[f] = ghost_weight_[f] > 0;
    return on;
  };
  const std::vector<char> cells_before = active_cell_, ghost_before = ghost_pattern();
  const std::vector<int> hosts_before = host_;
  if (recut || !dofs_) rebuild_topology();
  if (retain_in_window_) {
    window_host_.resize(size_t(setup_.grid.n_cells()), -1);
    for (size_t c = 0; c < host_.size(); ++c)
      if (host_[c] != int(c)) window_host_[c] = host_[c];
  }
  if (solved_in_step_ && (active_cell_ != cells_before || ghost_pattern() != ghost_before || host_ != hosts_before))
    ++step_changes_;
  geometry_s_ += since(t0);
}

void FluidField::extend_to_exposed_nodes() {
  // Nodes active now but not in the accepted state take their old values from the old solution
  // extended: the bilinear field of the nearest cell active in the accepted state, evaluated
  // (extrapolated) at the node. Ghost penalty made that field smooth across the old cut cells, so
  // this is its extension. Relative to the accepted state, so repeated coupling iterations agree.
  const cut::BackgroundGrid& g = setup_.grid;
  for (int n = 0; n < g.n_nodes(); ++n) {
    if (!active_node_[size_t(n)] || accepted_active_node_[size_t(n)]) continue;
    const int i = n % (g.nx() + 1), j = n / (g.nx() + 1);
    const Vec2 p = g.node_point(n);
    double best = std::numeric_limits<double>::infinity(), value[3] = {0, 0, 0};
    int count = 0;
    for (int cj = std::max(j - 2, 0); cj <= std::min(j + 1, g.ny() - 1); ++cj)
      for (int ci = std::max(i - 2, 0); ci <= std::min(i + 1, g.nx() - 1); ++ci) {
        const int c = g.cell(ci, cj);
        if (!accepted_active_cell_[size_t(c)] || host(c) != c) continue;
        const double d = (0.5 * (g.lower(c) + g.upper(c)) - p).norm();
        if (d > best * (1 + 1e-9)) continue;
        if (d < best * (1 - 1e-9)) best = d, count = 0, value[0] = value[1] = value[2] = 0;
        const BoxShape sh = box_shape(g.lower(c), g.upper(c), p);
        const auto nodes = g.cell_nodes(c);
        for (int a = 0; a < 4; ++a)
          for (int k = 0; k < 3; ++k) value[k] += sh.N[a] * x_old_[size_t(3 * nodes[size_t(a)] + k)];
        ++count;
      }
    if (count == 0) continue;  // nothing nearby was fluid: keep what the node had
    for (int k = 0; k < 3; ++k)
      x_older_[size_t(3 * n + k)] = x_old_[size_t(3 * n + k)] = x_[size_t(3 * n + k)] = value[k] / count;
  }
}

void FluidField::rebuild_topology() {
  const cut::BackgroundGrid& g = setup_.grid;
  std::vector<char> active_node(size_t(g.n_nodes()), 0), active_cell(size_t(g.n_cells()), 0);
  std::vector<int> hosts = host_cells();
  for (int c = 0; c < g.n_cells(); ++c)
    if (cut_.active(c)) {
      active_cell[size_t(c)] = 1;
      for (int n : g.cell_nodes(hosts[size_t(c)])) active_node[size_t(n)] = 1;
    }
  if (assembler_ && active_cell == active_cell_ && hosts == host_) {
    // The same cells are active: unknowns, constraints and the sparsity pattern stay; only which
    // faces get the ghost penalty may have changed.
    set_ghost_faces();
    return;
  }
  ++topology_rebuilds_;
  jacobian_assembled_ = false;  // a new assembler, a new matrix
  active_node_ = active_node;
  active_cell_ = active_cell;
  host_ = std::move(hosts);
  dofs_ = std::make_unique<DofMap>(g.n_nodes(), 3);
  for (int n = 0; n < g.n_nodes(); ++n)
    if (!active_node[size_t(n)])
      for (int k = 0; k < 3; ++k) dofs_->constrain_component(n, k, 0);
  constraints_.clear();
  auto side_nodes = [&](int side) {
    std::vector<int> nodes;
    if (side < 2)
      for (int j = 0; j <= g.ny(); ++j) nodes.push_back(g.node(side == 0 ? 0 : g.nx(), j));
    else
      for (int i = 0; i <= g.nx(); ++i) nodes.push_back(g.node(i, side == 2 ? 0 : g.ny()));
    return nodes;
  };
  std::vector<char> neumann_side(4, 0);
  for (size_t s = 0; s < setup_.sides.size(); ++s) {
    const SideCondition& sc = setup_.sides[s];
    const int side = side_index(sc.side);
    if (sc.type != SideCondition::Type::velocity) {
      neumann_side[size_t(side)] = 1;
      continue;
    }
    const int normal_k = side < 2 ? 0 : 1;  // the box is axis-aligned
    if (sc.components == SideCondition::Components::tangential) neumann_side[size_t(side)] = 1;  // u.n free
    for (int n : side_nodes(side))
      if (active_node[size_t(n)])
        for (int k = 0; k < 2; ++k) {
          if (sc.components == SideCondition::Components::normal && k != normal_k) continue;
          if (sc.components == SideCondition::Components::tangential && k == normal_k) continue;
          constraints_.push_back({int(s), n, k, dofs_->constrain_component(n, k, 0)});
        }
  }
  // Each fluid region without an outflow side gets its pressure pinned at one node.
  pressure_pin_ = -1;
  std::vector<char> region_open(size_t(cut_.statistics().regions), 0);
  for (int c = 0; c < g.n_cells(); ++c) {
    if (!cut_.active(c)) continue;
    const int i = c % g.nx(), j = c / g.nx(), r = cut_.cell(c).region;
    if ((i == 0 && neumann_side[0]) || (i == g.nx() - 1 && neumann_side[1]) || (j == 0 && neumann_side[2]) ||
        (j == g.ny() - 1 && neumann_side[3]))
      region_open[size_t(r)] = 1;
  }
  for (int c = 0; c < g.n_cells(); ++c) {
    if (!cut_.active(c)) continue;
    const int r = cut_.cell(c).region;
    if (region_open[size_t(r)]) continue;
    region_open[size_t(r)] = 1;
    const int n = g.cell_nodes(host(c))[0];
    const int id = dofs_->constrain_component(n, 2, 0);
    constraints_.push_back({-1, n, 2, id});
    pressure_pin_ = id;
  }
  dofs_->finalize();
  std::vector<std::vector<int>> patches;
  patch_of_cell_.assign(size_t(g.n_cells()), -1);
  patch_of_face_.assign(cut_.faces().size(), -1);
  for (int c = 0; c < g.n_cells(); ++c) {
    if (!cut_.active(c)) continue;
    std::vector<int> d;
    for (int n : g.cell_nodes(host(c)))
      for (int k = 0; k < 3; ++k) d.push_back(3 * n + k);
    patch_of_cell_[size_t(c)] = int(patches.size());
    patches.push_back(std::move(d));
  }
  for (int f : cut_.active_faces()) {
    const cut::GridFace& gf = cut_.faces()[size_t(f)];
    // One polynomial on both sides: no jump. Two aggregated cells: their hosts' own face carries
    // the penalty (an extra one here would switch on and off with the slivers).
    if (host(gf.first) == host(gf.second) || (host(gf.first) != gf.first && host(gf.second) != gf.second)) continue;
    std::vector<int> d = patches[size_t(patch_of_cell_[size_t(gf.first)])];
    const auto& d2 = patches[size_t(patch_of_cell_[size_t(gf.second)])];
    d.insert(d.end(), d2.begin(), d2.end());
    patch_of_face_[size_t(f)] = int(patches.size());
    patches.push_back(std::move(d));
  }
  set_ghost_faces();
  assembler_ = std::make_unique<Assembler>(*dofs_, std::move(patches));
}

void FluidField::set_ghost_faces() {
  const std::vector<cut::GridFace>& faces = cut_.faces();
  ghost_weight_.assign(faces.size(), 0.0);
  const double full = setup_.stabilisation.ghost_full_below;
  if (full >= 1) {
    for (int f : cut_.ghost_faces()) ghost_weight_[size_t(f)] = 1;
    // A cell that hosts an aggregated cut cell is treated as cut: a body edge sliding across a
    // grid line then leaves the penalised faces as they were.
    std::vector<char> hosting(size_t(setup_.grid.n_cells()), 0);
    for (size_t c = 0; c < host_.size(); ++c)
      if (host_[c] != int(c)) hosting[size_t(host_[c])] = 1;
    for (int f : cut_.active_faces()) {
      const cut::GridFace& gf = faces[size_t(f)];
      if (hosting[size_t(gf.first)] || hosting[size_t(gf.second)]) ghost_weight_[size_t(f)] = 1;
    }
  } else {
    // Faded: full weight next to a cut cell with less fluid than `full`, fading linearly to zero
    // as its fluid fraction reaches 1, so that a body edge entering a fluid cell switches nothing
    // on (a covered cell kept active counts as fraction 0). A host needs no penalty of its own:
    // when its aggregated cell empties, it becomes a nearly full cut cell, weight ~0.
    auto weight = [&](int c) {
      const cut::CellCut& cc = cut_.cell(c);
      if (cc.kind != cut::CellKind::cut) return 0.0;
      const double phi = cc.ghost_only ? 0.0 : cc.fluid_fraction;
      return std::clamp((1 - phi) / (1 - full), 0.0, 1.0);
    };
    for (int f : cut_.ghost_faces()) {
      const cut::GridFace& gf = faces[size_t(f)];
      ghost_weight_[size_t(f)] = std::max(weight(gf.first), weight(gf.second));
    }
  }
  if (!retain_in_window_) return;
  // Retaining: a face keeps the largest ghost weight it had in a solve of this step (its cells
  // are kept active too), so that switching a cell between fluid and cut cannot flip it either.
  window_ghost_.resize(ghost_weight_.size(), 0.0);
  for (size_t f = 0; f < ghost_weight_.size(); ++f) {
    if (retaining_ && cut_.active(faces[f].first) && cut_.active(faces[f].second))
      ghost_weight_[f] = std::max(ghost_weight_[f], window_ghost_[f]);
    window_ghost_[f] = std::max(window_ghost_[f], ghost_weight_[f]);
  }
}

void FluidField::set_dirichlet_values(double t) {
  const cut::BackgroundGrid& g = setup_.grid;
  for (const ConstraintRef& c : constraints_) {
    const Vec2 x = g.node_point(c.node);
    double v = 0;
    if (c.side >= 0) v = setup_.sides[size_t(c.side)].value(x, t)[c.component];
    else if (setup_.exact) v = setup_.exact->p(x);  // pinned pressure
    dofs_->set_value(c.id, v);
  }
  dofs_->apply_constraints(x_);
}

std::vector<int> FluidField::host_cells() const {
  const cut::BackgroundGrid& g = setup_.grid;
  std::vector<int> hosts(size_t(g.n_cells()));
  for (int c = 0; c < g.n_cells(); ++c) hosts[size_t(c)] = c;
  const double theta = setup_.aggregate_fraction;
  if (theta <= 0) return hosts;
  auto has_fluid = [&](int c) {
    const cut::CellCut& cc = cut_.cell(c);
    return cc.kind != cut::CellKind::outside && !cc.ghost_only;
  };
  // Retaining: a cell aggregated in a solve of this step stays aggregated (the aggregated set only
  // grows, like the active set), so that a fraction crossing the threshold back and forth between
  // coupling iterations cannot flip the operator.
  std::vector<char> frozen(size_t(g.n_cells()), 0);
  if (retaining_ && !window_host_.empty())
    for (int c = 0; c < g.n_cells(); ++c)
      frozen[size_t(c)] = window_host_[size_t(c)] >= 0 && has_fluid(c);
  auto healthy = [&](int c) {
    return has_fluid(c) && !frozen[size_t(c)] && cut_.cell(c).fluid_fraction >= theta;
  };
  for (int c = 0; c < g.n_cells(); ++c) {
    const cut::CellCut& cc = cut_.cell(c);
    if (frozen[size_t(c)]) {
      const int h = window_host_[size_t(c)];
      if (healthy(h) && cut_.cell(h).region == cc.region) {
        hosts[size_t(c)] = h;
        continue;
      }
    } else if (cc.kind != cut::CellKind::cut || cc.ghost_only || cc.fluid_fraction >= theta) {
      continue;
    }
    // The host is the healthy neighbour the sliver's fluid touches along the longest stretch of
    // their shared side: the fluid there is the same fluid (a corner sliver goes to the cell
    // beside its fluid, not to the one across the body's corner).
    const Vec2 lo = g.lower(c), hi = g.upper(c);
    double wet[4] = {0, 0, 0, 0};  // left, right, bottom, top sides
    const double tol = 1e-12 * g.h(c);
    for (const std::vector<Vec2>& ring : cc.polygons)
      for (size_t k = 0; k < ring.size(); ++k) {
        const Vec2 a = ring[k], b = ring[(k + 1) % ring.size()];
        const double len = (b - a).norm();
        if (std::abs(a.x() - lo.x()) <= tol && std::abs(b.x() - lo.x()) <= tol) wet[0] += len;
        if (std::abs(a.x() - hi.x()) <= tol && std::abs(b.x() - hi.x()) <= tol) wet[1] += len;
        if (std::abs(a.y() - lo.y()) <= tol && std::abs(b.y() - lo.y()) <= tol) wet[2] += len;
        if (std::abs(a.y() - hi.y()) <= tol && std::abs(b.y() - hi.y()) <= tol) wet[3] += len;
      }
    const int i = c % g.nx(), j = c / g.nx();
    const int nb[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
    double best = 0;
    for (int k = 0; k < 4; ++k) {
      const auto& q = nb[k];
      if (q[0] < 0 || q[1] < 0 || q[0] >= g.nx() || q[1] >= g.ny()) continue;
      const int r = g.cell(q[0], q[1]);
      if (!healthy(r) || cut_.cell(r).region != cc.region) continue;
      if (wet[k] > best) best = wet[k], hosts[size_t(c)] = r;
    }
  }
  return hosts;
}

BoxShape FluidField::shape(int c, const Vec2& p) const {
  const int k = host(c);
  return box_shape(setup_.grid.lower(k), setup_.grid.upper(k), p);
}

std::array<double, 12> FluidField::gather(int c) const {
  std::array<double, 12> x;
  size_t i = 0;
  for (int n : setup_.grid.cell_nodes(host(c)))
    for (int k = 0; k < 3; ++k) x[i++] = x_[size_t(3 * n + k)];
  return x;
}

Vec2 FluidField::boundary_velocity(const cut::InterfacePiece& piece, const Vec2& x) const {
  if (setup_.exact) return setup_.exact->u(x);
  const EmbeddedBody& b = setup_.bodies[size_t(piece.body)];
  if (b.driven) {
    const size_t k = size_t(piece.segment), k1 = (k + 1) % b.vertices.size();
    const double s = segment_parameter(b.vertices[k], b.vertices[k1], x);
    return (1 - s) * b.driven_velocities[k] + s * b.driven_velocities[k1];
  }
  return b.velocity_at(x, t_new_);
}

void FluidField::drive_body(int b, std::vector<Vec2> vertices, std::vector<Vec2> velocities) {
  EmbeddedBody& body = setup_.bodies[size_t(b)];
  if (vertices.size() != velocities.size() || vertices.size() < 3)
    throw UserError("body '" + body.name + "': a driven boundary needs at least 3 vertices with one velocity each");
  if (!body.driven) body.accepted_vertices = body.vertices_at(t_);
  else if (body.accepted_vertices.empty()) body.accepted_vertices = vertices;  // the initial outline
  body.driven = true;
  body.vertices = std::move(vertices);
  body.driven_velocities = std::move(velocities);
}

template <class T>
void FluidField::cell_terms(int c, const T* x, T* R) const {
  const cut::BackgroundGrid& g = setup_.grid;
  const cut::CellCut& cc = cut_.cell(c);
  const Vec2 lo = g.lower(c), hi = g.upper(c);
  const double h = g.h(c);
  const kernels::StepParameters sp = step_parameters();
  double u_old[8], u_older[8];
  const auto nodes = g.cell_nodes(host(c));
  for (int a = 0; a < 4; ++a)
    for (int i = 0; i < 2; ++i) {
      u_old[2 * a + i] = x_old_[size_t(3 * nodes[size_t(a)] + i)];
      u_older[2 * a + i] = x_older_[size_t(3 * nodes[size_t(a)] + i)];
    }
  auto volume = [&](const Vec2& p, double w) {
    double f[2] = {0, 0};
    if (setup_.exact) {
      const Vec2 fv = setup_.exact->force(p);
      f[0] = fv.x(), f[1] = fv.y();
    }
    kernels::volume_point(setup_.flow, sp, x, u_old, u_older, shape(c, p), w, f, R);
  };
  if (cc.kind == cut::CellKind::fluid) {
    const Vec2 mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    for (double a : gauss_points(2).x)
      for (double b : gauss_points(2).x) volume(mid + Vec2(half.x() * a, half.y() * b), half.prod());
  } else {
    for (const cut::QuadraturePoint& q : cc.points) volume(q.x, q.w);
    for (const cut::InterfacePiece& piece : cc.interface) {
      const double L = piece.length();
      for (double s : gauss_points(2).x) {
        const Vec2 p = piece.a + 0.5 * (1 + s) * (piece.b - piece.a);
        const Vec2 gv = boundary_velocity(piece, p);
        const double gd[2] = {gv.x(), gv.y()};
        kernels::nitsche_point(setup_.flow, setup_.stabilisation, sp, x, shape(c, p), piece.normal,
                               gd, h, 0.5 * L, R);
      }
    }
  }
  if (cc.ghost_only) return;  // a covered cell kept active has no fluid on the box sides either
  // Outflow / traction sides of the box.
  const int i = c % g.nx(), j = c / g.nx();
  for (const SideCondition& sc : setup_.sides) {
    if (sc.type == SideCondition::Type::velocity) continue;
    const int side = side_index(sc.side);
    Vec2 a, b, n;
    if (side == 0 && i == 0) a = lo, b = Vec2(lo.x(), hi.y()), n = Vec2(-1, 0);
    else if (side == 1 && i == g.nx() - 1) a = Vec2(hi.x(), lo.y()), b = hi, n = Vec2(1, 0);
    else if (side == 2 && j == 0) a = lo, b = Vec2(hi.x(), lo.y()), n = Vec2(0, -1);
    else if (side == 3 && j == g.ny() - 1) a = Vec2(lo.x(), hi.y()), b = hi, n = Vec2(0, 1);
    else continue;
    const double L = (b - a).norm();
    for (double s : gauss_points(2).x) {
      const Vec2 p = a + 0.5 * (1 + s) * (b - a);
      // Parts of the side covered by a body are not fluid (checked point by point).
      if (cc.kind == cut::CellKind::cut) {
        bool covered = false;
        for (const cut::InterfacePiece& piece : cc.interface)
          if ((p - piece.a).dot(piece.normal) > 0 && (p - piece.b).dot(piece.normal) > 0) covered = true;
        if (covered) continue;
      }
      double t[2] = {0, 0};
      if (sc.type == SideCondition::Type::traction) {
        const Vec2 tv = sc.value(p, t_new_);
        t[0] = tv.x(), t[1] = tv.y();
      }
      kernels::outer_point(setup_.flow, x, shape(c, p), n, t,
                           sc.type == SideCondition::Type::do_nothing, 0.5 * L, R);
    }
  }
}

template <class T>
void FluidField::face_terms(int f, const T* x1, const T* x2, T* R) const {
  const cut::BackgroundGrid& g = setup_.grid;
  const cut::GridFace& gf = cut_.faces()[size_t(f)];
  const Vec2 lo1 = g.lower(gf.first), hi1 = g.upper(gf.first), lo2 = g.lower(gf.second), hi2 = g.upper(gf.second);
  Vec2 a, b, n;
  double h;
  if (gf.vertical) {
    a = Vec2(hi1.x(), lo1.y()), b = hi1, n = Vec2(1, 0);
    h = 0.5 * ((hi1 - lo1).x() + (hi2 - lo2).x());
  } else {
    a = Vec2(lo1.x(), hi1.y()), b = hi1, n = Vec2(0, 1);
    h = 0.5 * ((hi1 - lo1).y() + (hi2 - lo2).y());
  }
  const double ghost = ghost_weight_[size_t(f)];
  const double L = (b - a).norm();
  for (double s : gauss_points(2).x) {
    const Vec2 p = a + 0.5 * (1 + s) * (b - a);
    kernels::face_point(setup_.flow, setup_.stabilisation, step_parameters(), x1, x2, shape(gf.first, p),
                        shape(gf.second, p), n, h, 0.5 * L, ghost, R);
  }
}

void FluidField::cell_residual(int c, std::vector<double>& Re, std::vector<double>* Ke) const {
  const std::array<double, 12> x = gather(c);
  Re.assign(12, 0.0);
  if (!Ke) {
    cell_terms(c, x.data(), Re.data());
    return;
  }
  using D = Dual<12>;
  D xd[12], R[12];
  for (int k = 0; k < 12; ++k) xd[k] = D::variable(x[size_t(k)], k);
  cell_terms(c, xd, R);
  Ke->assign(144, 0.0);
  unpack(R, 12, Re.data(), Ke->data());
}

void FluidField::face_residual(int f, std::vector<double>& Re, std::vector<double>* Ke) const {
  const cut::GridFace& gf = cut_.faces()[size_t(f)];
  std::array<double, 24> x;
  const std::array<double, 12> x1 = gather(gf.first), x2 = gather(gf.second);
  std::copy(x1.begin(), x1.end(), x.begin());
  std::copy(x2.begin(), x2.end(), x.begin() + 12);
  Re.assign(24, 0.0);
  if (!Ke) {
    face_terms(f, x.data(), x.data() + 12, Re.data());
    return;
  }
  using D = Dual<24>;
  D xd[24], R[24];
  for (int k = 0; k < 24; ++k) xd[k] = D::variable(x[size_t(k)], k);
  face_terms(f, xd, xd + 12, R);
  Ke->assign(576, 0.0);
  unpack(R, 24, Re.data(), Ke->data());
}

void FluidField::assemble(bool with_jacobian) {
  assembler_->begin(with_jacobian);
  std::vector<double> Re, Ke;
  const cut::BackgroundGrid& g = setup_.grid;
  for (int c = 0; c < g.n_cells(); ++c) {
    if (patch_of_cell_[size_t(c)] < 0) continue;
    cell_residual(c, Re, with_jacobian ? &Ke : nullptr);
    assembler_->add_cell(patch_of_cell_[size_t(c)], with_jacobian ? Ke.data() : nullptr, Re.data());
  }
  for (int f : cut_.active_faces()) {
    if (patch_of_face_[size_t(f)] < 0) continue;  // both sides on one host polynomial
    face_residual(f, Re, with_jacobian ? &Ke : nullptr);
    assembler_->add_cell(patch_of_face_[size_t(f)], with_jacobian ? Ke.data() : nullptr, Re.data());
  }
  assembler_->end();
  if (with_jacobian) jacobian_assembled_ = true;
}

void FluidField::update(std::span<const double> delta, double alpha) { dofs_->add_free(x_, delta, alpha); }

double FluidField::state_norm() const {
  double s = 0;
  for (double v : x_) s += v * v;
  return std::sqrt(s);
}

std::string FluidField::check_body_motion(double t_new) const {
  // A boundary may cross at most one cell per step: otherwise cells change from outside to
  // fluid without ever being cut. Up to two cells their nodes still find history (the exposed-node
  // extension looks two cells far), which serves a coupling iterate that overshoots; beyond
  // motion_limit_cells_ the step is refused. Cells are counted per axis in the cells where a
  // vertex starts and ends (a graded grid's small cells elsewhere do not limit the step).
  const cut::BackgroundGrid& g = setup_.grid;
  auto cells_moved = [&](const Vec2& a, const Vec2& z, double& h) {
    const int ca = g.locate(a), cz = g.locate(z);
    const Vec2 size = (g.upper(ca) - g.lower(ca)).cwiseMin(g.upper(cz) - g.lower(cz));
    const double hx = size.x(), hy = size.y();
    const double nx = std::abs(z.x() - a.x()) / hx, ny = std::abs(z.y() - a.y()) / hy;
    h = nx >= ny ? hx : hy;
    return std::max(nx, ny);
  };
  // Where a vertex was: the same vertex, or for an outline with other vertices (a solid restarted
  // on another mesh) the nearest point of the accepted outline.
  auto nearest_on = [](const std::vector<Vec2>& outline, const Vec2& p) {
    Vec2 best = outline.front();
    for (size_t k = 0; k < outline.size(); ++k) {
      const Vec2 q = nearest_on_segment(outline[k], outline[(k + 1) % outline.size()], p);
      if ((q - p).squaredNorm() < (best - p).squaredNorm()) best = q;
    }
    return best;
  };
  for (const EmbeddedBody& b : setup_.bodies) {
    const std::vector<Vec2> a = b.driven ? b.accepted_vertices : b.vertices_at(t_), z = b.vertices_at(t_new);
    if (a.empty()) continue;
    double worst = 0, move = 0, h = 0;
    for (size_t k = 0; k < z.size(); ++k) {
      const Vec2 from = a.size() == z.size() ? a[k] : nearest_on(a, z[k]);
      double hk;
      const double n = cells_moved(from, z[k], hk);
      if (n > worst) worst = n, move = (z[k] - from).norm(), h = hk;
    }
    if (worst > 1 + 1e-9) {
      char buf[360];
      std::snprintf(buf, sizeof buf,
                    "embedded body '%s' moves %.4g m in the step from t = %.6g to %.6g, more than one cell "
                    "(%.3g cells of %.4g m where it moves); reduce time.step below %.4g s",
                    b.name.c_str(), move, t_, t_new, worst, h, (t_new - t_) / worst);
      if (worst > motion_limit_cells_ * (1 + 1e-9)) throw StepTooLargeError(buf);
      return buf;
    }
  }
  return "";
}

NewtonReport FluidField::solve_step(double t_new) {
  oversized_motion_ = check_body_motion(t_new);
  // The step redone with another size (a coupling cut-back): what earlier, larger iterates
  // covered is no business of the smaller step.
  if (solved_in_step_ && t_new != step_target_) forget_window();
  step_target_ = t_new;
  // A coupling iteration solves the step again with a slightly moved interface: from the last
  // iterate Newton starts close (the result is the same to the Newton tolerances).
  const bool warm = iterate_from_ == t_ && iterate_to_ == t_new;
  t_new_ = t_new;
  dt_ = t_new - t_;
  x_ = x_old_;
  const double geometry_before = geometry_s_;
  const int rebuilds_before = topology_rebuilds_;
  try {
    update_geometry(t_new);
  } catch (const cut::OutlineError& e) {
    // A coupled body's boundary comes from a coupling iterate, which may overshoot (a flag whose
    // outline crosses itself): the coupling moves the iterate back or cuts the window back. An
    // outline that was already bad when accepted, or a prescribed motion, is bad input.
    auto moved_iterate = [&](const EmbeddedBody& b) {
      return b.name == e.body && b.driven && b.vertices != b.accepted_vertices;
    };
    if (std::none_of(setup_.bodies.begin(), setup_.bodies.end(), moved_iterate)) throw;
    throw StepTooLargeError(std::string(e.what()) + " (the boundary of a coupling iterate)");
  }
  if (!setup_.steady) extend_to_exposed_nodes();
  if (warm)  // nodes the last iterate did not have keep the old state
    for (size_t n = 0; n < active_node_.size(); ++n)
      if (active_node_[n] && iterate_active_node_[n])
        for (size_t k = 0; k < 3; ++k) x_[3 * n + k] = x_iterate_[3 * n + k];
  set_dirichlet_values(t_new);
  solved_in_step_ = true;
  NewtonReport rep = solve_newton(*this, solver_, setup_.newton, log_);
  if (log_.enabled(LogLevel::debug)) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "solve: geometry %.3f s%s, assembly %.3f s, linear %.3f s, %d Newton steps, %d tangents",
                  geometry_s_ - geometry_before, topology_rebuilds_ != rebuilds_before ? " (new topology)" : "",
                  rep.assemble_s, rep.solve_s, rep.iterations, rep.jacobians);
    log_.debug(buf);
  }
  iterate_from_ = iterate_to_ = -1;
  if (rep.converged) {
    x_iterate_ = x_;
    iterate_active_node_ = active_node_;
    iterate_from_ = t_, iterate_to_ = t_new;
  }
  return rep;
}

void FluidField::accept_step() {
  for (EmbeddedBody& b : setup_.bodies)
    if (b.driven) b.accepted_vertices = b.vertices;
  for (size_t n = 0; n < active_node_.size(); ++n)
    if (active_node_[n] && !accepted_active_node_[n]) ++exposed_nodes_;
  accepted_active_node_ = active_node_;
  accepted_active_cell_ = active_cell_;
  forget_window();  // the next window starts from its own cut
  have_older_ = t_new_ > t_;  // a real step: the old state becomes history for BDF2
  dt_old_ = dt_;
  t_ = t_new_;
  x_older_ = x_old_;
  x_old_ = x_;
}

void FluidField::forget_window() {
  window_cells_.assign(window_cells_.size(), 0);
  window_ghost_.assign(window_ghost_.size(), 0.0);
  window_host_.assign(window_host_.size(), -1);
  step_changes_ = 0;
  solved_in_step_ = false;
}

FluidField::Checkpoint FluidField::checkpoint() const {
  Checkpoint c{t_, dt_old_, have_older_, x_old_, x_older_, {}, accepted_active_node_, accepted_active_cell_};
  for (const EmbeddedBody& b : setup_.bodies) c.accepted_vertices.push_back(b.accepted_vertices);
  return c;
}

void FluidField::restore(const Checkpoint& c) {
  t_ = t_new_ = c.t;
  dt_old_ = c.dt_old;
  have_older_ = c.have_older;
  x_old_ = c.x_old;
  x_older_ = c.x_older;
  x_ = x_old_;
  for (size_t b = 0; b < setup_.bodies.size(); ++b) setup_.bodies[b].accepted_vertices = c.accepted_vertices[b];
  accepted_active_node_ = c.active_node;
  accepted_active_cell_ = c.active_cell;
}

}  // namespace asperity::fluid
