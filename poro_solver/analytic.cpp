#include "poro_solver/analytic.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace asperity::poro {
namespace {
constexpr double kPi = 3.14159265358979323846;

double poisson(double K, double G) { return (3 * K - 2 * G) / (2 * (3 * K + G)); }

// Roots of tan(x) = A x, A > 1, the first n of them (one per branch of tan).
std::vector<double> mandel_roots(double A, int n) {
  std::vector<double> r;
  for (int k = 0; k < n; ++k) {
    double lo = k * kPi + 1e-12, hi = k * kPi + 0.5 * kPi - 1e-12;
    auto f = [&](double x) { return std::sin(x) - A * x * std::cos(x); };  // tan x - A x, times cos
    double flo = f(lo);
    for (int it = 0; it < 200; ++it) {
      double mid = 0.5 * (lo + hi), fm = f(mid);
      if ((fm < 0) == (flo < 0)) lo = mid, flo = fm;
      else hi = mid;
    }
    r.push_back(0.5 * (lo + hi));
  }
  return r;
}
}  // namespace

double BiotConstants::nu() const { return poisson(bulk(), G); }
double BiotConstants::nu_undrained() const { return poisson(undrained_bulk(), G); }

BiotConstants biot_constants(const PoroMaterial& m) {
  const double a = m.kappa / ((1 - m.phi0) * (1 - m.phi0)), b = m.eta / (m.phi0 * m.phi0);
  BiotConstants k;
  k.alpha = a / (a + b);
  k.M = a + b;
  k.G = 2 * m.c();
  k.lambda = 4 * m.c() * m.beta() + (m.alpha == 2 ? 8 * m.c_tilde : 0.0) + a * b / (a + b);
  k.mobility = m.K0 / m.viscosity;
  return k;
}

double Terzaghi::cv() const { return k.mobility / (1 / k.M + k.alpha * k.alpha / k.constrained()); }
double Terzaghi::p0() const { return k.alpha * k.M * load / (k.constrained() + k.alpha * k.alpha * k.M); }

double Terzaghi::pressure(double z, double t) const {
  if (t <= 0) return p0();
  double s = 0;
  for (int m = 0; m < 2000; ++m) {
    double l = (2 * m + 1) * kPi / (2 * H);
    double e = std::exp(-l * l * cv() * t);
    if (e < 1e-18) break;
    s += 4 / ((2 * m + 1) * kPi) * std::sin(l * z) * e;
  }
  return p0() * s;
}

double Terzaghi::settlement(double t) const {
  const double Md = k.constrained();
  const double u0 = load * H / (Md + k.alpha * k.alpha * k.M), uinf = load * H / Md;
  double s = 0;
  for (int m = 0; m < 20000; ++m) {
    double l = (2 * m + 1) * kPi / (2 * H);
    double w = 8 / ((2 * m + 1) * (2 * m + 1) * kPi * kPi);
    s += w * std::exp(-l * l * cv() * std::max(t, 0.0));
    if (w < 1e-14) break;
  }
  return uinf - (uinf - u0) * s;
}

double Mandel::c() const {
  const double nu = k.nu(), nuu = k.nu_undrained(), B = k.skempton();
  return 2 * k.mobility * k.G * B * B * (1 - nu) * (1 + nuu) * (1 + nuu) / (9 * (1 - nuu) * (nuu - nu));
}

double Mandel::p0() const { return force * k.skempton() * (1 + k.nu_undrained()) / (3 * a); }

double Mandel::pressure(double x, double t) const {
  const double nu = k.nu(), nuu = k.nu_undrained();
  if (!(nuu > nu)) throw std::invalid_argument("Mandel: needs nu_u > nu (compressible pore fluid limit)");
  const double A = (1 - nu) / (nuu - nu);
  double s = 0;
  for (double an : mandel_roots(A, 400)) {
    double e = std::exp(-an * an * c() * std::max(t, 0.0) / (a * a));
    if (t > 0 && e < 1e-18) break;
    s += std::sin(an) / (an - std::sin(an) * std::cos(an)) * (std::cos(an * x / a) - std::cos(an)) * e;
  }
  return 2 * p0() * s;
}

double confined_stretch(const PoroMaterial& m, double sigma, double p) {
  // Cauchy sigma_yy = lambda S_yy(C = diag(1, lambda^2)) = -sigma; the stress increases with lambda.
  auto residual = [&](double lam) {
    PorosityState<double> st = solve_porosity(m, lam, p);
    M2<double> C{1.0, 0.0, 0.0, lam * lam}, Ci{1.0, 0.0, 0.0, 1 / (lam * lam)};
    M2<double> S = mixture_stress(m, C, Ci, lam, st.Jphi, p);
    return lam * S.d + sigma;
  };
  double lo = 0.05, hi = 1.5;
  for (int it = 0; it < 200; ++it) {
    double mid = 0.5 * (lo + hi), r;
    try {
      r = residual(mid);
    } catch (const PorosityFailure&) {
      lo = mid;  // pores closed: the stretch is larger
      continue;
    }
    if (r > 0) hi = mid;
    else lo = mid;
  }
  return 0.5 * (lo + hi);
}

double layer_leak_rate(const PoroMaterial& m, double sigma, double p_in, double p_out, double H0, double L) {
  // Q = H0 / (mu L) * integral of K(J phi(p)) dp from p_out to p_in (20-point Gauss-Legendre).
  static const double x[10] = {0.0765265211334973, 0.2277858511416451, 0.3737060887154195, 0.5108670019508271,
                               0.6360536807265150, 0.7463319064601508, 0.8391169718222188, 0.9122344282513259,
                               0.9639719272779138, 0.9931285991850949};
  static const double w[10] = {0.1527533871307258, 0.1491729864726037, 0.1420961093183820, 0.1316886384491766,
                               0.1181945319615184, 0.1019301198172404, 0.0832767415767048, 0.0626720483341091,
                               0.0406014298003869, 0.0176140071391521};
  const double mid = 0.5 * (p_in + p_out), half = 0.5 * (p_in - p_out);
  double integral = 0;
  for (int i = 0; i < 10; ++i)
    for (double sgn : {-1.0, 1.0}) {
      double p = mid + sgn * half * x[i];
      double lam = confined_stretch(m, sigma, p);
      double K = material_permeability(m, solve_porosity(m, lam, p).Jphi);
      integral += w[i] * half * K;
    }
  return H0 / (m.viscosity * L) * integral;
}

}  // namespace asperity::poro
