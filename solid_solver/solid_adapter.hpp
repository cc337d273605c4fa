#pragma once
// solid_solver as a coupling participant (app::CoupledField): one solid body of the case plays
// the participant named like it. Its coupling meshes are its sides of the case's interfaces; it
// reads forces (applied as nodal loads) or displacements (prescribed: the Dirichlet side), and
// writes displacements, positions, velocities, or the forces it exerts on its neighbour.
#include <map>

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
  // The field's step; a compliance the broker reads is computed at the window's first solve
  // (its tangent then) and sent unchanged for the window's other iterations.
  NewtonReport solve_step(double t);
  std::vector<double> write(const app::BodyBinding& b) const;

 private:
  std::map<std::string, std::vector<double>> compliance_;  // per boundary
  double compliance_t_ = -1e300;
};

// The solid_solver program: standalone runs and the participant.
int solid_main(int argc, char** argv);

}  // namespace asperity::solid
