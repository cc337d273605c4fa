#pragma once
// poro_solver as a coupling participant (app::CoupledField): one poro layer of the case plays the
// participant named like it. It reads the skeleton displacement of a tied side, forces on the
// skeleton or on the fluid phase (fluid traction, contact: several sources add up) and the
// broker's contact flags; it writes positions, displacements, skeleton velocities, seepage,
// porosity, permeability, pore pressure, or the force it exerts on its neighbour.
#include "app/body_adapter.hpp"
#include "poro_solver/monitors.hpp"
#include "poro_solver/poro_field.hpp"

namespace asperity::poro {

class PoroAdapter : public app::BodyAdapter<PoroField, Monitor> {
 public:
  static constexpr const char* program = "poro_solver";
  static constexpr const char* kind = "layer";

  explicit PoroAdapter(const app::ParticipantContext& ctx);
  void read(const app::BodyBinding& b, std::span<const double> values);
  std::vector<double> write(const app::BodyBinding& b) const;
  void report(nlohmann::json& extra) const;  // a manufactured coupled run: its errors
};

int poro_main(int argc, char** argv);

}  // namespace asperity::poro
