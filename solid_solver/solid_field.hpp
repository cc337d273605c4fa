#pragma once
// The solid field: total-Lagrangian nonlinear elastodynamics (paper eq:structure_eq) on a Q1 mesh,
// quasi-static, or in time with one-step-theta or BDF2. It owns its state, assembles its
// residual and Jacobian, and offers what coupling needs (interface meshes, nodal force input,
// positions and velocities out, checkpoints).
//
// Time discretisation (first-order form), one-step-theta on both equations:
//   d1 - d0 = dt [theta v1 + (1 - theta) v0]
//   R(d1)   = M (v1 - v0) / dt + theta g(d1, t1) + (1 - theta) g(d0, t0) = 0,
// or variable-step BDF2 on both (a0, a1, a2 of the step ratio; the first step backward Euler):
//   v1      = (a0 d1 + a1 d0 + a2 d_-1) / dt
//   R(d1)   = M (a0 v1 + a1 v0 + a2 v_-1) / dt + g(d1, t1) = 0,
// with g = internal - external force; static runs solve g(d1, t1) = 0. BDF2 damps the modes a
// step cannot resolve, which the trapezoidal rule keeps for ever (docs/solid.md).
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fem/assembler.hpp"
#include "fem/conditions.hpp"
#include "fem/dof_map.hpp"
#include "fem/expression.hpp"
#include "fem/interface_mesh.hpp"
#include "fem/linear_solver.hpp"
#include "fem/mesh.hpp"
#include "fem/newton.hpp"
#include "fem/state_file.hpp"
#include "fem/time_curve.hpp"
#include "fem/xdmf_writer.hpp"
#include "solid_solver/plane_model.hpp"

namespace asperity::solid {

using Vec2 = Eigen::Vector2d;
using asperity::DirichletCondition;
using asperity::LoadCondition;
using asperity::VectorExpression;

struct SolidSetup {
  std::string name = "solid";
  Mesh<2> mesh;
  std::shared_ptr<const Material> material;
  double density = 0;
  bool plane_stress = false;
  bool fbar = false;
  int quadrature = 2;
  std::vector<DirichletCondition> dirichlet;
  std::vector<LoadCondition> loads;
  std::optional<VectorExpression> body_force;  // force per reference volume, (x, y, t)
  TimeCurve body_force_curve;
  std::optional<VectorExpression> manufactured;             // exact displacement, (x, y)
  VectorExpression initial_displacement, initial_velocity;  // (x, y)
  // Boundaries whose displacement comes from coupling (all components, set_interface_displacements).
  std::vector<std::string> coupled_dirichlet;
  bool dynamic = false;
  double theta = 1;
  bool bdf2 = false;  // time_scheme: bdf2 instead of one-step-theta
  NewtonOptions newton;
  LinearSolverOptions linear;
};

struct ErrorNorms {
  double l2 = 0, h1 = 0;  // ||u_h - u||_L2 and |u_h - u|_H1
};

struct StepTimings {
  double assemble_s = 0, solve_s = 0;
};

class SolidField final : public NonlinearProblem {
 public:
  explicit SolidField(SolidSetup setup);

  // Time stepping: solve_step starts from the accepted state; accept_step makes it the new one.
  void initialize(double t0);
  NewtonReport solve_step(double t_new);
  // The set-up of solve_step without the solve, for drivers with their own Newton (the contact
  // monolithic reference).
  void begin_step(double t_new);
  // Free unknown of a node's component, or -1 if it is prescribed.
  int free_dof(int node, int component) const { return dofs_.free_index(2 * node + component); }
  void accept_step();
  double time() const { return t_; }

  const Mesh<2>& mesh() const { return setup_.mesh; }
  const SolidSetup& setup() const { return setup_; }
  int n_free_dofs() const { return dofs_.n_free(); }
  std::span<const double> displacement() const { return u_; }
  std::span<const double> velocity() const { return v_; }
  Vec2 nodal_displacement(int node) const { return {u_[size_t(2 * node)], u_[size_t(2 * node + 1)]}; }
  Vec2 nodal_velocity(int node) const { return {v_[size_t(2 * node)], v_[size_t(2 * node + 1)]}; }

  double kinetic_energy() const;
  Vec2 momentum() const;  // the body's linear momentum, integral of rho v (per unit depth)
  double strain_energy() const;
  // Sum of (internal - external) nodal forces over a boundary: the reaction at supports.
  Vec2 reaction(const std::string& boundary) const;
  ErrorNorms manufactured_errors() const;  // requires setup.manufactured
  std::vector<OutputField> output_fields() const;

  // Coupling interface.
  InterfaceMesh interface_mesh(const std::string& boundary) const { return asperity::interface_mesh(mesh(), boundary); }
  // Nodal forces (2 per interface node, in the order of interface_mesh().nodes) acting at t_new.
  void set_interface_forces(const std::string& boundary, std::span<const double> forces);
  // A Robin spring on a boundary that reads forces: stiffness per reference area (lumped on its
  // nodes) towards the last converged solve (a coupling iterate). It vanishes once the iterates
  // agree, and makes a floating body's Dirichlet-Neumann tie well posed (docs/coupling.md).
  void set_interface_spring(const std::string& boundary, double stiffness_per_area);
  // The springs' anchor given from outside (2 per node, interface_mesh order): the coupling's
  // accelerated value of this body's own interface displacement, so that the body's response is
  // a function of the coupling data alone (what quasi-Newton methods assume).
  void set_interface_spring_anchor(const std::string& boundary, std::span<const double> displacement);
  std::vector<double> interface_positions(const std::string& boundary) const;
  std::vector<double> interface_velocities(const std::string& boundary) const;
  std::vector<double> interface_displacements(const std::string& boundary) const;
  // Displacements prescribed on a coupled_dirichlet boundary (2 per node), used from the next
  // solve_step on.
  void set_interface_displacements(const std::string& boundary, std::span<const double> values);
  // Forces the supports of a coupled_dirichlet boundary exert on the body, per node, at the
  // current state: what the body pushes onto its neighbour, negated.
  std::vector<double> interface_reactions(const std::string& boundary) const;
  // The boundary's compliance at the last tangent: d(displacement)/d(nodal force), (2n)^2 values
  // row-major over the boundary's nodal vectors (mesh.boundary_nodes order); zero rows and
  // columns at prescribed components. One multi-right-hand-side solve on the tangent's factors.
  std::vector<double> interface_compliance(const std::string& boundary);
  // For drivers with their own Newton (the monolithic contact reference): the free unknowns
  // physical dof (node, component) is made of, with their coefficients (a direction-constrained
  // node mixes its two components); and the residual rows a nodal load on that dof enters, with
  // d(row)/d(load) (residual = internal - theta * load). As PoroField's.
  std::vector<std::pair<int, double>> free_terms(int node, int component) const;
  std::vector<std::pair<int, double>> load_rows(int node, int component) const;

  // BDF2 is not zero-stable when every step grows by more than 1 + sqrt(2) (bdf_coefficients).
  static constexpr double kMaxBdfStepGrowth = 2.4142;
  struct Checkpoint {
    double t;
    std::vector<double> u, v, g;
    // BDF2's state one step back (empty: none, the next step is backward Euler)
    double t_before = 0;
    std::vector<double> u_before, v_before;
  };
  Checkpoint checkpoint() const { return {t_, u_old_, v_old_, g_old_, t_before_, u_before_, v_before_}; }
  void restore(const Checkpoint& c);
  // Restart files: the accepted state (as checkpoint()), its mesh and interface forces.
  void save_state(StateFile& s) const;
  // After initialize; a state of another mesh of the body is moved onto this one
  // (solid_restart.cpp).
  void load_state(const StateFile& s);

  // NonlinearProblem, at the trial state of the current step.
  void assemble(bool with_jacobian) override;
  std::span<const double> residual() const override { return assembler_->residual(); }
  Mat jacobian() const override { return assembler_->matrix(); }
  void update(std::span<const double> delta, double alpha) override;
  double state_norm() const override;
  bool jacobian_reusable() const override { return jacobian_assembled_; }

  StepTimings last_timings() const { return timings_; }

 private:
  void setup_constraints();
  void set_dirichlet_values(double t);
  void update_velocity();  // v1 from d1 (dynamic)
  // g = internal - external force at the current u and time t, physical dofs.
  std::vector<double> net_force(double t) const;
  Vec2 body_force_at(int cell, int q, const Vec2& X, double t) const;
  // Internal minus volume force of one cell at the current state (and its tangent); returns the
  // cell's strain energy. Throws InvertedElementError naming the cell.
  double cell_internal_force(int cell, double t, bool with_tangent, Eigen::Matrix<double, 8, 1>& R,
                             Eigen::Matrix<double, 8, 8, Eigen::RowMajor>& K) const;
  void add_external_loads(double t, double weight, std::vector<double>& f) const;
  void precompute_geometry();
  // The tangent predictor of a step whose prescribed displacements change (docs/solid.md).
  void predict();
  void move_state_from(const StateFile& s);  // load_state onto another mesh

  SolidSetup setup_;
  std::unique_ptr<PlaneModel> model_;
  DofMap dofs_;
  std::unique_ptr<Assembler> assembler_;
  LinearSolver solver_;
  Logger log_;

  struct ConstraintRef {
    int condition, node, id, component;  // component -1 = normal
    Vec2 position;
  };
  std::vector<ConstraintRef> constraint_refs_;
  struct ExternalRef {
    std::string boundary;
    int value_index, id;  // into external_values_[boundary], constraint id
  };
  std::vector<ExternalRef> external_refs_;
  std::map<std::string, std::vector<double>> external_values_;

  // Reference geometry per cell and quadrature point (computed once).
  int nq_ = 0;
  std::vector<Eigen::Matrix<double, 2, 4>> dN_;  // [cell * nq + q]
  std::vector<double> JxW_;
  std::vector<Eigen::Matrix<double, 4, 1>> N_;    // [q]
  std::vector<Eigen::Matrix<double, 2, 4>> dN0_;  // [cell], centre (F-bar)
  std::vector<Vec2> manufactured_force_;          // [cell * nq + q]
  std::map<std::string, std::vector<double>> interface_forces_;
  std::map<std::string, std::vector<std::pair<int, double>>> interface_springs_;  // node, stiffness
  std::vector<double> spring_anchor_;  // the displacement the springs pull towards (this solve)
  std::map<std::string, std::vector<double>> given_anchor_;  // per boundary, from the coupling

  double t_ = 0, t_new_ = 0, dt_ = 0;
  std::vector<double> u_, v_;                  // current state (the trial state during a step)
  std::vector<double> u_old_, v_old_, g_old_;  // accepted state at t_ (g = net force)
  double t_before_ = 0;                        // BDF2: the accepted state before that
  std::vector<double> u_before_, v_before_;
  struct BdfCoefficients {
    double a0, a1, a2;
  };
  BdfCoefficients bdf_coefficients() const;
  bool jacobian_assembled_ = false;  // the matrix holds a tangent (the pattern is fixed)
  // The last converged solve of a step from iterate_from_ to iterate_to_: the next solve of the
  // same step (a coupling iteration) starts from it.
  std::vector<double> u_iterate_;
  // During the predictor's assembly: the increment of the prescribed displacements, whose
  // linearised response K * lift joins the residual.
  std::vector<double> lift_;
  double iterate_from_ = -1, iterate_to_ = -1;
  StepTimings timings_;
  StepTimings predictor_s_;  // the predictor's assembly and solve in the current step
};

}  // namespace asperity::solid
