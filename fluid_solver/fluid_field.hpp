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

#include "fem/assembler.hpp"
#include "fem/dof_map.hpp"
#include "fem/linear_solver.hpp"
#include "base/log.hpp"
#include "fem/mesh.hpp"
#include "fem/newton.hpp"
#include "fem/state_file.hpp"
#include "fem/xdmf_writer.hpp"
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

class FluidField final : public NonlinearProblem {
 public:
  explicit FluidField(FluidSetup setup);
  ~FluidField() override;

  void initialize(double t0);
  // Initial velocity (after initialize): nodal values of u0 at t0 on every node, then the
  // boundary data; the pressure starts at zero.
  void set_initial_velocity(const VectorField& u0);
  NewtonReport solve_step(double t_new);
  void accept_step();
  double time() const { return t_; }

  const FluidSetup& setup() const { return setup_; }
  const cut::CutMesh& cut_mesh() const { return cut_; }
  int n_free_dofs() const { return dofs_ ? dofs_->n_free() : 0; }
  const Mesh<2>& mesh() const { return mesh_; }

  Vec2 velocity(const Vec2& x) const;  // at any point of an active cell
  double pressure(const Vec2& x) const;
  // Force of the fluid on body b (per unit depth), variationally consistent.
  // Drives body b by a coupled solid: its boundary vertices (closed loop, in order) and their
  // velocities at the new time. The next solve_step cuts with them.
  void drive_body(int b, std::vector<Vec2> vertices, std::vector<Vec2> velocities);
  Vec2 body_force(int b) const;
  // The same traction as consistent nodal forces on the body's boundary vertices (linear hat
  // functions along each boundary segment): what a coupled solid receives. Sums to body_force.
  std::vector<Vec2> body_nodal_forces(int b) const;
  FlowErrors errors() const;  // against setup.exact
  std::vector<OutputField> output_fields() const;
  double geometry_s() const { return geometry_s_; }
  int exposed_nodes() const { return exposed_nodes_; }
  int topology_rebuilds() const { return topology_rebuilds_; }
  // Coupled runs: once the active cells or the ghost-penalty faces have changed twice between
  // solves of the current step, every cell active and every face penalised in some solve of it
  // stays so (a covered cell as a ghost-only cell) until the step is accepted: both sets then
  // only grow, and the coupling iterations see no operator flipping back and forth (docs/fsi.md).
  void retain_cells_within_step(bool on) { retain_in_window_ = on; }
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
    std::vector<std::vector<Vec2>> accepted_vertices;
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
  std::span<const double> residual() const override { return assembler_->residual(); }
  Mat jacobian() const override { return assembler_->matrix(); }
  void update(std::span<const double> delta, double alpha) override;
  double state_norm() const override;
  bool jacobian_reusable() const override { return jacobian_assembled_; }

  // Local residual (and tangent) of one active cell or face patch, for tangent tests.
  void cell_residual(int cell, std::vector<double>& R, std::vector<double>* K) const;
  void face_residual(int face, std::vector<double>& R, std::vector<double>* K) const;
  std::vector<double>& state() { return x_; }

 private:
  std::string check_body_motion(double t_new) const;  // what moved more than a cell, or ""
  void update_geometry(double t);
  void rebuild_topology();
  void extend_to_exposed_nodes();
  void set_ghost_faces();
  void forget_window();  // the retention memory of the current step
  void set_dirichlet_values(double t);
  template <class T>
  void cell_terms(int c, const T* x, T* R) const;
  template <class T>
  void face_terms(int f, const T* x1, const T* x2, T* R) const;
  std::array<double, 12> gather(int c) const;  // the unknowns of c's host cell
  int host(int c) const { return host_.empty() ? c : host_[size_t(c)]; }
  std::vector<int> host_cells() const;  // per cell: the cell whose polynomial it uses
  BoxShape shape(int c, const Vec2& p) const;  // Q1 shape of c's (host's) polynomial at p
  kernels::StepParameters step_parameters() const;
  Vec2 boundary_velocity(const cut::InterfacePiece& piece, const Vec2& x) const;
  // Calls visit(piece, point, traction times weight) at every Nitsche point on body b: the
  // quadrature of body_force and body_nodal_forces.
  using TractionVisitor = std::function<void(const cut::InterfacePiece&, const Vec2&, const Vec2&)>;
  void visit_traction_points(int b, const TractionVisitor& visit) const;

  FluidSetup setup_;
  cut::CutMesh cut_;
  Mesh<2> mesh_;  // the background grid as a mesh (output)
  std::unique_ptr<DofMap> dofs_;
  std::unique_ptr<Assembler> assembler_;
  LinearSolver solver_;
  Logger log_;
  std::vector<int> patch_of_cell_, patch_of_face_;  // assembler patch index, -1 if inactive
  std::vector<double> ghost_weight_;                 // per grid face: weight of its ghost penalty
  struct ConstraintRef {
    int side, node, component, id;
  };
  std::vector<ConstraintRef> constraints_;
  int pressure_pin_ = -1;  // constraint id of a pinned pressure (no outflow anywhere), or -1
  double t_ = 0, t_new_ = 0, dt_ = 1, geometry_s_ = 0;
  std::vector<double> x_, x_old_, x_older_;  // 3 per background node; x_older_ for BDF2
  bool have_older_ = false;
  double dt_old_ = 1;
  std::vector<char> active_node_, active_cell_;  // of the current topology
  std::vector<int> host_;                        // of the current topology, see host_cells()
  std::vector<char> accepted_active_node_, accepted_active_cell_;  // of the accepted state
  std::vector<std::vector<Vec2>> cut_body_vertices_;  // body vertices of the current cut
  int exposed_nodes_ = 0;                        // nodes that joined the fluid so far
  int topology_rebuilds_ = 0;                    // dof map and pattern rebuilt (active set changed)
  bool retain_in_window_ = false;                // see retain_cells_within_step
  double motion_limit_cells_ = 1;                // see set_motion_limit
  std::string oversized_motion_;                 // of the last solve_step
  std::vector<char> window_cells_;               // cells active in some iteration of this step
  std::vector<double> window_ghost_;             // per face: its largest ghost weight in a solve of it
  std::vector<int> window_host_;                 // per cell: its host in a solve of it, or -1
  bool retaining_ = false;                       // retention engaged in this step
  int step_changes_ = 0;                         // active-set or ghost-face changes between solves
  bool solved_in_step_ = false;
  double step_target_ = 0;  // the end time the solves of the current step aimed at
  bool jacobian_assembled_ = false;  // the assembler's matrix holds a tangent of its unknowns
  // The last converged solve of a step (from iterate_from_ to iterate_to_): the next solve of
  // the same step (a coupling iteration) starts from it.
  std::vector<double> x_iterate_;
  std::vector<char> iterate_active_node_;
  double iterate_from_ = -1, iterate_to_ = -1;
};

}  // namespace asperity::fluid
