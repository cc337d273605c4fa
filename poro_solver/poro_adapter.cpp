#include "poro_solver/poro_adapter.hpp"

#include "poro_solver/poro_case.hpp"

namespace asperity::poro {
using app::Quantity;

PoroAdapter::PoroAdapter(const app::ParticipantContext& ctx)
    : BodyAdapter(
          ctx,
          [&](const std::vector<app::BodyBinding>& bindings) {
            return app::as_participant(
                poro_setup_from_case(ctx.c, coupling::case_body(ctx.c, ctx.name, "poro", "poro layer")), bindings,
                ctx.name);
          },
          [&](const PoroField& f) { return read_monitors(ctx.c, {&f}); }) {
  coupling::check_quantities(bindings_, program,
                             {Quantity::displacement, Quantity::force, Quantity::fluid_force, Quantity::active},
                             {Quantity::force, Quantity::position, Quantity::displacement, Quantity::velocity,
                              Quantity::seepage, Quantity::porosity, Quantity::permeability, Quantity::pressure,
                              Quantity::compliance});
}

void PoroAdapter::read(const app::BodyBinding& b, std::span<const double> values) {
  switch (b.quantity) {
    case Quantity::displacement:
      field_.set_interface_displacements(b.boundary, values);
      break;
    case Quantity::force:
      field_.set_interface_forces(b.boundary, b.data, PoroField::Phase::skeleton, values);
      break;
    case Quantity::fluid_force:
      field_.set_interface_forces(b.boundary, b.data, PoroField::Phase::fluid, values);
      break;
    default:
      field_.set_contact_flags(b.boundary, values);
      break;  // active
  }
}

std::vector<double> PoroAdapter::write(const app::BodyBinding& b) const {
  if (b.quantity == Quantity::compliance) return compliance(b);
  if (b.quantity == Quantity::force) {
    std::vector<double> f = field_.interface_reactions(b.boundary);  // what its supports exert
    for (double& v : f) v = -v;
    return f;
  }
  // The fluid's data along its interface: projected along the boundary (PoroField::boundary_values).
  if (b.quantity == Quantity::seepage) return field_.boundary_values(b.boundary).seepage;
  if (b.quantity == Quantity::permeability) return field_.boundary_values(b.boundary).permeability;
  std::vector<double> out;
  const std::vector<int> nodes = field_.mesh().boundary_nodes(b.boundary);
  PoroField::Projected pr;
  if (b.quantity == Quantity::porosity) pr = field_.projected();
  for (int n : nodes) {
    const size_t k = size_t(n);
    switch (b.quantity) {
      case Quantity::position: {
        const Vec2 x = field_.mesh().nodes[k] + field_.nodal_displacement(n);
        out.insert(out.end(), {x.x(), x.y()});
        break;
      }
      case Quantity::displacement: {
        const Vec2 d = field_.nodal_displacement(n);
        out.insert(out.end(), {d.x(), d.y()});
        break;
      }
      case Quantity::velocity: {
        const Vec2 v = field_.nodal_skeleton_velocity(n);
        out.insert(out.end(), {v.x(), v.y()});
        break;
      }
      case Quantity::seepage:
        out.insert(out.end(), {pr.seepage[2 * k], pr.seepage[2 * k + 1]});
        break;
      case Quantity::porosity:
        out.push_back(pr.porosity[k]);
        break;
      case Quantity::permeability:
        out.push_back(pr.permeability[k]);
        break;
      default:
        out.push_back(field_.nodal_pressure(n));
        break;  // pressure
    }
  }
  return out;
}

void PoroAdapter::report(nlohmann::json& extra) const {
  if (!field_.setup().manufactured) return;
  const PoroErrors e = field_.manufactured_errors();
  extra["d_l2_error"] = e.d_l2;
  extra["d_h1_error"] = e.d_h1;
  extra["v_l2_error"] = e.v_l2;
  extra["p_l2_error"] = e.p_l2;
  extra["p_h1_error"] = e.p_h1;
}

}  // namespace asperity::poro
