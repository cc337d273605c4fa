#include "poro_solver/manufactured.hpp"

#include "fem/dual.hpp"
#include "fem/jet.hpp"

namespace asperity::poro {
namespace {

struct Jets {
  Jet<2> d[2], v[2], p;
};

Jets evaluate(const Manufactured& m, const Eigen::Vector2d& X) {
  Jet<2> vars[2] = {Jet<2>::variable(X.x(), 0), Jet<2>::variable(X.y(), 1)};
  std::span<const Jet<2>> s(vars, 2);
  Jets j;
  for (int i = 0; i < 2; ++i) {
    j.d[i] = m.displacement[size_t(i)].evaluate<Jet<2>>(s);
    j.v[i] = m.velocity[size_t(i)].evaluate<Jet<2>>(s);
  }
  j.p = m.pressure.evaluate<Jet<2>>(s);
  return j;
}

}  // namespace

ManufacturedPoint manufactured_point(const Manufactured& m, const Eigen::Vector2d& X) {
  Jets j = evaluate(m, X);
  ManufacturedPoint out;
  for (int i = 0; i < 2; ++i) {
    out.d[i] = j.d[i].v;
    out.v[i] = j.v[i].v;
    out.grad_d.row(i) = j.d[i].g.transpose();
  }
  out.p = j.p.v;
  out.grad_p = j.p.g;
  return out;
}

kernels::PointSources manufactured_sources(const PoroMaterial& mat, const Manufactured& m, const Eigen::Vector2d& X) {
  using D = Dual<2>;
  Jets j = evaluate(m, X);
  auto entry = [](const Jet<2>& u, int J, double delta) {
    return D(delta + u.g[J], Eigen::Vector2d(u.h(J, 0), u.h(J, 1)));
  };
  M2<D> F{entry(j.d[0], 0, 1), entry(j.d[0], 1, 0), entry(j.d[1], 0, 0), entry(j.d[1], 1, 1)};
  D p(j.p.v, j.p.g);
  V2<D> Gp{entry(j.p, 0, 0), entry(j.p, 1, 0)};
  V2<D> v{D(j.v[0].v, j.v[0].g), D(j.v[1].v, j.v[1].g)};
  D J = det(F);
  M2<D> Fi = inverse(F, J), FiT = transpose(Fi);
  PorosityState<D> ps = solve_porosity(mat, J, p);
  D K = material_permeability(mat, ps.Jphi);
  M2<D> C = transpose(F) * F, Ci = Fi * FiT;
  M2<D> P = F * mixture_stress(mat, C, Ci, J, ps.Jphi, p);
  const double divP[2] = {P.a.d[0] + P.b.d[1], P.c.d[0] + P.d.d[1]};
  V2<D> gp = FiT * Gp;
  V2<D> drag = (mat.viscosity * ps.phi * J / K) * ((FiT * Fi) * v);
  kernels::PointSources s;
  for (int i = 0; i < 2; ++i) {
    double g = i == 0 ? gp.x.v : gp.y.v, dr = i == 0 ? drag.x.v : drag.y.v;
    s.f_d[i] = -divP[i] - J.v * ps.phi.v * (g + dr);
    s.f_v[i] = g + dr;
  }
  // div(phi v) = d(phi v_i)/dX_J Fi_Ji
  V2<D> w = ps.phi * v;
  s.f_p = w.x.d[0] * Fi.a.v + w.x.d[1] * Fi.c.v + w.y.d[0] * Fi.b.v + w.y.d[1] * Fi.d.v;
  return s;
}

}  // namespace asperity::poro
