#pragma once
// What a field offers the participant driver (participant_driver.hpp). Each solver has one
// adapter that satisfies CoupledField: its physics and what it exchanges; everything else a
// participant does (restart files, monitors, XDMF output, reports, exit codes) the driver does
// alike for every field.
//
// The driver's order of calls:
//   A a(context);                 the case's body read, the field built, the bindings checked
//   a.define_meshes(p);           the interface meshes it owns (before Participant::initialize)
//   a.start(t0, restart_state);   initial state, or the restart state
//   p.initialize();
//   a.connect(p);                 what needs the peers' meshes (the fluid's cut bodies)
//   per solve: read(b, values) for every read binding, solve_step(t), verdict(), write(b) for the others
#include <concepts>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/case_file.hpp"
#include "coupling_lib/binding/body_binding.hpp"
#include "coupling_lib/core/participant.hpp"
#include "fem/mesh.hpp"
#include "fem/newton.hpp"
#include "fem/state_file.hpp"
#include "fem/xdmf_writer.hpp"

namespace asperity::app {

using coupling::BodyBinding;
using coupling::Participant;
using coupling::Quantity;

// Who the participant is: the case it plays in and its name there.
struct ParticipantContext {
  const cfg::CaseFile& c;
  const coupling::CouplingConfig& config;
  std::string name;
};

// What the coupling must know of an iterate once the field solved it.
struct StepVerdict {
  std::string unacceptable;       // solved, but no window may end on it (why)
  bool topology_changed = false;  // the operator changed (the contact active set, the cut)
};

// A field that steps in time and goes back to an accepted state.
template <class F>
concept SteppedField = requires(F& f, const F& cf, double t, const typename F::Checkpoint& cp) {
  { cf.checkpoint() } -> std::convertible_to<typename F::Checkpoint>;
  f.restore(cp);
  { f.solve_step(t) } -> std::same_as<NewtonReport>;
  f.accept_step();
  { cf.time() } -> std::convertible_to<double>;
};

template <class A>
concept CoupledField = SteppedField<A> && std::constructible_from<A, const ParticipantContext&> &&
    requires(A& a, const A& ca, Participant& p, const std::optional<StateFile>& restart, double t, const BodyBinding& b,
             std::span<const double> values, StateFile& state, int window, int iteration, nlohmann::json& report) {
  { A::program } -> std::convertible_to<std::string_view>;  // "solid_solver", for messages
  { A::kind } -> std::convertible_to<std::string_view>;     // "body", "layer", "fluid", "broker"
  { a.bindings() } -> std::same_as<std::vector<BodyBinding>&>;
  { ca.max_step() } -> std::convertible_to<double>;  // the field's own step within a window
  a.define_meshes(p);
  a.start(t, restart);
  a.connect(p);
  a.read(b, values);  // b.quantity on b.boundary; b.data tells sources on one boundary apart
  { ca.write(b) } -> std::same_as<std::vector<double>>;
  { ca.verdict() } -> std::same_as<StepVerdict>;
  ca.save_state(state);
  { ca.n_free_dofs() } -> std::convertible_to<long>;
  { ca.monitor_names() } -> std::same_as<std::vector<std::string>>;
  { ca.monitor_values() } -> std::same_as<std::vector<double>>;
  { ca.output_mesh() } -> std::same_as<const Mesh<2>*>;  // null: no field output
  { ca.output_fields() } -> std::same_as<std::vector<OutputField>>;
  a.on_iteration(window, iteration);  // after the window's last solve of an iteration
  a.on_window();                      // after a completed window
  ca.report(report);                  // the field's numbers for the report's "extra"
};

}  // namespace asperity::app
