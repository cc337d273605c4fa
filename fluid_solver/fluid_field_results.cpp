// Results of the CutFEM fluid field: point values, forces on the embedded bodies, errors against
// a manufactured solution, output fields and the condition number.
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

#include "fem/petsc.hpp"
#include "fem/quadrature.hpp"
#include "fem/segment.hpp"
#include "fluid_solver/fluid_field.hpp"

namespace asperity::fluid {

Vec2 FluidField::velocity(const Vec2& p) const {
  const int c = setup_.grid.locate(p);
  const std::array<double, 12> x = gather(c);
  const auto F = kernels::fields(x.data(), shape(c, p));
  return {F.u[0], F.u[1]};
}

double FluidField::pressure(const Vec2& p) const {
  const int c = setup_.grid.locate(p);
  const std::array<double, 12> x = gather(c);
  return kernels::fields(x.data(), shape(c, p)).p;
}

void FluidField::visit_traction_points(int b, const TractionVisitor& visit) const {
  const cut::BackgroundGrid& g = setup_.grid;
  const bool porous = setup_.bodies[size_t(b)].porous.has_value();
  for (int c = 0; c < g.n_cells(); ++c) {
    const cut::CellCut& cc = cut_.cell(c);
    if (cc.kind != cut::CellKind::cut) continue;
    const std::array<double, 12> x = gather(c);
    // the mean penalty's force per unit length, spread uniformly over the cell's pieces of body b
    const bool mean_penalty = setup_.stabilisation.mean_penalty() && !porous;
    Vec2 mean_traction = Vec2::Zero();
    if (mean_penalty) {
      kernels::MeanPenalty<double> m;
      for (const cut::InterfacePiece& piece : cc.interface) {
        if (piece.body != b) continue;
        for (double s : gauss_points(2).x) {
          const Vec2 p = piece.a + 0.5 * (1 + s) * (piece.b - piece.a);
          const Vec2 gv = boundary_velocity(piece, p);
          const double gd[2] = {gv.x(), gv.y()};
          kernels::accumulate_mean_penalty(x.data(), shape(c, p), gd, 0.5 * piece.length(), m);
        }
      }
      if (m.length > 0)
        mean_traction = kernels::mean_penalty_factor(setup_.flow, setup_.stabilisation, step_parameters(), m, g.h(c)) *
                        Vec2(m.du[0], m.du[1]);
    }
    for (const cut::InterfacePiece& piece : cc.interface) {
      if (piece.body != b) continue;
      for (double s : gauss_points(2).x) {
        const Vec2 p = piece.a + 0.5 * (1 + s) * (piece.b - piece.a);
        const double w = 0.5 * piece.length();
        if (porous) {
          const kernels::PorousTraction t = kernels::porous_traction(
              setup_.flow, setup_.stabilisation, step_parameters(), x.data(), shape(c, p), piece.normal,
              porous_data(piece, p), g.h(c));
          visit(piece, p, w * t.skeleton, w * t.fluid);
          continue;
        }
        const Vec2 gv = boundary_velocity(piece, p);
        const double gd[2] = {gv.x(), gv.y()};
        Vec2 t = kernels::body_traction(setup_.flow, setup_.stabilisation, step_parameters(), x.data(), shape(c, p),
                                        piece.normal, gd, g.h(c), w, mean_penalty ? 0.0 : w);
        if (mean_penalty) t += w * mean_traction;
        visit(piece, p, t, Vec2::Zero());
      }
    }
  }
}

Vec2 FluidField::body_force(int b) const {
  Vec2 F = Vec2::Zero();
  visit_traction_points(b, [&](const cut::InterfacePiece&, const Vec2&, const Vec2& t, const Vec2&) { F += t; });
  return F;
}

std::vector<Vec2> FluidField::nodal_forces(int b, bool fluid_phase) const {
  const std::vector<Vec2>& V = cut_body_vertices_[size_t(b)];
  const size_t nv = setup_.bodies[size_t(b)].vertices.size();
  std::vector<Vec2> F(nv, Vec2::Zero());
  visit_traction_points(b, [&](const cut::InterfacePiece& piece, const Vec2& p, const Vec2& t, const Vec2& tf) {
    // Position on the body segment, from the point itself (robust to the piece's direction).
    const double along = segment_parameter(V[size_t(piece.segment)], V[(size_t(piece.segment) + 1) % nv], p);
    const Vec2& f = fluid_phase ? tf : t;
    F[size_t(piece.segment)] += (1 - along) * f;
    F[(size_t(piece.segment) + 1) % nv] += along * f;
  });
  return F;
}

FlowErrors FluidField::errors() const {
  FlowErrors e;
  if (!setup_.exact) return e;
  const cut::BackgroundGrid& g = setup_.grid;
  // Pressure is compared up to a constant when it was pinned (no outflow side).
  struct Sample {
    Vec2 x;
    double w;
    int c;
  };
  std::vector<Sample> samples;
  for (int c = 0; c < g.n_cells(); ++c) {
    const cut::CellCut& cc = cut_.cell(c);
    if (cc.kind == cut::CellKind::outside) continue;
    if (cc.kind == cut::CellKind::cut) {
      for (const cut::QuadraturePoint& q : cc.points) samples.push_back({q.x, q.w, c});
      continue;
    }
    const Vec2 mid = 0.5 * (g.lower(c) + g.upper(c)), half = 0.5 * (g.upper(c) - g.lower(c));
    const GaussPoints& g3 = gauss_points(3);
    for (size_t a = 0; a < 3; ++a)
      for (size_t b = 0; b < 3; ++b)
        samples.push_back({mid + Vec2(half.x() * g3.x[a], half.y() * g3.x[b]), g3.w[a] * g3.w[b] * half.prod(), c});
  }
  double p_shift = 0, area = 0;
  std::array<double, 12> xc{};
  int last = -1;
  auto eval = [&](const Sample& s) {
    if (s.c != last) xc = gather(s.c), last = s.c;
    return kernels::fields(xc.data(), shape(s.c, s.x));
  };
  if (topo_.pressure_pin() >= 0) {
    for (const Sample& s : samples) {
      p_shift += s.w * (eval(s).p - setup_.exact->p(s.x));
      area += s.w;
    }
    p_shift /= area;
  }
  for (const Sample& s : samples) {
    const auto F = eval(s);
    const Vec2 u = setup_.exact->u(s.x);
    const Eigen::Matrix2d G = setup_.exact->grad_u(s.x);
    for (int i = 0; i < 2; ++i) {
      e.vel_l2 += s.w * std::pow(F.u[i] - u[i], 2);
      for (int j = 0; j < 2; ++j) e.vel_h1 += s.w * std::pow(F.g[i][j] - G(i, j), 2);
    }
    e.p_l2 += s.w * std::pow(F.p - p_shift - setup_.exact->p(s.x), 2);
  }
  e.vel_l2 = std::sqrt(e.vel_l2), e.vel_h1 = std::sqrt(e.vel_h1), e.p_l2 = std::sqrt(e.p_l2);
  return e;
}

std::vector<OutputField> FluidField::output_fields() const {
  const int nn = setup_.grid.n_nodes(), nc = setup_.grid.n_cells();
  OutputField u{"velocity", OutputField::Center::node, 3, std::vector<double>(size_t(3 * nn), 0.0)};
  OutputField p{"pressure", OutputField::Center::node, 1, std::vector<double>(size_t(nn), 0.0)};
  OutputField frac{"fluid_fraction", OutputField::Center::cell, 1, std::vector<double>(size_t(nc), 0.0)};
  for (int n = 0; n < nn; ++n) {
    u.values[size_t(3 * n)] = x_[size_t(3 * n)];
    u.values[size_t(3 * n + 1)] = x_[size_t(3 * n + 1)];
    p.values[size_t(n)] = x_[size_t(3 * n + 2)];
  }
  for (int c = 0; c < nc; ++c) frac.values[size_t(c)] = cut_.active(c) ? cut_.cell(c).fluid_fraction : 0.0;
  return {u, p, frac};
}

double FluidField::condition_number() {
  const int n = n_free_dofs();
  if (n > 6000)
    throw UserError("condition_estimate: " + std::to_string(n) + " unknowns is too many for a dense SVD (limit 6000)");
  assemble(true);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  for (PetscInt r = 0; r < n; ++r) {
    PetscInt nc;
    const PetscInt* cols;
    const PetscScalar* vals;
    ASP_PETSC(MatGetRow(jacobian(), r, &nc, &cols, &vals));
    for (PetscInt k = 0; k < nc; ++k) A(r, cols[k]) = vals[k];
    ASP_PETSC(MatRestoreRow(jacobian(), r, &nc, &cols, &vals));
  }
  const Eigen::VectorXd sv = Eigen::BDCSVD<Eigen::MatrixXd>(A).singularValues();
  return sv(0) / sv(sv.size() - 1);
}

}  // namespace asperity::fluid
