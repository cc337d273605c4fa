#include "fluid_solver/fluid_field.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "fem/errors.hpp"
#include "fem/petsc.hpp"
#include "fem/quadrature.hpp"
#include "fem/segment.hpp"
#include "fluid_solver/body_motion.hpp"

namespace asperity::fluid {
namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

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
    : setup_(std::move(setup)),
      cut_(setup_.grid, setup_.cut),
      topo_(setup_, cut_),
      solver_(setup_.linear),
      log_("fluid") {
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
  accepted_active_node_ = topo_.active_nodes();
  accepted_active_cell_ = topo_.active_cells();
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
  for (const EmbeddedBody& b : setup_.bodies) bodies.push_back({b.name, b.vertices_at(t), b.beyond_box});
  cut_body_vertices_.clear();
  for (const cut::BodyBoundary& b : bodies) cut_body_vertices_.push_back(b.vertices);
  cut_.retain(retention_.engage());
  const bool recut = cut_.update(bodies);
  std::vector<char> active(size_t(setup_.grid.n_cells()));
  for (int c = 0; c < setup_.grid.n_cells(); ++c) active[size_t(c)] = cut_.active(c);
  retention_.record_cells(active);
  const std::vector<char> cells_before = topo_.active_cells(), ghost_before = topo_.ghost_pattern();
  const std::vector<int> hosts_before = topo_.hosts();
  if ((recut || !topo_.built()) && topo_.update(retention_)) jacobian_assembled_ = false;  // a new matrix
  retention_.record_hosts(topo_.hosts());
  retention_.record_change(topo_.active_cells() != cells_before || topo_.ghost_pattern() != ghost_before ||
                           topo_.hosts() != hosts_before);
  geometry_s_ += since(t0);
}

void FluidField::extend_to_exposed_nodes() {
  // Nodes active now but not in the accepted state take their old values from the old solution
  // extended: the bilinear field of the nearest cell active in the accepted state, evaluated
  // (extrapolated) at the node. Ghost penalty made that field smooth across the old cut cells, so
  // this is its extension. Relative to the accepted state, so repeated coupling iterations agree.
  const cut::BackgroundGrid& g = setup_.grid;
  for (int n = 0; n < g.n_nodes(); ++n) {
    if (!topo_.active_nodes()[size_t(n)] || accepted_active_node_[size_t(n)]) continue;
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

void FluidField::set_dirichlet_values(double t) {
  const cut::BackgroundGrid& g = setup_.grid;
  for (const CutTopology::ConstraintRef& c : topo_.constraints()) {
    const Vec2 x = g.node_point(c.node);
    double v = 0;
    if (c.side >= 0) v = setup_.sides[size_t(c.side)].value(x, t)[c.component];
    else if (c.side == -1 && setup_.exact) v = setup_.exact->p(x);  // pinned pressure
    topo_.dofs().set_value(c.id, v);
  }
  topo_.dofs().apply_constraints(x_);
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

kernels::PorousData FluidField::porous_data(const cut::InterfacePiece& piece, const Vec2& x) const {
  const EmbeddedBody& b = setup_.bodies[size_t(piece.body)];
  const EmbeddedBody::Porous& pb = *b.porous;
  const size_t k = size_t(piece.segment), k1 = (k + 1) % b.vertices.size();
  const double s = segment_parameter(b.vertices[k], b.vertices[k1], x);
  kernels::PorousData d;
  // The skeleton's velocity as the layer sent it (also in manufactured runs: the layer solves its
  // side of the interface).
  if (!b.driven_velocities.empty()) d.vs = (1 - s) * b.driven_velocities[k] + s * b.driven_velocities[k1];
  if (!pb.seepage.empty()) d.seepage = (1 - s) * pb.seepage[k] + s * pb.seepage[k1];
  const double K = pb.permeability.empty() ? 0.0 : (1 - s) * pb.permeability[k] + s * pb.permeability[k1];
  d.kappa = std::sqrt(std::max(K, 0.0)) / (pb.alpha_bj * setup_.flow.mu);
  d.robin = pb.robin;
  d.saffman = pb.saffman;
  d.nitsche_tangential = pb.nitsche_tangential;
  return d;
}

void FluidField::drive_porous(int b, std::vector<Vec2> seepage, std::vector<double> permeability) {
  EmbeddedBody& body = setup_.bodies[size_t(b)];
  if (!body.porous) throw UserError("body '" + body.name + "' is not a poro layer's boundary (an fpi interface)");
  if (seepage.size() != body.vertices.size() || permeability.size() != body.vertices.size())
    throw UserError("poro boundary '" + body.name + "': seepage and permeability need one value per vertex (" +
                    std::to_string(body.vertices.size()) + ")");
  body.porous->seepage = std::move(seepage);
  body.porous->permeability = std::move(permeability);
}

void FluidField::drive_body(int b, std::vector<Vec2> vertices, std::vector<Vec2> velocities,
                            std::vector<Vec2> moving) {
  EmbeddedBody& body = setup_.bodies[size_t(b)];
  if (vertices.size() != velocities.size() || vertices.size() < 3)
    throw UserError("body '" + body.name + "': a driven boundary needs at least 3 vertices with one velocity each");
  if (moving.empty()) moving = vertices;
  if (!body.driven) body.accepted_vertices = body.accepted_moving_vertices = body.vertices_at(t_);
  else if (body.accepted_vertices.empty()) body.accepted_vertices = vertices;  // the initial outline
  if (body.accepted_moving_vertices.empty()) body.accepted_moving_vertices = moving;
  body.moving_vertices = std::move(moving);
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
    kernels::volume_point(setup_.flow, setup_.stabilisation, sp, x, u_old, u_older, shape(c, p), w, f, R);
  };
  if (cc.kind == cut::CellKind::fluid) {
    const Vec2 mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    for (double a : gauss_points(2).x)
      for (double b : gauss_points(2).x) volume(mid + Vec2(half.x() * a, half.y() * b), half.prod());
  } else {
    for (const cut::QuadraturePoint& q : cc.points) volume(q.x, q.w);
    const bool mean_penalty = setup_.stabilisation.mean_penalty();
    // one mean per body: grouping by connected parts would switch when a vertex crosses a cell side
    std::vector<kernels::MeanPenalty<T>> means(mean_penalty ? setup_.bodies.size() : 0);
    for (const cut::InterfacePiece& piece : cc.interface) {
      const double L = piece.length();
      const bool porous = setup_.bodies[size_t(piece.body)].porous.has_value();
      for (double s : gauss_points(2).x) {
        const Vec2 p = piece.a + 0.5 * (1 + s) * (piece.b - piece.a);
        if (porous) {
          kernels::fpi_point(setup_.flow, setup_.stabilisation, sp, x, shape(c, p), piece.normal,
                             porous_data(piece, p), h, 0.5 * L, R);
          continue;
        }
        const Vec2 gv = boundary_velocity(piece, p);
        const double gd[2] = {gv.x(), gv.y()};
        kernels::nitsche_point(setup_.flow, setup_.stabilisation, sp, x, shape(c, p), piece.normal, gd, h, 0.5 * L,
                               mean_penalty ? 0.0 : 0.5 * L, R);
        if (mean_penalty) kernels::accumulate_mean_penalty(x, shape(c, p), gd, 0.5 * L, means[size_t(piece.body)]);
      }
    }
    for (const auto& m : means) kernels::mean_penalty_terms(setup_.flow, setup_.stabilisation, sp, m, h, R);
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
    // A cut cell's side is fluid where its fluid polygons have edges on it: integrating over
    // those exactly keeps a uniform pressure an exact solution where a body meets the side.
    std::vector<std::pair<Vec2, Vec2>> parts;
    if (cc.kind == cut::CellKind::cut) parts = side_fluid_parts(cc, a, b, n, 1e-9 * h);
    else parts.push_back({a, b});
    for (const auto& [pa, pb] : parts) {
      const double L = (pb - pa).norm();
      for (double s : gauss_points(2).x) {
        const Vec2 p = pa + 0.5 * (1 + s) * (pb - pa);
        double t[2] = {0, 0};
        if (sc.type == SideCondition::Type::traction) {
          Vec2 tv = sc.value(p, t_new_);
          if (sc.components == SideCondition::Components::normal) tv = tv.dot(n) * n;  // the tangential: u.t = 0
          t[0] = tv.x(), t[1] = tv.y();
        }
        kernels::outer_point(setup_.flow, x, shape(c, p), n, t, sc.type == SideCondition::Type::do_nothing, 0.5 * L,
                             R);
      }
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
  const double ghost = topo_.ghost_weight(f);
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
  Assembler& assembler = topo_.assembler();
  assembler.begin(with_jacobian);
  std::vector<double> Re, Ke;
  const cut::BackgroundGrid& g = setup_.grid;
  for (int c = 0; c < g.n_cells(); ++c) {
    if (topo_.patch_of_cell(c) < 0) continue;
    cell_residual(c, Re, with_jacobian ? &Ke : nullptr);
    assembler.add_cell(topo_.patch_of_cell(c), with_jacobian ? Ke.data() : nullptr, Re.data());
  }
  for (int f : cut_.active_faces()) {
    if (topo_.patch_of_face(f) < 0) continue;  // both sides on one host polynomial
    face_residual(f, Re, with_jacobian ? &Ke : nullptr);
    assembler.add_cell(topo_.patch_of_face(f), with_jacobian ? Ke.data() : nullptr, Re.data());
  }
  assembler.end();
  if (with_jacobian) jacobian_assembled_ = true;
}

void FluidField::update(std::span<const double> delta, double alpha) { topo_.dofs().add_free(x_, delta, alpha); }

double FluidField::state_norm() const {
  double s = 0;
  for (double v : x_) s += v * v;
  return std::sqrt(s);
}

NewtonReport FluidField::solve_step(double t_new) {
  const double geometry_before = geometry_s_;
  const int rebuilds_before = topo_.rebuilds();
  prepare_step(t_new);
  NewtonReport rep = solve_newton(*this, solver_, setup_.newton, log_);
  if (log_.enabled(LogLevel::debug)) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "solve: geometry %.3f s%s, assembly %.3f s, linear %.3f s, %d Newton steps, %d tangents",
                  geometry_s_ - geometry_before, topo_.rebuilds() != rebuilds_before ? " (new topology)" : "",
                  rep.assemble_s, rep.solve_s, rep.iterations, rep.jacobians);
    log_.debug(buf);
  }
  iterate_from_ = iterate_to_ = -1;
  if (rep.converged) {
    x_iterate_ = x_;
    iterate_active_node_ = topo_.active_nodes();
    iterate_from_ = t_, iterate_to_ = t_new;
  }
  return rep;
}

void FluidField::prepare_step(double t_new) {
  oversized_motion_ = body_motion(setup_.grid, setup_.bodies, t_, t_new, motion_limit_cells_);
  // The step redone with another size (a coupling cut-back): what earlier, larger iterates
  // covered is no business of the smaller step.
  retention_.begin_solve(t_new);
  // A coupling iteration solves the step again with a slightly moved interface: from the last
  // iterate Newton starts close (the result is the same to the Newton tolerances).
  const bool warm = iterate_from_ == t_ && iterate_to_ == t_new;
  t_new_ = t_new;
  dt_ = t_new - t_;
  x_ = x_old_;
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
  const std::vector<char>& active_node = topo_.active_nodes();
  if (warm)  // nodes the last iterate did not have keep the old state
    for (size_t n = 0; n < active_node.size(); ++n)
      if (active_node[n] && iterate_active_node_[n])
        for (size_t k = 0; k < 3; ++k) x_[3 * n + k] = x_iterate_[3 * n + k];
  set_dirichlet_values(t_new);
  retention_.solved();
}

void FluidField::accept_step() {
  for (EmbeddedBody& b : setup_.bodies)
    if (b.driven) b.accepted_vertices = b.vertices, b.accepted_moving_vertices = b.moving_vertices;
  const std::vector<char>& active_node = topo_.active_nodes();
  for (size_t n = 0; n < active_node.size(); ++n)
    if (active_node[n] && !accepted_active_node_[n]) ++exposed_nodes_;
  accepted_active_node_ = active_node;
  accepted_active_cell_ = topo_.active_cells();
  retention_.forget();        // the next window starts from its own cut
  have_older_ = t_new_ > t_;  // a real step: the old state becomes history for BDF2
  dt_old_ = dt_;
  t_ = t_new_;
  x_older_ = x_old_;
  x_old_ = x_;
}

FluidField::Checkpoint FluidField::checkpoint() const {
  Checkpoint c{t_, dt_old_, have_older_, x_old_, x_older_, {}, {}, accepted_active_node_, accepted_active_cell_};
  for (const EmbeddedBody& b : setup_.bodies) {
    c.accepted_vertices.push_back(b.accepted_vertices);
    c.accepted_moving_vertices.push_back(b.accepted_moving_vertices);
  }
  return c;
}

void FluidField::restore(const Checkpoint& c) {
  t_ = t_new_ = c.t;
  dt_old_ = c.dt_old;
  have_older_ = c.have_older;
  x_old_ = c.x_old;
  x_older_ = c.x_older;
  x_ = x_old_;
  for (size_t b = 0; b < setup_.bodies.size(); ++b) {
    setup_.bodies[b].accepted_vertices = c.accepted_vertices[b];
    setup_.bodies[b].accepted_moving_vertices = c.accepted_moving_vertices[b];
  }
  accepted_active_node_ = c.active_node;
  accepted_active_cell_ = c.active_cell;
}

}  // namespace asperity::fluid
