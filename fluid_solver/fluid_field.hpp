#pragma once
// The CutFEM fluid field: a structured background grid, cut each step by the embedded bodies
// (cut_geometry), Q1-Q1 velocity-pressure on the active cells only, assembled from the point
// kernels (kernels.hpp) with exact AD tangents, solved by Newton with MUMPS. Elements entirely
// outside the fluid carry no unknowns and are not integrated; re-cuts are skipped when no body
// moved. Forces on each embedded body are the variationally consistent Nitsche tractions.
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "base/log.hpp"
#include "fem/assembler.hpp"
#include "fem/dof_map.hpp"
#include "fem/linear_solver.hpp"
#include "fem/mesh.hpp"
#include "fem/newton.hpp"
#include "fem/state_file.hpp"
#include "fem/xdmf_writer.hpp"
#include "fluid_solver/cut_geometry.hpp"
#include "fluid_solver/cut_topology.hpp"
#include "fluid_solver/fluid_setup.hpp"
#include "fluid_solver/kernels.hpp"
#include "fluid_solver/step_retention.hpp"

namespace asperity::fluid {

class FluidField final : public NonlinearProblem {
 public:
  explicit FluidField(FluidSetup setup);
  ~FluidField() override;

  void initialize(double t0);
  // Initial velocity (after initialize): nodal values of u0 at t0 on every node, then the
  // boundary data; the pressure starts at zero.
  void set_initial_velocity(const VectorField& u0);
  NewtonReport solve_step(double t_new);
  // What solve_step does before its Newton solve (the cut at the bodies' positions, exposed
  // nodes, Dirichlet values): for a Newton over this field and others together (verification/).
  void prepare_step(double t_new);
  void accept_step();
  double time() const { return t_; }

  const FluidSetup& setup() const { return setup_; }
  const cut::CutMesh& cut_mesh() const { return cut_; }
  int n_free_dofs() const { return topo_.built() ? topo_.dofs().n_free() : 0; }
  const Mesh<2>& mesh() const { return mesh_; }

  Vec2 velocity(const Vec2& x) const;  // at any point of an active cell
  double pressure(const Vec2& x) const;
  // Force of the fluid on body b (per unit depth), variationally consistent.
  // Drives body b by a coupled solid: its boundary vertices (closed loop, in order) and their
  // velocities at the new time. The next solve_step cuts with them.
  // moving: the outline before a contact closure moved it (empty: the vertices themselves)
  void drive_body(int b, std::vector<Vec2> vertices, std::vector<Vec2> velocities, std::vector<Vec2> moving = {});
  Vec2 body_force(int b) const;
  // The same traction as consistent nodal forces on the body's boundary vertices (linear hat
  // functions along each boundary segment): what a coupled solid receives. Sums to body_force.
  // A poro layer's: on its skeleton (the whole mixture), and on its fluid phase (eq:w_fpi).
  std::vector<Vec2> body_nodal_forces(int b) const { return nodal_forces(b, false); }
  std::vector<Vec2> body_nodal_fluid_forces(int b) const { return nodal_forces(b, true); }
  // A poro layer's boundary (an fpi body): per vertex its seepage phi (v - v_s) and material
  // permeability at the new time (the velocities of drive_body are the skeleton's).
  void drive_porous(int b, std::vector<Vec2> seepage, std::vector<double> permeability);
  FlowErrors errors() const;  // against setup.exact
  std::vector<OutputField> output_fields() const;
  double geometry_s() const { return geometry_s_; }
  int exposed_nodes() const { return exposed_nodes_; }
  int topology_rebuilds() const { return topo_.rebuilds(); }
  // Coupled runs: what a window's solves had active stays active once it flipped (step_retention.hpp).
  void retain_cells_within_step(bool on) { retention_.enable(on); }
  // Coupled runs: a step whose bodies move more than one cell (up to `cells`) is still solved, and
  // oversized_motion() says so, for the coupling not to end a window on it (a quasi-Newton iterate
  // may overshoot where the converged motion does not). Default 1: refused.
  void set_motion_limit(double cells) { motion_limit_cells_ = cells; }
  const std::string& oversized_motion() const { return oversized_motion_; }
  // 2-norm condition number of the Jacobian at the current state (dense SVD; small grids).
  double condition_number();

  // Coupling: the accepted state, to go back to when an implicit window iterates again.
  struct Checkpoint {
    double t, dt_old;
    bool have_older;
    std::vector<double> x_old, x_older;
    std::vector<std::vector<Vec2>> accepted_vertices, accepted_moving_vertices;
    std::vector<char> active_node, active_cell;
  };
  Checkpoint checkpoint() const;
  void restore(const Checkpoint& c);
  // Restart files (fluid_restart.cpp): the accepted state. load_state (after initialize) takes it
  // on the grid it was written on, or interpolates it onto this one (bilinearly, from the old
  // cells whose nodes were all fluid); the driven bodies take their boundaries from the file.
  void save_state(StateFile& s) const;
  void load_state(const StateFile& s);

  // NonlinearProblem
  void assemble(bool with_jacobian) override;
  std::span<const double> residual() const override { return topo_.assembler().residual(); }
  Mat jacobian() const override { return topo_.assembler().matrix(); }
  void update(std::span<const double> delta, double alpha) override;
  double state_norm() const override;
  bool jacobian_reusable() const override { return jacobian_assembled_; }

  // Local residual (and tangent) of one active cell or face patch, for tangent tests.
  void cell_residual(int cell, std::vector<double>& R, std::vector<double>* K) const;
  void face_residual(int face, std::vector<double>& R, std::vector<double>* K) const;
  std::vector<double>& state() { return x_; }

 private:
  void update_geometry(double t);
  void extend_to_exposed_nodes();
  void set_dirichlet_values(double t);
  template <class T>
  void cell_terms(int c, const T* x, T* R) const;
  template <class T>
  void face_terms(int f, const T* x1, const T* x2, T* R) const;
  std::array<double, 12> gather(int c) const;      // the unknowns of c's host cell
  int host(int c) const { return topo_.host(c); }  // the cell whose polynomial c uses
  BoxShape shape(int c, const Vec2& p) const;      // Q1 shape of c's (host's) polynomial at p
  kernels::StepParameters step_parameters() const;
  Vec2 boundary_velocity(const cut::InterfacePiece& piece, const Vec2& x) const;
  kernels::PorousData porous_data(const cut::InterfacePiece& piece, const Vec2& x) const;
  std::vector<Vec2> nodal_forces(int b, bool fluid_phase) const;
  // Calls visit(piece, point, traction, fluid-phase traction; both times the weight) at every
  // Nitsche point on body b: the quadrature of body_force and the nodal forces.
  using TractionVisitor =
      std::function<void(const cut::InterfacePiece&, const Vec2&, const Vec2&, const Vec2&)>;
  void visit_traction_points(int b, const TractionVisitor& visit) const;

  FluidSetup setup_;
  cut::CutMesh cut_;
  Mesh<2> mesh_;  // the background grid as a mesh (output)
  StepRetention retention_;
  CutTopology topo_;
  LinearSolver solver_;
  Logger log_;
  double t_ = 0, t_new_ = 0, dt_ = 1, geometry_s_ = 0;
  std::vector<double> x_, x_old_, x_older_;  // 3 per background node; x_older_ for BDF2
  bool have_older_ = false;
  double dt_old_ = 1;
  std::vector<char> accepted_active_node_, accepted_active_cell_;  // of the accepted state
  std::vector<std::vector<Vec2>> cut_body_vertices_;               // body vertices of the current cut
  int exposed_nodes_ = 0;                                          // nodes that joined the fluid so far
  double motion_limit_cells_ = 1;                                  // see set_motion_limit
  std::string oversized_motion_;                                   // of the last solve_step
  bool jacobian_assembled_ = false;  // the assembler's matrix holds a tangent of its unknowns
  // The last converged solve of a step (from iterate_from_ to iterate_to_): the next solve of
  // the same step (a coupling iteration) starts from it.
  std::vector<double> x_iterate_;
  std::vector<char> iterate_active_node_;
  double iterate_from_ = -1, iterate_to_ = -1;
};

}  // namespace asperity::fluid
