#pragma once
// What coupling data mean to a field solver. The case names them (coupling.data[].quantity, or
// the data set's name); a field's adapter reads and writes them on one of its boundaries.
#include <string>
#include <vector>

namespace asperity::coupling {

enum class Quantity {
  displacement,  // of the skeleton or solid, 2 per node
  position,      // current coordinates, 2 per node
  velocity,      // of the skeleton or solid, 2 per node
  force,         // nodal forces on the skeleton or solid (or what a Dirichlet side exerts), 2 per node
  fluid_force,   // nodal forces on a poro layer's fluid phase, 2 per node
  seepage,       // phi (v - v_s), 2 per node
  porosity,      // 1 per node
  permeability,  // 1 per node (m^2)
  pressure,      // pore pressure, 1 per node
  active,        // contact flags, 1 on active slave nodes, 1 per node
  multiplier,    // the broker's normal contact multipliers, 1 per node
  compliance,    // d(displacement)/d(force) over the mesh's nodal vectors, (2n)^2 values (row-major)
};

const char* to_string(Quantity q);
// The quantity a data set carries, or a UserError naming the data set and the known quantities.
Quantity quantity_from_string(const std::string& meaning, const std::string& data);
// Names of a list of quantities for messages ("displacement, force").
std::string names(const std::vector<Quantity>& qs);

}  // namespace asperity::coupling
