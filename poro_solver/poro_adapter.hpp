#pragma once
// poro_solver as a coupling participant (app::CoupledField): one poro layer of the case plays the
// participant named like it. It reads the skeleton displacement of a tied side, forces on the
// skeleton or on the fluid phase (fluid traction, contact: several sources add up) and the
// broker's contact flags; it writes positions, displacements, skeleton velocities, seepage,
// porosity, permeability, pore pressure, or the force it exerts on its neighbour.
#include "app/coupled_field.hpp"
#include "poro_solver/monitors.hpp"
#include "poro_solver/poro_field.hpp"

namespace asperity::poro {

class PoroAdapter {
 public:
  static constexpr const char* program = "poro_solver";
  static constexpr const char* kind = "layer";
  using Checkpoint = PoroField::Checkpoint;

  explicit PoroAdapter(const app::ParticipantContext& ctx);

  std::vector<app::BodyBinding>& bindings() { return bindings_; }
  double max_step() const { return step_; }
  void define_meshes(app::Participant& p);
  void start(double t0, const std::optional<StateFile>& restart);
  void connect(app::Participant& p);

  void read(const app::BodyBinding& b, std::span<const double> values);
  std::vector<double> write(const app::BodyBinding& b) const;
  Checkpoint checkpoint() const { return field_.checkpoint(); }
  void restore(const Checkpoint& c) { field_.restore(c); }
  NewtonReport solve_step(double t) { return field_.solve_step(t); }
  void accept_step() { field_.accept_step(); }
  double time() const { return field_.time(); }
  app::StepVerdict verdict() const { return {}; }
  void save_state(StateFile& s) const { field_.save_state(s); }
  long n_free_dofs() const { return field_.n_free_dofs(); }

  std::vector<std::string> monitor_names() const { return poro::monitor_names(monitors_); }
  std::vector<double> monitor_values() const;
  const Mesh<2>* output_mesh() const { return &field_.mesh(); }
  std::vector<OutputField> output_fields() const { return field_.output_fields(); }
  void on_iteration(int, int) {}
  void on_window() {}
  void report(nlohmann::json&) const {}

 private:
  const app::ParticipantContext& ctx_;
  std::vector<app::BodyBinding> bindings_;
  PoroField field_;
  std::vector<Monitor> monitors_;
  double step_;
};

int poro_main(int argc, char** argv);

}  // namespace asperity::poro
