#include "solid_solver/solid_adapter.hpp"

#include "solid_solver/solid_case.hpp"

namespace asperity::solid {
using app::Quantity;

SolidAdapter::SolidAdapter(const app::ParticipantContext& ctx)
    : BodyAdapter(
          ctx,
          [&](const std::vector<app::BodyBinding>& bindings) {
            return app::as_participant(
                solid_setup_from_case(ctx.c, coupling::case_body(ctx.c, ctx.name, "solid", "solid body")), bindings,
                ctx.name);
          },
          [&](const SolidField& f) { return read_monitors(ctx.c, {&f}, true); }) {
  coupling::check_quantities(bindings_, program, {Quantity::displacement, Quantity::force},
                             {Quantity::displacement, Quantity::position, Quantity::velocity, Quantity::force, Quantity::compliance},
                             true);
  for (const app::BodyBinding& b : bindings_)
    if (b.read && b.robin_stiffness > 0) field_.set_interface_spring(b.boundary, b.robin_stiffness);
}

void SolidAdapter::read(const app::BodyBinding& b, std::span<const double> values) {
  if (b.read_back) field_.set_interface_spring_anchor(b.boundary, values);
  else if (b.quantity == Quantity::displacement) field_.set_interface_displacements(b.boundary, values);
  else field_.set_interface_forces(b.boundary, values);
}

std::vector<double> SolidAdapter::write(const app::BodyBinding& b) const {
  switch (b.quantity) {
    case Quantity::compliance:
      return compliance(b);
    case Quantity::displacement:
      return field_.interface_displacements(b.boundary);
    case Quantity::position:
      return field_.interface_positions(b.boundary);
    case Quantity::velocity:
      return field_.interface_velocities(b.boundary);
    default: {
      // The force this body exerts on its neighbour: minus what its supports exert on it.
      std::vector<double> f = field_.interface_reactions(b.boundary);
      for (double& v : f) v = -v;
      return f;
    }
  }
}

}  // namespace asperity::solid
