#pragma once
// fluid_solver as a coupling participant (app::CoupledField). It receives the wetted boundaries of
// the solids and poro layers (their interface meshes, displacements and velocities; a layer's
// seepage and permeability too), cuts its grid with them, imposes eq:w_fsi or eq:w_fpi by Nitsche
// and returns the consistent nodal forces (a layer's on its skeleton and on its fluid phase). It
// owns no coupling mesh: the field is built once the peers' meshes are known (connect).
#include <map>
#include <memory>

#include "app/coupled_field.hpp"
#include "base/log.hpp"
#include "fluid_solver/contact_closure.hpp"
#include "fluid_solver/fluid_field.hpp"
#include "fluid_solver/monitors.hpp"

namespace asperity::fluid {

class FluidAdapter {
 public:
  static constexpr const char* program = "fluid_solver";
  static constexpr const char* kind = "fluid";
  using Checkpoint = FluidField::Checkpoint;

  explicit FluidAdapter(const app::ParticipantContext& ctx);

  std::vector<app::BodyBinding>& bindings() { return bindings_; }
  double max_step() const { return step_; }
  void define_meshes(app::Participant&) {}
  void start(double t0, const std::optional<StateFile>& restart);
  void connect(app::Participant& p);

  void read(const app::BodyBinding& b, std::span<const double> values);
  std::vector<double> write(const app::BodyBinding& b) const;
  Checkpoint checkpoint() const { return field_->checkpoint(); }
  void restore(const Checkpoint& c) { field_->restore(c); }
  NewtonReport solve_step(double t);
  void accept_step() { field_->accept_step(); }
  double time() const { return field_->time(); }
  // Solved, but the interface moved more than a cell: the coupling must not end a window on it.
  app::StepVerdict verdict() const { return {field_->oversized_motion(), false}; }
  void save_state(StateFile& s) const { field_->save_state(s); }
  long n_free_dofs() const { return field_->n_free_dofs(); }

  std::vector<std::string> monitor_names() const { return fluid::monitor_names(monitors_); }
  std::vector<double> monitor_values() const;
  const Mesh<2>* output_mesh() const { return &field_->mesh(); }
  std::vector<OutputField> output_fields() const { return field_->output_fields(); }
  void on_iteration(int window, int iteration);
  void on_window() {}
  void report(nlohmann::json& extra) const;

 private:
  // A driven body: reference vertices in boundary order from the solid's interface mesh, and the
  // displacement and velocity last read for them.
  struct Driven {
    std::vector<int> loop;
    std::vector<Vec2> reference, displacement, velocity;
    std::vector<Vec2> seepage;          // a poro layer's (fpi)
    std::vector<double> permeability;
  };
  // A closed end of a contact boundary goes kEndOverlap (of the smallest fluid cell) into the
  // master: the wet patch's errors scale with it (contact stress 2.8e-7, 3.0e-8, 4.7e-9 for 1e-5,
  // 1e-6, 1e-7; docs/wet-contact.md). The closing gap itself is the case's (cfg::contact_gap).
  static constexpr double kEndOverlap = 1e-6;
  void find_contact_closures(const app::Participant& p);
  std::vector<ContactClosure> closures_;
  void drive(int body);
  // Vertices of two wetted bodies at the same reference point are one glued material point (a
  // solid tied to a layer on matching nodes; bodies in contact only are not): the fluid moves both with the mean of the two
  // bodies' iterates, so that no sliver of fluid opens between them while the tie converges,
  // and moves b's copy 1e-3 cell sizes into a (into_a): the bodies then overlap along their
  // glued edges instead of sharing them exactly, which the polygon Booleans cannot resolve.
  struct SharedVertex {
    int body_a, k_a, body_b, k_b;
    Vec2 into_a;
  };
  void find_shared_vertices();
  std::vector<SharedVertex> shared_;

  const app::ParticipantContext& ctx_;
  Logger log_;
  std::vector<app::BodyBinding> bindings_;
  FluidSetup setup_;  // until connect builds the field from it
  std::map<std::string, int> body_of_;
  std::map<int, Driven> driven_;
  std::unique_ptr<FluidField> field_;
  std::vector<FluidMonitor> monitors_;
  double step_, t0_ = 0;
  std::optional<StateFile> restart_;
  int rebuilds_ = 0, topology_changes_ = 0;
};

int fluid_main(int argc, char** argv);

}  // namespace asperity::fluid
