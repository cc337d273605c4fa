#include "solid_solver/solid_adapter.hpp"

#include "coupling_lib/binding/body_binding.hpp"
#include "solid_solver/solid_case.hpp"

namespace asperity::solid {
using app::Quantity;

namespace {
SolidSetup coupled_setup(const app::ParticipantContext& ctx, const std::vector<app::BodyBinding>& bindings) {
  SolidSetup setup = solid_setup_from_case(ctx.c, coupling::case_body(ctx.c, ctx.name, "solid", "solid body"));
  for (const auto& b : bindings)
    if (b.read && b.quantity == Quantity::displacement) setup.coupled_dirichlet.push_back(b.boundary);
  setup.name = ctx.name;
  return setup;
}
}  // namespace

SolidAdapter::SolidAdapter(const app::ParticipantContext& ctx)
    : ctx_(ctx),
      bindings_(coupling::body_bindings(ctx.c, ctx.config, ctx.name)),
      field_(coupled_setup(ctx, bindings_)),
      monitors_(read_monitors(ctx.c, {&field_}, true)),
      step_(ctx.c.root()["time"]["step"].as<double>()) {
  coupling::check_quantities(bindings_, program, {Quantity::displacement, Quantity::force},
                             {Quantity::displacement, Quantity::position, Quantity::velocity, Quantity::force});
}

void SolidAdapter::define_meshes(app::Participant& p) {
  coupling::set_owned_meshes(p, ctx_.c, ctx_.config, ctx_.name, field_.mesh());
  coupling::match_nodes(bindings_, p, field_.mesh(), ctx_.name);
}

void SolidAdapter::start(double t0, const std::optional<StateFile>& restart) {
  field_.initialize(t0);
  if (restart) field_.load_state(*restart);
}

void SolidAdapter::connect(app::Participant& p) { coupling::match_nodes(bindings_, p, field_.mesh(), ctx_.name); }

void SolidAdapter::read(const app::BodyBinding& b, std::span<const double> values) {
  if (b.quantity == Quantity::displacement) field_.set_interface_displacements(b.boundary, values);
  else field_.set_interface_forces(b.boundary, values);
}

std::vector<double> SolidAdapter::write(const app::BodyBinding& b) const {
  switch (b.quantity) {
    case Quantity::displacement: return field_.interface_displacements(b.boundary);
    case Quantity::position: return field_.interface_positions(b.boundary);
    case Quantity::velocity: return field_.interface_velocities(b.boundary);
    default: {
      // The force this body exerts on its neighbour: minus what its supports exert on it.
      std::vector<double> f = field_.interface_reactions(b.boundary);
      for (double& v : f) v = -v;
      return f;
    }
  }
}

std::vector<double> SolidAdapter::monitor_values() const {
  std::vector<double> v;
  for (const Monitor& m : monitors_) v.push_back(monitor_value(m, field_));
  return v;
}

}  // namespace asperity::solid
