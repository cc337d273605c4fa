#pragma once
// The poroelastic field: finite-deformation poroelasticity (paper eq:poroc_eq - eq:mixturem_eq,
// weak form eq:w_poro) with skeleton displacement d, fluid velocity v and pore pressure p, all Q1,
// stabilised for equal order (docs/poro.md). One-step-theta on every time derivative:
//   rate(y1, y0) + theta G(y1, t1) + (1 - theta) G(y0, t0) = 0
// on rows with a time derivative; rows without one (momentum without inertia) take theta = 1.
//   d1 - d0 = dt (theta vs1 + (1 - theta) vs0)   (skeleton velocity vs).
// Newton works on scaled unknowns and equations (stress, length and Darcy-velocity scales of the
// layer) so that one tolerance means the same for every field.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fem/assembler.hpp"
#include "fem/conditions.hpp"
#include "fem/dof_map.hpp"
#include "fem/interface_mesh.hpp"
#include "fem/linear_solver.hpp"
#include "fem/mesh.hpp"
#include "fem/newton.hpp"
#include "fem/state_file.hpp"
#include "fem/xdmf_writer.hpp"
#include "poro_solver/kernels.hpp"

namespace asperity::poro {

using Vec2 = Eigen::Vector2d;

struct PressureCondition {
  std::string boundary;
  Expression value;  // fluid pressure p (the traction -p n on the fluid), of (x, y, t)
  TimeCurve curve;
};

// A straight cross-section in the reference configuration; the leak rate eq:leakrate through it
// counts flow towards the right of the direction from -> to as positive.
struct Section {
  std::string name;
  Vec2 from, to;
};

struct Manufactured {
  VectorExpression displacement, velocity;  // of (x, y)
  Expression pressure;
};

struct Stabilisation {
  double pspg = 0.5;       // delta of the Darcy-residual term, in (0, 2)
  double undrained = 1.0;  // factor of h^2 / (4 M_d) of the undrained-limit term
  double nitsche = 10.0;   // 1/gamma_P = nitsche * mu * phi0 * h / K0 on no-outflow facets
};

struct PoroSetup {
  std::string name = "layer";
  Mesh<2> mesh;
  PoroMaterial material;
  int quadrature = 2;
  std::vector<DirichletCondition> skeleton_dirichlet, fluid_dirichlet;
  std::vector<LoadCondition> loads;  // nominal tractions on the mixture
  std::vector<PressureCondition> pressures;
  std::vector<std::string> no_outflow;  // boundaries with the no-outflow terms always on
  // Robin weight beta of the pore-pressure condition per fpi boundary (robin_resistance): the
  // layer adds beta <dv, (w . n) n>, the fluid sends beta (u - v_s) . n n with its pressure.
  std::map<std::string, double> fluid_robin;
  std::vector<Section> sections;
  std::optional<Manufactured> manufactured;
  Stabilisation stabilisation;
  // Boundaries whose skeleton displacement comes from coupling (tied to a solid).
  std::vector<std::string> coupled_dirichlet;
  // Boundaries whose rows of nodes share one vertical displacement (a rigid frictionless plate).
  std::vector<std::string> rigid_plates;
  bool steady = false, inertia = false;
  double theta = 1;
  NewtonOptions newton;
  LinearSolverOptions linear;
};

struct PoroErrors {
  double d_l2 = 0, d_h1 = 0, v_l2 = 0, p_l2 = 0, p_h1 = 0;
};

class PoroField final : public NonlinearProblem {
 public:
  explicit PoroField(PoroSetup setup);
  ~PoroField() override;

  void initialize(double t0);
  void begin_step(double t_new);
  NewtonReport solve_step(double t_new);
  void accept_step();
  double time() const { return t_; }

  const Mesh<2>& mesh() const { return setup_.mesh; }
  const PoroSetup& setup() const { return setup_; }
  int n_free_dofs() const { return dofs_.n_free(); }

  Vec2 nodal_displacement(int n) const { return {x_[size_t(5 * n)], x_[size_t(5 * n + 1)]}; }
  Vec2 nodal_fluid_velocity(int n) const { return {x_[size_t(5 * n + 2)], x_[size_t(5 * n + 3)]}; }
  Vec2 nodal_skeleton_velocity(int n) const { return {vs_[size_t(2 * n)], vs_[size_t(2 * n + 1)]}; }
  double nodal_pressure(int n) const { return x_[size_t(5 * n + 4)]; }

  // Nodal values of quadrature-point quantities by lumped L2 projection.
  struct Projected {
    std::vector<double> porosity, permeability;  // per node; permeability = material K (m^2)
    std::vector<double> seepage;                 // 2 per node: phi (v - v_s)
  };
  Projected projected() const;
  // The same on a boundary, by the L2 projection along it (the boundary's consistent mass matrix)
  // of the values at the boundary facets' quadrature points, the points the layer's own outflow
  // term uses: the seepage a fluid receives then carries the layer's outflow exactly in the mean
  // over every node's patch, and to O(h^2) pointwise (the lumped projection of the volume points
  // above is one-sided at a boundary node, O(h)). Nodes in mesh.boundary_nodes(b) order.
  struct BoundaryValues {
    std::vector<double> seepage;       // 2 per node: phi (v - v_s)
    std::vector<double> permeability;  // 1 per node: material K
  };
  BoundaryValues boundary_values(const std::string& boundary) const;

  // Leak rate eq:leakrate through a section (per unit depth, m^2/s).
  double leak_rate(const std::string& section) const;
  // Total force of the mixture on its supports along a boundary.
  Vec2 reaction(const std::string& boundary) const;
  PoroErrors manufactured_errors() const;
  std::vector<OutputField> output_fields() const;

  // Coupling interface: nodes of boundary b in mesh.boundary_nodes(b) order.
  InterfaceMesh interface_mesh(const std::string& boundary) const { return asperity::interface_mesh(mesh(), boundary); }
  // Nodal forces (2 per node) on the skeleton or on the fluid phase, acting at t_new; several
  // sources (fluid traction, contact) add up.
  enum class Phase { skeleton, fluid };
  void set_interface_forces(const std::string& boundary, const std::string& source, Phase phase,
                            std::span<const double> forces);
  // Per-node weights in [0, 1]: 1 where the node is in contact (no-outflow terms applied).
  void set_contact_flags(const std::string& boundary, std::span<const double> flags);
  void set_interface_displacements(const std::string& boundary, std::span<const double> values);
  std::vector<double> interface_reactions(const std::string& boundary) const;

  struct Checkpoint {
    double t;
    std::vector<double> x, vs, G, Jphi;
  };
  Checkpoint checkpoint() const { return {t_, x_old_, vs_old_, G_old_, Jphi_old_}; }
  void restore(const Checkpoint& c);
  // Restart files (poro_restart.cpp): the accepted state and its mesh. load_state (after
  // initialize) takes a state of this mesh only.
  void save_state(StateFile& s) const;
  void load_state(const StateFile& s);

  // For drivers with their own Newton (the monolithic contact reference): the scaled free
  // unknowns physical dof (node, component 0-4: d, v, p) is made of, with d(physical)/d(scaled);
  // and the scaled residual rows a nodal load on that dof enters, with d(row)/d(load).
  std::vector<std::pair<int, double>> free_terms(int node, int component) const;
  std::vector<std::pair<int, double>> load_rows(int node, int component) const;
  // The boundary's compliance at the current state: d(skeleton displacement)/d(nodal skeleton
  // force), (2n)^2 values row-major over its nodal vectors (boundary-node order), the pore fluid
  // answering as the step lets it (for the contact broker's interface Newton).
  std::vector<double> interface_compliance(const std::string& boundary);

  // NonlinearProblem (scaled unknowns and equations).
  void assemble(bool with_jacobian) override;
  std::span<const double> residual() const override { return assembler_->residual(); }
  Mat jacobian() const override { return assembler_->matrix(); }
  void update(std::span<const double> delta, double alpha) override;
  double state_norm() const override;

  // Unscaled local residual of a cell at the current state (for tangent tests); K may be null.
  void cell_residual(int cell, std::vector<double>& R, std::vector<double>* K) const;
  double last_assemble_s() const { return assemble_s_; }

 private:
  struct CellGeometry;
  struct FacetRef;
  struct SectionPoint;
  void precompute();
  void setup_constraints();
  void set_dirichlet_values(double t);
  void update_skeleton_velocity();
  kernels::CellOld cell_old(int c) const;
  kernels::StepParameters step_parameters() const;
  double row_theta(int component) const;  // theta of the equation rows of a component
  // Rate and G parts of one cell; rate may be null. T = double or Dual<20>.
  template <class T>
  void cell_parts(int c, const T* x, double t, T* rate, T* G) const;
  std::vector<double> G_global(double t) const;  // G at the current state (physical dofs)
  void add_external(double t, double weight, std::vector<double>& f) const;
  std::vector<double> gather_x(int c) const;

  PoroSetup setup_;
  DofMap dofs_;
  std::unique_ptr<Assembler> assembler_;
  LinearSolver solver_;
  Logger log_;
  std::vector<CellGeometry> cells_;
  std::vector<std::vector<SectionPoint>> sections_;
  std::vector<double> row_scale_of_kind_, col_scale_of_kind_;  // kinds: 0 d, 1 v, 2 p
  std::vector<double> free_col_scale_, free_row_scale_;

  struct ConstraintRef {
    int condition, node, id, component;  // component -1 = normal
    bool fluid;
    Vec2 position;
  };
  std::vector<ConstraintRef> constraint_refs_;
  struct ExternalRef {
    std::string boundary;
    int value_index, id;
  };
  std::vector<ExternalRef> external_refs_;
  std::map<std::string, std::vector<double>> external_values_;
  // source -> (boundary, phase, forces)
  struct InterfaceForce {
    std::string boundary;
    Phase phase;
    std::vector<double> forces;
  };
  std::map<std::string, InterfaceForce> interface_forces_;
  std::map<std::pair<int, int>, int> facet_index_;  // (cell, face) -> index in its facet list

  double t_ = 0, t_new_ = 0, dt_ = 1, assemble_s_ = 0;
  std::vector<double> x_, vs_;                  // current (trial) state: 5 per node, 2 per node
  std::vector<double> x_old_, vs_old_, G_old_;  // accepted state
  std::vector<double> Jphi_old_;                // per cell and volume point
};

}  // namespace asperity::poro
