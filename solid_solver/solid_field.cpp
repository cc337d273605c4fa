#include "solid_solver/solid_field.hpp"

#include <chrono>
#include <cmath>

#include "fem/boundary_loads.hpp"
#include "fem/boundary_values.hpp"
#include "fem/compliance.hpp"
#include "fem/jet.hpp"
#include "fem/q1.hpp"
#include "solid_solver/kernels.hpp"

namespace asperity::solid {

using kernels::Grads;
using kernels::LocalMat;
using kernels::LocalVec;
using kernels::Nodal;

namespace {
std::vector<std::vector<int>> cell_dof_lists(const Mesh<2>& m) {
  std::vector<std::vector<int>> out(size_t(m.n_cells()));
  for (int c = 0; c < m.n_cells(); ++c)
    for (int a = 0; a < 4; ++a)
      for (int i = 0; i < 2; ++i) out[size_t(c)].push_back(2 * m.cells[size_t(c)][size_t(a)] + i);
  return out;
}
Nodal gather(const Mesh<2>& m, int c, std::span<const double> v) {
  Nodal U;
  for (int a = 0; a < 4; ++a) {
    int n = m.cells[size_t(c)][size_t(a)];
    U(0, a) = v[size_t(2 * n)];
    U(1, a) = v[size_t(2 * n + 1)];
  }
  return U;
}
}  // namespace

SolidField::SolidField(SolidSetup setup)
    : setup_(std::move(setup)), dofs_(setup_.mesh.n_nodes(), 2), solver_(setup_.linear), log_("solid:" + setup_.name) {
  model_ = setup_.plane_stress ? make_plane_stress(setup_.material) : make_plane_strain(setup_.material);
  if (setup_.dynamic && !(setup_.density > 0))
    throw UserError("body '" + setup_.name + "': a dynamic run needs material.density > 0");
  precompute_geometry();
  setup_constraints();
  assembler_ = std::make_unique<Assembler>(dofs_, cell_dof_lists(setup_.mesh));
  const size_t n = size_t(dofs_.n_dofs());
  u_.assign(n, 0.0);
  v_.assign(n, 0.0);
}

void SolidField::precompute_geometry() {
  const Mesh<2>& m = setup_.mesh;
  QuadratureRule<2> rule = gauss<2>(setup_.quadrature);
  CellValues<2> cv(rule);
  nq_ = rule.size();
  dN_.resize(size_t(m.n_cells() * nq_));
  JxW_.resize(dN_.size());
  for (int q = 0; q < nq_; ++q) N_.push_back(cv.N(q));
  QuadratureRule<2> centre;
  centre.points = {Eigen::Vector2d::Zero()};
  centre.weights = {4.0};
  CellValues<2> cc(centre);
  if (setup_.fbar) dN0_.resize(size_t(m.n_cells()));
  for (int c = 0; c < m.n_cells(); ++c) {
    auto X = cell_coords(m, c);
    try {
      cv.reinit(X, c);
    } catch (const InvertedElementError&) {
      throw UserError("mesh cell " + std::to_string(c) + " of body '" + setup_.name +
                      "' has a non-positive Jacobian in the reference configuration; fix the "
                      "mesh (nodes must be ordered counter-clockwise, cells convex)");
    }
    for (int q = 0; q < nq_; ++q) {
      dN_[size_t(c * nq_ + q)] = cv.dN(q);
      JxW_[size_t(c * nq_ + q)] = cv.JxW(q);
    }
    if (setup_.fbar) {
      cc.reinit(X, c);
      dN0_[size_t(c)] = cc.dN(0);
    }
  }
  if (setup_.manufactured) {
    // b = -Div P(u_exact) = -A(F) : grad grad u_exact, exact derivatives from the expressions.
    manufactured_force_.resize(dN_.size());
    for (int c = 0; c < m.n_cells(); ++c) {
      auto X = cell_coords(m, c);
      for (int q = 0; q < nq_; ++q) {
        Vec2 x = X * N_[size_t(q)];
        Jet<2> vars[2] = {Jet<2>::variable(x.x(), 0), Jet<2>::variable(x.y(), 1)};
        Jet<2> u[2];
        for (int i = 0; i < 2; ++i)
          u[i] = (*setup_.manufactured)[size_t(i)].evaluate<Jet<2>>(std::span<const Jet<2>>(vars, 2));
        Mat2 H;
        for (int i = 0; i < 2; ++i) H.row(i) = u[i].g.transpose();
        Response2 r;
        model_->evaluate(H, true, r);
        Vec2 divP = Vec2::Zero();
        for (int i = 0; i < 2; ++i)
          for (int J = 0; J < 2; ++J)
            for (int k = 0; k < 2; ++k)
              for (int L = 0; L < 2; ++L) divP[i] += r.A(2 * i + J, 2 * k + L) * u[k].h(L, J);
        manufactured_force_[size_t(c * nq_ + q)] = -divP;
      }
    }
  }
}

void SolidField::setup_constraints() {
  const Mesh<2>& m = setup_.mesh;
  // Nodes that belong to no cell (e.g. geometry points in a Gmsh file) carry no stiffness.
  std::vector<char> used(size_t(m.n_nodes()), 0);
  for (const auto& c : m.cells)
    for (int n : c) used[size_t(n)] = 1;
  for (int n = 0; n < m.n_nodes(); ++n)
    if (!used[size_t(n)]) dofs_.constrain_component(n, 0), dofs_.constrain_component(n, 1);
  for (size_t k = 0; k < setup_.dirichlet.size(); ++k) {
    const DirichletCondition& bc = setup_.dirichlet[k];
    std::vector<int> nodes;
    std::vector<Vec2> normals;
    if (auto it = m.node_sets.find(bc.boundary); it != m.node_sets.end() && !m.has_boundary(bc.boundary))
      nodes = it->second;
    else nodes = m.boundary_nodes(bc.boundary);
    if (bc.components == DirichletCondition::Components::normal) normals = m.boundary_node_normals(bc.boundary, nodes);
    for (size_t j = 0; j < nodes.size(); ++j) {
      int n = nodes[j];
      const Vec2& X = m.nodes[size_t(n)];
      using C = DirichletCondition::Components;
      switch (bc.components) {
        case C::all:
          for (int i = 0; i < 2; ++i) constraint_refs_.push_back({int(k), n, dofs_.constrain_component(n, i), i, X});
          break;
        case C::x:
          constraint_refs_.push_back({int(k), n, dofs_.constrain_component(n, 0), 0, X});
          break;
        case C::y:
          constraint_refs_.push_back({int(k), n, dofs_.constrain_component(n, 1), 1, X});
          break;
        case C::normal:
          constraint_refs_.push_back({int(k), n, dofs_.constrain_direction(n, normals[j]), -1, X});
          break;
      }
    }
  }
  for (const std::string& b : setup_.coupled_dirichlet) {
    auto nodes = m.boundary_nodes(b);
    external_values_[b].assign(2 * nodes.size(), 0.0);
    for (size_t j = 0; j < nodes.size(); ++j)
      for (int i = 0; i < 2; ++i) external_refs_.push_back({b, int(2 * j) + i, dofs_.constrain_component(nodes[j], i)});
  }
  dofs_.finalize();
}

void SolidField::set_dirichlet_values(double t) {
  for (const ConstraintRef& r : constraint_refs_) {
    const DirichletCondition& bc = setup_.dirichlet[size_t(r.condition)];
    int which = r.component == 1 && bc.components == DirichletCondition::Components::all ? 1 : 0;
    double v = bc.value[size_t(which)]({r.position.x(), r.position.y(), t}) * bc.curve(t);
    dofs_.set_value(r.id, v);
  }
  for (const ExternalRef& r : external_refs_)
    dofs_.set_value(r.id, external_values_[r.boundary][size_t(r.value_index)]);
  dofs_.apply_constraints(u_);
}

void SolidField::initialize(double t0) {
  t_ = t_new_ = t0;
  const Mesh<2>& m = setup_.mesh;
  for (int n = 0; n < m.n_nodes(); ++n) {
    const Vec2& X = m.nodes[size_t(n)];
    for (int i = 0; i < 2; ++i) {
      u_[size_t(2 * n + i)] = setup_.initial_displacement[size_t(i)]({X.x(), X.y()});
      v_[size_t(2 * n + i)] = setup_.initial_velocity[size_t(i)]({X.x(), X.y()});
    }
  }
  set_dirichlet_values(t0);
  u_old_ = u_;
  v_old_ = v_;
  u_before_.clear();
  v_before_.clear();
  try {
    g_old_ = net_force(t0);
  } catch (const InvertedElementError& e) {
    throw SolverError("body '" + setup_.name + "': the initial state is inverted: " + e.what() +
                      " at t = " + std::to_string(t0) +
                      "\n  hint: the prescribed displacements (or the initial displacement) at the "
                      "start already invert the mesh; ramp them in with a curve that is 0 at t = 0");
  }
}

SolidField::BdfCoefficients SolidField::bdf_coefficients() const {
  if (u_before_.empty()) return {1, -1, 0};
  // Variable-step BDF2's parasitic root is w^2 / (1 + 2w): above 1 for w > 1 + sqrt(2). A full
  // step right after cut-backs (w = 2^k) follows a step of ratio 1 / w, and the two roots' product
  // is 1 / (5 + 2w + 2 / w) < 1 / 9, so that is safe; steady growth by more is refused by the case
  // check (solid_case.cpp). Backward Euler there instead was ten times less accurate
  // (SolidTime.Bdf2StaysStableWhenTheStepGrowsAfterCutBacks).
  const double w = dt_ / (t_ - t_before_);
  return {(1 + 2 * w) / (1 + w), -(1 + w), w * w / (1 + w)};
}

void SolidField::update_velocity() {
  if (!setup_.dynamic) return;
  if (setup_.bdf2) {
    const BdfCoefficients a = bdf_coefficients();
    for (size_t i = 0; i < u_.size(); ++i)
      v_[i] = (a.a0 * u_[i] + a.a1 * u_old_[i] + (a.a2 != 0 ? a.a2 * u_before_[i] : 0.0)) / dt_;
    return;
  }
  const double th = setup_.theta;
  for (size_t i = 0; i < u_.size(); ++i) v_[i] = (u_[i] - u_old_[i]) / (th * dt_) - (1 - th) / th * v_old_[i];
}

void SolidField::begin_step(double t_new) {
  t_new_ = t_new;
  dt_ = t_new - t_;
  // From the accepted state, or from the last converged iterate of this step (a coupling
  // iteration solves it again under slightly changed loads).
  u_ = iterate_from_ == t_ && iterate_to_ == t_new ? u_iterate_ : u_old_;
  set_dirichlet_values(t_new);
  update_velocity();
  timings_ = {};
}

// Newton from the accepted state with the new prescribed values alone moves the constrained nodes
// and nothing else: the cells along them are distorted by the whole increment (a block rotated by
// 15 degrees in a step inverts the cells next to its boundary, and at nu = 0.4999 the J^(-2 beta)
// term, beta = 2500, puts the residual near 1e50). Instead, as BACI's "TangDis" predictor: at the
// accepted state, the linearised response to the increment of the prescribed values,
//   u = u_old + dg + T ds,  K_ff ds = -(R_f(u_old) + (K dg)_f).
// An affine increment (a rigid rotation of the boundary) is in the Q1 space and has a constant
// tangent's exact response: the prediction is the rotated state. A prediction the linearisation
// cannot reach (an inadmissible state) falls back to the old start.
void SolidField::predict() {
  if (iterate_from_ == t_ && iterate_to_ == t_new_) return;  // a coupling iteration: its last iterate
  std::vector<double> jump(u_.size());
  bool moved = false;
  for (size_t i = 0; i < u_.size(); ++i) {
    jump[i] = u_[i] - u_old_[i];
    if (jump[i] != 0) moved = true;
  }
  if (!moved) return;
  const std::vector<double> jumped = u_;
  auto fall_back = [&] {
    u_ = jumped;
    update_velocity();
  };
  const auto t0 = std::chrono::steady_clock::now();
  u_ = u_old_;
  update_velocity();
  lift_ = std::move(jump);
  try {
    assemble(true);
  } catch (const LocalStateError&) {
    lift_.clear();
    return fall_back();
  }
  lift_.clear();
  const auto r = assembler_->residual();
  std::vector<double> rhs(r.size()), delta(r.size());
  for (size_t i = 0; i < r.size(); ++i) rhs[i] = -r[i];
  const auto t1 = std::chrono::steady_clock::now();
  solver_.solve(assembler_->matrix(), rhs, delta);
  u_ = jumped;
  dofs_.add_free(u_, delta, 1);
  update_velocity();
  try {
    assemble(false);
  } catch (const LocalStateError&) {
    fall_back();
  }
  const auto t2 = std::chrono::steady_clock::now();
  predictor_s_ = {std::chrono::duration<double>(t1 - t0).count(), std::chrono::duration<double>(t2 - t1).count()};
}

namespace {
// The largest residual of a solve over its first: the watchdog's full steps ran into a wall
// (the J^(-2 beta) term of a nearly incompressible material) when it is this large; a slender
// body's legitimate rise is ~1e4 (CSM1: 0.4 -> 5200, docs/solid.md).
double residual_rise(const NewtonReport& rep) {
  double peak = 0;
  for (double r : rep.residuals)
    if (std::isfinite(r)) peak = std::max(peak, r);
  return rep.residuals.empty() || !(rep.residuals.front() > 0) ? 0.0 : peak / rep.residuals.front();
}
}  // namespace

NewtonReport SolidField::solve_step(double t_new) {
  if (!interface_springs_.empty()) {
    spring_anchor_ = u_iterate_.empty() ? u_ : u_iterate_;
    for (const auto& [boundary, d] : given_anchor_) {
      const std::vector<int> nodes = setup_.mesh.boundary_nodes(boundary);
      for (size_t j = 0; j < nodes.size(); ++j)
        for (int i = 0; i < 2; ++i) spring_anchor_[size_t(2 * nodes[j] + i)] = d[2 * j + size_t(i)];
    }
  }
  begin_step(t_new);
  predict();
  const std::vector<double> start = u_;
  NewtonReport rep = solve_newton(*this, solver_, setup_.newton, log_);
  if (!rep.converged && setup_.newton.line_search == LineSearch::watchdog && residual_rise(rep) > 1e6) {
    // The same solve backtracking on the residual instead.
    const double rise = residual_rise(rep);
    u_ = start;
    update_velocity();
    NewtonOptions backtracking = setup_.newton;
    backtracking.line_search = LineSearch::residual;
    NewtonReport again = solve_newton(*this, solver_, backtracking, log_);
    char why[200];
    std::snprintf(why, sizeof why, " (after the watchdog line search, whose full steps raised the residual %.3g-fold, "
                  "also with line_search: residual)", rise);
    if (!again.converged) again.failure += why;
    again.iterations += rep.iterations;
    again.assemble_s += rep.assemble_s;
    again.solve_s += rep.solve_s;
    rep = std::move(again);
  }
  rep.assemble_s += predictor_s_.assemble_s;
  rep.solve_s += predictor_s_.solve_s;
  predictor_s_ = {};
  iterate_from_ = iterate_to_ = -1;
  if (rep.converged) u_iterate_ = u_, iterate_from_ = t_, iterate_to_ = t_new;
  timings_.assemble_s = rep.assemble_s;
  timings_.solve_s = rep.solve_s;
  return rep;
}

void SolidField::accept_step() {
  if (setup_.dynamic && setup_.bdf2) t_before_ = t_, u_before_ = u_old_, v_before_ = v_old_;
  t_ = t_new_;
  u_old_ = u_;
  v_old_ = v_;
  g_old_ = net_force(t_);
}

void SolidField::restore(const Checkpoint& c) {
  t_ = t_new_ = c.t;
  u_old_ = u_ = c.u;
  v_old_ = v_ = c.v;
  g_old_ = c.g;
  t_before_ = c.t_before;
  u_before_ = c.u_before;
  v_before_ = c.v_before;
}

void SolidField::update(std::span<const double> delta, double alpha) {
  dofs_.add_free(u_, delta, alpha);
  update_velocity();
}

double SolidField::state_norm() const {
  double s = 0;
  for (double x : u_) s += x * x;
  return std::sqrt(s);
}

Vec2 SolidField::body_force_at(int cell, int q, const Vec2& X, double t) const {
  Vec2 b = Vec2::Zero();
  if (setup_.body_force) {
    double c = setup_.body_force_curve(t);
    for (int i = 0; i < 2; ++i) b[i] = (*setup_.body_force)[size_t(i)]({X.x(), X.y(), t}) * c;
  }
  if (!manufactured_force_.empty()) b += manufactured_force_[size_t(cell * nq_ + q)];
  return b;
}

void SolidField::add_external_loads(double t, double weight, std::vector<double>& f) const {
  // Nominal tractions on boundary facets and interface forces.
  add_traction_loads(setup_.mesh, setup_.loads, t, weight, 2, f);
  for (const auto& [boundary, forces] : interface_forces_)
    add_nodal_forces(setup_.mesh, boundary, forces, weight, 2, 0, f);
}

void SolidField::assemble(bool with_jacobian) {
  const Mesh<2>& m = setup_.mesh;
  const bool dyn = setup_.dynamic;
  const bool bdf2 = dyn && setup_.bdf2;
  const double th = dyn && !bdf2 ? setup_.theta : 1.0;
  // The acceleration is (a0 v1 + a1 v0 + a2 v_-1) / dt; theta's (v1 - v0) / dt is {1, -1, 0}.
  const BdfCoefficients a = bdf2 ? bdf_coefficients() : BdfCoefficients{1, -1, 0};
  // d(inertia)/d(d1): a0 / dt from the acceleration times a0 / dt (BDF2) or 1 / (theta dt) from
  // the velocity (theta).
  const double mass_factor = !dyn ? 0.0 : bdf2 ? a.a0 * a.a0 / (dt_ * dt_) : 1.0 / (th * dt_ * dt_);
  assembler_->begin(with_jacobian);
  LocalVec Re;
  LocalMat Ke;
  for (int c = 0; c < m.n_cells(); ++c) {
    Re.setZero();
    if (with_jacobian) Ke.setZero();
    LocalMat* K = with_jacobian ? &Ke : nullptr;
    Nodal dV;
    if (dyn) {
      dV = (a.a0 * gather(m, c, v_) + a.a1 * gather(m, c, v_old_)) / dt_;
      if (a.a2 != 0) dV += a.a2 * gather(m, c, v_before_) / dt_;
    }
    LocalVec Ri;
    LocalMat Ki;
    cell_internal_force(c, t_new_, with_jacobian, Ri, Ki);
    if (dyn)
      for (int q = 0; q < nq_; ++q)
        kernels::inertia(N_[size_t(q)], setup_.density * JxW_[size_t(c * nq_ + q)], dV, mass_factor, Re, K);
    Re += th * Ri;
    if (with_jacobian) Ke += th * Ki;
    if (!lift_.empty()) {  // the predictor: the tangent's response to the prescribed increment
      LocalVec g;
      const Nodal G = gather(m, c, lift_);
      for (int k = 0; k < 4; ++k) g[2 * k] = G(0, k), g[2 * k + 1] = G(1, k);
      Re += Ke * g;
    }
    assembler_->add_cell(c, with_jacobian ? Ke.data() : nullptr, Re.data());
  }
  for (const auto& [boundary, springs] : interface_springs_)
    for (const auto& [node, k] : springs)
      for (int i = 0; i < 2; ++i) {
        const int dof = 2 * node + i;
        const double r = k * (u_[size_t(dof)] - spring_anchor_[size_t(dof)]);
        assembler_->add_dofs(std::span<const int>(&dof, 1), with_jacobian ? &k : nullptr, &r);
      }
  // Boundary loads at t_new (theta-weighted) and the old net force (1 - theta weighted).
  std::vector<double> extra(size_t(dofs_.n_dofs()), 0.0);
  add_external_loads(t_new_, -th, extra);
  if (dyn && th < 1)
    for (size_t i = 0; i < extra.size(); ++i) extra[i] += (1 - th) * g_old_[i];
  std::vector<double> extra_free(size_t(dofs_.n_free()));
  dofs_.restrict(extra, extra_free);
  auto R = assembler_->residual_mutable();
  for (size_t i = 0; i < extra_free.size(); ++i) R[i] += extra_free[i];
  assembler_->end();
  if (with_jacobian) jacobian_assembled_ = true;
}

std::vector<double> SolidField::net_force(double t) const {
  const Mesh<2>& m = setup_.mesh;
  std::vector<double> g(size_t(dofs_.n_dofs()), 0.0);
  LocalVec Re;
  LocalMat unused;
  for (int c = 0; c < m.n_cells(); ++c) {
    cell_internal_force(c, t, false, Re, unused);
    for (int a = 0; a < 4; ++a)
      for (int i = 0; i < 2; ++i) g[size_t(2 * m.cells[size_t(c)][size_t(a)] + i)] += Re[2 * a + i];
  }
  add_external_loads(t, -1.0, g);
  return g;
}

double SolidField::cell_internal_force(int c, double t, bool with_tangent, LocalVec& R, LocalMat& K) const {
  const Mesh<2>& m = setup_.mesh;
  R.setZero();
  if (with_tangent) K.setZero();
  LocalMat* Kp = with_tangent ? &K : nullptr;
  const Nodal U = gather(m, c, u_);
  Mat2 F0 = Mat2::Identity();
  double J0m1 = 0;
  if (setup_.fbar) {
    const Mat2 H0 = kernels::displacement_gradient(U, dN0_[size_t(c)]);
    F0 += H0;
    J0m1 = kernels::det_minus_one(H0);
    if (!(1 + J0m1 > 0)) throw InvertedElementError(c, -1, F0.determinant());
  }
  const bool loaded = setup_.body_force || !manufactured_force_.empty();
  const auto X = cell_coords(m, c);
  double psi = 0;
  Response2 r;
  for (int q = 0; q < nq_; ++q) {
    const Grads& dN = dN_[size_t(c * nq_ + q)];
    const double w = JxW_[size_t(c * nq_ + q)];
    const Mat2 H = kernels::displacement_gradient(U, dN);
    const Mat2 F = Mat2::Identity() + H;
    const double J = F.determinant();
    if (!(J > 0)) throw InvertedElementError(c, q, J);
    try {
      if (setup_.fbar) {
        const kernels::FbarGradient bar = kernels::fbar_gradient(H, J0m1);
        model_->evaluate(bar.H, with_tangent, r);
        kernels::fbar_internal_force(dN, dN0_[size_t(c)], F, F0, bar.s, r, w, R, Kp);
      } else {
        model_->evaluate(H, with_tangent, r);
        kernels::internal_force(dN, r, w, R, Kp);
      }
    } catch (const PlaneStressFailure& f) {
      throw InvertedElementError(c, q, J * f.F33);
    }
    psi += r.psi * w;
    if (loaded) kernels::volume_load(N_[size_t(q)], body_force_at(c, q, X * N_[size_t(q)], t), w, R);
  }
  return psi;
}

double SolidField::kinetic_energy() const {
  if (!(setup_.density > 0)) return 0;
  const Mesh<2>& m = setup_.mesh;
  double e = 0;
  for (int c = 0; c < m.n_cells(); ++c) {
    const Nodal V = gather(m, c, v_);
    for (int q = 0; q < nq_; ++q) {
      Vec2 v = V * N_[size_t(q)];
      e += 0.5 * setup_.density * v.squaredNorm() * JxW_[size_t(c * nq_ + q)];
    }
  }
  return e;
}

Vec2 SolidField::momentum() const {
  if (!(setup_.density > 0)) return Vec2::Zero();
  const Mesh<2>& m = setup_.mesh;
  Vec2 p = Vec2::Zero();
  for (int c = 0; c < m.n_cells(); ++c) {
    const Nodal V = gather(m, c, v_);
    for (int q = 0; q < nq_; ++q) p += setup_.density * (V * N_[size_t(q)]) * JxW_[size_t(c * nq_ + q)];
  }
  return p;
}

double SolidField::strain_energy() const {
  const Mesh<2>& m = setup_.mesh;
  double e = 0;
  Response2 r;
  for (int c = 0; c < m.n_cells(); ++c) {
    const Nodal U = gather(m, c, u_);
    const double J0m1 = setup_.fbar ? kernels::det_minus_one(kernels::displacement_gradient(U, dN0_[size_t(c)])) : 0;
    for (int q = 0; q < nq_; ++q) {
      Mat2 H = kernels::displacement_gradient(U, dN_[size_t(c * nq_ + q)]);
      if (setup_.fbar) H = kernels::fbar_gradient(H, J0m1).H;
      model_->evaluate(H, false, r);
      e += r.psi * JxW_[size_t(c * nq_ + q)];
    }
  }
  return e;
}

Vec2 SolidField::reaction(const std::string& boundary) const {
  std::vector<double> g = net_force(t_);
  Vec2 sum = Vec2::Zero();
  for (int n : setup_.mesh.boundary_nodes(boundary)) sum += Vec2(g[size_t(2 * n)], g[size_t(2 * n + 1)]);
  return sum;
}

ErrorNorms SolidField::manufactured_errors() const {
  const Mesh<2>& m = setup_.mesh;
  QuadratureRule<2> rule = gauss<2>(4);
  CellValues<2> cv(rule);
  double l2 = 0, h1 = 0;
  for (int c = 0; c < m.n_cells(); ++c) {
    auto X = cell_coords(m, c);
    cv.reinit(X, c);
    const Nodal U = gather(m, c, u_);
    for (int q = 0; q < cv.n_points(); ++q) {
      Vec2 x = cv.point(X, q);
      Jet<2> vars[2] = {Jet<2>::variable(x.x(), 0), Jet<2>::variable(x.y(), 1)};
      Vec2 uh = U * cv.N(q);
      Mat2 Gh = U * cv.dN(q).transpose();
      for (int i = 0; i < 2; ++i) {
        Jet<2> ue = (*setup_.manufactured)[size_t(i)].evaluate<Jet<2>>(std::span<const Jet<2>>(vars, 2));
        l2 += std::pow(uh[i] - ue.v, 2) * cv.JxW(q);
        h1 += (Gh.row(i).transpose() - ue.g).squaredNorm() * cv.JxW(q);
      }
    }
  }
  return {std::sqrt(l2), std::sqrt(h1)};
}

std::vector<OutputField> SolidField::output_fields() const {
  const Mesh<2>& m = setup_.mesh;
  using C = OutputField::Center;
  OutputField disp{"displacement", C::node, 3, {}}, vel{"velocity", C::node, 3, {}};
  for (int n = 0; n < m.n_nodes(); ++n) {
    disp.values.insert(disp.values.end(), {u_[size_t(2 * n)], u_[size_t(2 * n + 1)], 0.0});
    vel.values.insert(vel.values.end(), {v_[size_t(2 * n)], v_[size_t(2 * n + 1)], 0.0});
  }
  // Cell averages of the Cauchy stress, its von Mises value, and J.
  OutputField stress{"cauchy_stress", C::cell, 9, {}}, mises{"von_mises", C::cell, 1, {}}, jac{"J", C::cell, 1, {}};
  Response2 r;
  for (int c = 0; c < m.n_cells(); ++c) {
    const Nodal U = gather(m, c, u_);
    Mat3 sigma = Mat3::Zero();
    double Jsum = 0, wsum = 0;
    const double J0m1 = setup_.fbar ? kernels::det_minus_one(kernels::displacement_gradient(U, dN0_[size_t(c)])) : 0;
    for (int q = 0; q < nq_; ++q) {
      Mat2 H = kernels::displacement_gradient(U, dN_[size_t(c * nq_ + q)]);
      if (setup_.fbar) H = kernels::fbar_gradient(H, J0m1).H;
      model_->evaluate(H, false, r);
      const Mat2 F = Mat2::Identity() + H;
      double J3 = F.determinant() * r.F33, w = JxW_[size_t(c * nq_ + q)];
      Mat3 s = Mat3::Zero();
      s.topLeftCorner<2, 2>() = r.P * F.transpose() / J3;
      s(2, 2) = r.P33 * r.F33 / J3;
      sigma += w * s;
      Jsum += w * J3;
      wsum += w;
    }
    sigma /= wsum;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) stress.values.push_back(sigma(i, j));
    Mat3 dev = sigma - sigma.trace() / 3 * Mat3::Identity();
    mises.values.push_back(std::sqrt(1.5 * dev.squaredNorm()));
    jac.values.push_back(Jsum / wsum);
  }
  return {disp, vel, stress, mises, jac};
}

void SolidField::set_interface_forces(const std::string& boundary, std::span<const double> forces) {
  size_t n = setup_.mesh.boundary_nodes(boundary).size();
  if (forces.size() != 2 * n)
    throw UserError("interface forces on '" + boundary + "': expected " + std::to_string(2 * n) +
                    " values (2 per node), got " + std::to_string(forces.size()));
  interface_forces_[boundary].assign(forces.begin(), forces.end());
}

void SolidField::set_interface_spring(const std::string& boundary, double stiffness_per_area) {
  const Mesh<2>& m = setup_.mesh;
  std::map<int, double> share;  // each node's half of its boundary facets
  for (const auto& f : m.boundary(boundary)) {
    const auto nodes = m.facet_nodes(f);
    const double L = (m.nodes[size_t(nodes[1])] - m.nodes[size_t(nodes[0])]).norm();
    for (int n : nodes) share[n] += 0.5 * L;
  }
  std::vector<std::pair<int, double>>& springs = interface_springs_[boundary];
  springs.clear();
  for (const auto& [n, L] : share) springs.push_back({n, stiffness_per_area * L});
}

void SolidField::set_interface_spring_anchor(const std::string& boundary, std::span<const double> displacement) {
  if (displacement.size() != 2 * setup_.mesh.boundary_nodes(boundary).size())
    throw UserError("spring anchor on '" + boundary + "': expected 2 values per node, got " +
                    std::to_string(displacement.size()));
  given_anchor_[boundary].assign(displacement.begin(), displacement.end());
}

std::vector<double> SolidField::interface_positions(const std::string& boundary) const {
  std::vector<double> x = u_;
  for (int n = 0; n < setup_.mesh.n_nodes(); ++n)
    for (int i = 0; i < 2; ++i) x[size_t(2 * n + i)] += setup_.mesh.nodes[size_t(n)][i];
  return boundary_vectors(setup_.mesh, boundary, x, 2);
}

std::vector<double> SolidField::interface_displacements(const std::string& boundary) const {
  return boundary_vectors(setup_.mesh, boundary, u_, 2);
}

void SolidField::set_interface_displacements(const std::string& boundary, std::span<const double> values) {
  set_coupled_values(external_values_, "body '" + setup_.name + "'", boundary, values);
}

std::vector<double> SolidField::interface_reactions(const std::string& boundary) const {
  return boundary_vectors(setup_.mesh, boundary, net_force(t_new_), 2);
}

std::vector<double> SolidField::interface_velocities(const std::string& boundary) const {
  return boundary_vectors(setup_.mesh, boundary, v_, 2);
}

std::vector<std::pair<int, double>> SolidField::free_terms(int node, int component) const {
  std::vector<std::pair<int, double>> t;
  dofs_.dof_terms(2 * node + component, t);
  return t;
}

std::vector<std::pair<int, double>> SolidField::load_rows(int node, int component) const {
  // assemble: R_free += T^T (-theta * load)
  std::vector<std::pair<int, double>> t = free_terms(node, component);
  const double theta = setup_.dynamic && !setup_.bdf2 ? setup_.theta : 1.0;
  for (auto& [f, w] : t) w *= -theta;
  return t;
}

std::vector<double> SolidField::interface_compliance(const std::string& boundary) {
  if (!jacobian_assembled_) assemble(true);
  return boundary_compliance(
      solver_, assembler_->matrix(), dofs_.n_free(), setup_.mesh.boundary_nodes(boundary),
      [&](int node, int c) { return load_rows(node, c); }, [&](int node, int c) { return free_terms(node, c); });
}

}  // namespace asperity::solid
