#pragma once
// solid_solver as a coupling participant (app::CoupledField): one solid body of the case plays
// the participant named like it. Its coupling meshes are its sides of the case's interfaces; it
// reads forces (applied as nodal loads) or displacements (prescribed: the Dirichlet side), and
// writes displacements, positions, velocities, or the forces it exerts on its neighbour.
#include "app/body_adapter.hpp"
#include "solid_solver/monitors.hpp"
#include "solid_solver/solid_field.hpp"

namespace asperity::solid {

class SolidAdapter : public app::BodyAdapter<SolidField, Monitor> {
 public:
  static constexpr const char* program = "solid_solver";
  static constexpr const char* kind = "body";

  explicit SolidAdapter(const app::ParticipantContext& ctx);
  void read(const app::BodyBinding& b, std::span<const double> values);
  std::vector<double> write(const app::BodyBinding& b) const;
};

// The solid_solver program: standalone runs and the participant.
int solid_main(int argc, char** argv);

}  // namespace asperity::solid
