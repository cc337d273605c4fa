#include "contact_broker/mortar.hpp"

#include <cmath>

#include "contact_broker/search.hpp"
#include "fem/quadrature.hpp"

namespace asperity::contact {
namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Parameter xi on the slave segment (xa, xb) whose point, moved along the interpolated normal,
// passes through p: solves (x_s(xi) - p) x n(xi) = 0 by Newton (quadratic in xi).
bool project_onto_slave(const Vec2& xa, const Vec2& xb, const Vec2& na, const Vec2& nb, const Vec2& p, double& xi) {
  xi = 0;
  double step = 0;
  for (int it = 0; it < 30; ++it) {
    Vec2 xs = 0.5 * (1 - xi) * xa + 0.5 * (1 + xi) * xb, n = 0.5 * (1 - xi) * na + 0.5 * (1 + xi) * nb;
    Vec2 dxs = 0.5 * (xb - xa), dn = 0.5 * (nb - na);
    double f = cross(xs - p, n), df = cross(dxs, n) + cross(xs - p, dn);
    if (std::abs(df) < 1e-300) return false;
    step = f / df;
    xi -= step;
    if (std::abs(step) < 1e-14) return std::isfinite(xi);
  }
  // For tiny segments round-off in f (relative to the segment length) keeps the steps near
  // 1e-11: accept what stagnated there (a position error of ~1e-10 segment lengths).
  return std::abs(step) < 1e-9 && std::isfinite(xi);
}

}  // namespace

std::vector<Vec2> nodal_normals(const Surface& s) {
  std::vector<Vec2> n(s.x.size(), Vec2::Zero());
  for (const auto& seg : s.segments) {
    Vec2 t = s.x[size_t(seg[1])] - s.x[size_t(seg[0])];
    Vec2 out(t.y(), -t.x());
    n[size_t(seg[0])] += out;
    n[size_t(seg[1])] += out;
  }
  for (Vec2& v : n)
    if (v.norm() > 0) v.normalize();
  return n;
}

MortarCoupling mortar_coupling(const Surface& slave, const Surface& master, double search_distance, int gauss_points) {
  MortarCoupling mc;
  const size_t ns = slave.x.size();
  mc.normal = nodal_normals(slave);
  mc.D.assign(ns, 0.0);
  mc.gap.assign(ns, 0.0);
  mc.M.assign(ns, {});
  mc.Mt.assign(ns, {});
  mc.Dt.assign(ns, {});
  mc.projected.assign(ns, 0);
  SegmentTree tree(master.x, master.segments);
  const auto rule = gauss_1d(gauss_points);
  std::vector<int> candidates;
  for (const auto& s : slave.segments) {
    const int a = s[0], b = s[1];
    const Vec2 &xa = slave.x[size_t(a)], &xb = slave.x[size_t(b)];
    const Vec2 &na = mc.normal[size_t(a)], &nb = mc.normal[size_t(b)];
    const Vec2 slave_out = Vec2((xb - xa).y(), -(xb - xa).x()).normalized();
    const double half_length = 0.5 * (xb - xa).norm();
    Box box;
    box.add(xa);
    box.add(xb);
    box.inflate(search_distance);
    candidates.clear();
    tree.query(box, candidates);
    for (int m : candidates) {
      const int c = master.segments[size_t(m)][0], d = master.segments[size_t(m)][1];
      const Vec2 &xc = master.x[size_t(c)], &xd = master.x[size_t(d)];
      const Vec2 master_out = Vec2((xd - xc).y(), -(xd - xc).x()).normalized();
      if (master_out.dot(slave_out) > -0.2) continue;  // not facing each other
      double xi_c, xi_d;
      if (!project_onto_slave(xa, xb, na, nb, xc, xi_c) || !project_onto_slave(xa, xb, na, nb, xd, xi_d)) continue;
      const double lo = std::max(-1.0, std::min(xi_c, xi_d)), hi = std::min(1.0, std::max(xi_c, xi_d));
      if (hi - lo <= 1e-12) continue;
      const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
      for (int q = 0; q < rule.size(); ++q) {
        const double xi = mid + half * rule.points[size_t(q)][0];
        const double w = rule.weights[size_t(q)] * half * half_length;
        const double Na = 0.5 * (1 - xi), Nb = 0.5 * (1 + xi);
        const double Pa = 0.5 * (1 - 3 * xi), Pb = 0.5 * (1 + 3 * xi);  // dual: int Pa Nb = 0
        const Vec2 x = Na * xa + Nb * xb;
        const Vec2 n = (Na * na + Nb * nb).normalized();
        const double denom = cross(0.5 * (xd - xc), n);
        if (std::abs(denom) < 1e-300) continue;
        const double eta = -cross(0.5 * (xc + xd) - x, n) / denom;
        if (std::abs(eta) > 1 + 1e-9) continue;
        const double Nc = 0.5 * (1 - eta), Nd = 0.5 * (1 + eta);
        const Vec2 xm = Nc * xc + Nd * xd;
        const double g = (xm - x).dot(n);
        mc.D[size_t(a)] += Na * w;
        mc.D[size_t(b)] += Nb * w;
        mc.gap[size_t(a)] += Na * g * w;
        mc.gap[size_t(b)] += Nb * g * w;
        mc.M[size_t(a)][c] += Pa * Nc * w;
        mc.M[size_t(a)][d] += Pa * Nd * w;
        mc.M[size_t(b)][c] += Pb * Nc * w;
        mc.M[size_t(b)][d] += Pb * Nd * w;
        mc.projected[size_t(a)] = mc.projected[size_t(b)] = 1;
        mc.Mt[size_t(a)][c] += Na * Nc * w;
        mc.Mt[size_t(a)][d] += Na * Nd * w;
        mc.Mt[size_t(b)][c] += Nb * Nc * w;
        mc.Mt[size_t(b)][d] += Nb * Nd * w;
        mc.Dt[size_t(a)][a] += Na * Na * w;
        mc.Dt[size_t(a)][b] += Na * Nb * w;
        mc.Dt[size_t(b)][a] += Nb * Na * w;
        mc.Dt[size_t(b)][b] += Nb * Nb * w;
      }
    }
  }
  return mc;
}

void contact_forces(const MortarCoupling& mc, const std::vector<double>& lambda, std::vector<double>& slave_forces,
                    std::vector<double>& master_forces, int master_nodes) {
  slave_forces.assign(2 * mc.D.size(), 0.0);
  master_forces.assign(2 * size_t(master_nodes), 0.0);
  for (size_t j = 0; j < mc.D.size(); ++j) {
    const Vec2 t = lambda[j] * mc.normal[j];
    slave_forces[2 * j] -= mc.D[j] * t.x();
    slave_forces[2 * j + 1] -= mc.D[j] * t.y();
    for (const auto& [k, m] : mc.M[j]) {
      master_forces[2 * size_t(k)] += m * t.x();
      master_forces[2 * size_t(k) + 1] += m * t.y();
    }
  }
}

std::array<int, 2> self_intersection(const Surface& s) {
  SegmentTree tree(s.x, s.segments);
  std::vector<int> near;
  for (size_t i = 0; i < s.segments.size(); ++i) {
    const Vec2 &p1 = s.x[size_t(s.segments[i][0])], &p2 = s.x[size_t(s.segments[i][1])];
    Box b;
    b.add(p1);
    b.add(p2);
    near.clear();
    tree.query(b, near);
    for (int j : near) {
      if (j <= int(i)) continue;
      const auto& sj = s.segments[size_t(j)];
      const auto& si = s.segments[i];
      if (sj[0] == si[0] || sj[0] == si[1] || sj[1] == si[0] || sj[1] == si[1]) continue;  // neighbours
      const Vec2 &q1 = s.x[size_t(sj[0])], &q2 = s.x[size_t(sj[1])];
      const double d1 = cross(p2 - p1, q1 - p1), d2 = cross(p2 - p1, q2 - p1);
      const double d3 = cross(q2 - q1, p1 - q1), d4 = cross(q2 - q1, p2 - q1);
      if (d1 * d2 < 0 && d3 * d4 < 0) return {int(i), j};
    }
  }
  return {-1, -1};
}

std::vector<double> pore_pressure_offset(const Surface& slave, const std::vector<Vec2>& nodal_normal,
                                         const std::vector<double>& pressure, const std::vector<char>& active) {
  const size_t ns = slave.x.size();
  std::vector<Vec2> f(ns, Vec2::Zero());
  std::vector<double> weight(ns, 0.0), fn(ns, 0.0);
  if (active.size() != ns || pressure.size() != ns) return fn;
  const double g = 1 / std::sqrt(3.0);
  for (const auto& seg : slave.segments) {
    const size_t a = size_t(seg[0]), b = size_t(seg[1]);
    const Vec2 t = slave.x[b] - slave.x[a];
    const double len = t.norm();
    const Vec2 n = len > 0 ? Vec2(Vec2(t.y(), -t.x()) / len) : Vec2(Vec2::Zero());
    weight[a] += 0.5 * len, weight[b] += 0.5 * len;
    if (!active[a] && !active[b]) continue;
    for (double xi : {-g, g}) {
      const double Na = 0.5 * (1 - xi), Nb = 0.5 * (1 + xi);
      const double chi = Na * double(active[a]) + Nb * double(active[b]);
      const double p = Na * pressure[a] + Nb * pressure[b];
      f[a] += 0.5 * len * Na * chi * p * n;
      f[b] += 0.5 * len * Nb * chi * p * n;
    }
  }
  for (size_t j = 0; j < ns; ++j)
    if (weight[j] > 0) fn[j] = f[j].dot(nodal_normal[j]) / weight[j];
  return fn;
}

int update_multipliers(const MortarCoupling& mc, double c_n, const std::vector<double>& f_n,
                       std::vector<double>& lambda, std::vector<char>& active) {
  int changes = 0;
  active.resize(lambda.size(), 0);
  for (size_t j = 0; j < lambda.size(); ++j) {
    const double trial = (lambda[j] - f_n[j]) - c_n * mc.gap[j];
    const bool now = mc.projected[j] && trial > 0;
    changes += now != bool(active[j]);
    active[j] = now;
    lambda[j] = f_n[j] + (now ? trial : 0.0);
  }
  return changes;
}

}  // namespace asperity::contact
