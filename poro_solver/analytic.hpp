#pragma once
// Reference solutions for the poro layer: the small-strain (Biot) constants of the paper's
// mixture law, Terzaghi's and Mandel's consolidation series, and the 1D reduction of the
// squeezed leakage layer. Derivations in docs/poro.md.
#include "poro_solver/material.hpp"

namespace asperity::poro {

// Linearisation of the mixture law about the reference state (docs/poro.md):
//   a = kappa/(1 - phi0)^2, b = eta/phi0^2, Biot alpha = a/(a + b), Biot modulus M = a + b,
//   drained lambda = 4 c beta + [alpha == 2] 8 c~ + a b/(a + b), G = 2 c.
struct BiotConstants {
  double alpha = 0, M = 0, lambda = 0, G = 0;
  double mobility = 0;                                   // K0 / mu
  double constrained() const { return lambda + 2 * G; }  // drained M_d
  double bulk() const { return lambda + 2 * G / 3; }     // drained K (3D)
  double undrained_bulk() const { return bulk() + alpha * alpha * M; }
  double nu() const;  // drained Poisson ratio
  double nu_undrained() const;
  double skempton() const { return alpha * M / undrained_bulk(); }
};
BiotConstants biot_constants(const PoroMaterial& m);

// Terzaghi: column of height H, drained at z = 0 (z measured from the drained boundary), sudden
// total stress `load` at t = 0+.
struct Terzaghi {
  BiotConstants k;
  double load = 0, H = 0;
  double cv() const;  // consolidation coefficient (1D)
  double p0() const;  // undrained initial pressure
  double pressure(double z, double t) const;
  double settlement(double t) const;  // top displacement magnitude (u0 at t = 0+)
};

// Mandel: plane-strain specimen of half-width a under rigid frictionless plates that carry the
// force F per unit depth on the half-width (2F in total); pressure at distance x from the centre.
struct Mandel {
  BiotConstants k;
  double force = 0, a = 0;
  double c() const;   // consolidation coefficient
  double p0() const;  // undrained initial pressure, uniform
  double pressure(double x, double t) const;
};

// The squeezed leakage layer in the 1D reduction: uniform confined compression F = diag(1, lambda)
// under the total vertical stress sigma (compression positive) at pore pressure p, and the
// stationary Darcy flux along a layer of height H0 and length L between p_in and p_out.
double confined_stretch(const PoroMaterial& m, double sigma, double p);
double layer_leak_rate(const PoroMaterial& m, double sigma, double p_in, double p_out, double H0, double L);

}  // namespace asperity::poro
