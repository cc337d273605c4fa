#pragma once
// What a fluid field is set up with: the background grid and its cut options, the flow and its
// stabilisation, the box sides' conditions, the embedded bodies, an exact solution for
// manufactured runs, and the time scheme and solver options.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fem/linear_solver.hpp"
#include "fem/newton.hpp"
#include "fluid_solver/cut_geometry.hpp"
#include "fluid_solver/kernels.hpp"

namespace asperity::fluid {

using Vec2 = Eigen::Vector2d;
using VectorField = std::function<Vec2(const Vec2& x, double t)>;

// A condition on one side of the box (left, right, bottom, top).
struct SideCondition {
  enum class Type { velocity, traction, do_nothing };
  std::string side;
  Type type = Type::velocity;
  VectorField value;  // velocity or traction
  // Velocity sides: which components are prescribed. normal: u.n only (a slip wall when zero;
  // the tangential traction is free); tangential: u.t only (the normal traction is free).
  enum class Components { all, normal, tangential };
  Components components = Components::all;
};

// A rigid embedded body: reference boundary polygon moved by a translation and a rotation about
// its reference centre; its velocity is the rigid velocity (Nitsche data).
struct EmbeddedBody {
  std::string name;
  std::vector<Vec2> vertices;  // reference configuration
  Vec2 centre = Vec2::Zero();
  std::function<Vec2(double)> offset = [](double) { return Vec2(0, 0); };
  std::function<double(double)> angle = [](double) { return 0.0; };
  // Boundary velocity at a boundary point; empty: the rigid velocity from offset and angle.
  VectorField velocity;
  // A driven body (a coupled solid's boundary): vertex positions and velocities set from
  // outside each step; they replace the motion above. Velocities interpolate along segments.
  bool driven = false;
  std::vector<Vec2> driven_velocities, accepted_vertices;
  // The driven outline before a contact closure moved it (fluid_solver/contact_closure.hpp), now
  // and accepted: what the body itself moved. The closure moves vertices only into the master,
  // where there is no fluid, so its shift does not count toward the one-cell motion limit.
  std::vector<Vec2> moving_vertices, accepted_moving_vertices;
  // A driven poro layer (an fpi interface): the fluid imposes eq:w_fpi, with driven_velocities
  // the skeleton's velocity and, per vertex, the seepage phi (v - v_s) and the material
  // permeability K (Beavers-Joseph: kappa = sqrt(K) / (alpha_bj mu), eq: bjcoeff in 2D).
  struct Porous {
    double alpha_bj = 1;
    bool saffman = false;  // drop the seepage from the tangential condition (Saffman 1971)
    double nitsche_tangential = 10;  // 1/gamma_t
    double robin = 0;                // the layer's Robin weight beta (robin_resistance)
    std::vector<Vec2> seepage;
    std::vector<double> permeability;
  };
  std::optional<Porous> porous;
  // The body reaches beyond the fluid's box (the box ends at it): only its part inside is wetted.
  bool beyond_box = false;
  std::vector<Vec2> vertices_at(double t) const;
  Vec2 velocity_at(const Vec2& x, double t) const;
};

// An exact solution for manufactured-solution runs (forcing and boundary data follow from it).
struct ExactFlow {
  std::function<Vec2(const Vec2&)> u;
  std::function<Eigen::Matrix2d(const Vec2&)> grad_u;  // (i, j) = d u_i / d x_j
  std::function<double(const Vec2&)> p;
  std::function<Vec2(const Vec2&)> force;  // rho u.grad u - mu lap u + grad p
};

struct FluidSetup {
  std::string name = "fluid";
  cut::BackgroundGrid grid;
  cut::CutOptions cut;
  // A cut cell with less fluid than this (area fraction) is aggregated to the face neighbour
  // its fluid wets longest: all its terms use that neighbour's (extrapolated) polynomial, its
  // own outer nodes drop out. 0: off (ghost penalty alone).
  double aggregate_fraction = 0;
  kernels::Flow flow;
  kernels::Stabilisation stabilisation;
  std::vector<SideCondition> sides;
  std::vector<EmbeddedBody> bodies;
  std::shared_ptr<const ExactFlow> exact;  // manufactured: forcing, and errors against it
  bool steady = true;
  bool bdf2 = true;  // dynamic runs: BDF2 (backward Euler for the first step), else backward Euler
  NewtonOptions newton;
  LinearSolverOptions linear;
};

struct FlowErrors {
  double vel_l2 = 0, vel_h1 = 0, p_l2 = 0;
};

}  // namespace asperity::fluid
