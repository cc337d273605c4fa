#pragma once
// What a field-solver body (solid, poro layer) exchanges through the coupling: its coupling meshes
// are its sides of the case's interfaces, its data sets are the ones it writes or reads there.
// Matching interfaces only: every boundary node has a node of the interface mesh at the same place.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "config/case_file.hpp"
#include "coupling_lib/binding/quantity.hpp"
#include "coupling_lib/core/config.hpp"
#include "coupling_lib/core/participant.hpp"
#include "fem/mesh.hpp"

namespace asperity::coupling {

struct BodyBinding {
  std::string data, mesh, boundary;
  Quantity quantity = Quantity::displacement;
  int components = 2;
  bool read = false;
  std::vector<int> to_mesh;  // boundary node j (mesh.boundary_nodes order) -> interface mesh node
  double robin_stiffness = 0;  // a tied force the body reads: its Robin spring (Pa/m), 0 = none
  // The body reads back what it writes (implicit schemes: the accelerated value); only a solid's
  // displacement on a Robin boundary, the springs' anchor, means something so far.
  bool read_back = false;
};

// The case's body `name` of type `type` (solid, fluid, poro); throws a UserError naming the
// bodies of that type otherwise. `what` names the kind in the message ("solid body").
YAML::Node case_body(const cfg::CaseFile& c, const std::string& name, const std::string& type, const std::string& what);
// This body's side of a case interface: its boundary name.
std::string interface_side(const cfg::CaseFile& c, const std::string& interface, const std::string& body);
// The data sets `body` reads or writes, with the boundary each lives on.
std::vector<BodyBinding> body_bindings(const cfg::CaseFile& c, const CouplingConfig& config, const std::string& body);
// Defines the coupling meshes `body` owns (before Participant::initialize).
void set_owned_meshes(Participant& p, const cfg::CaseFile& c, const CouplingConfig& config, const std::string& body,
                      const Mesh<2>& mesh);
// Maps boundary nodes to interface-mesh nodes for the bindings whose mesh `p` knows (own meshes
// before initialize, all after); throws for non-matching meshes.
void match_nodes(std::vector<BodyBinding>& bindings, const Participant& p, const Mesh<2>& mesh,
                 const std::string& body);
// Every quantity a body reads (writes) is one its field offers, or a UserError naming `program`,
// the data set and what it can read (write).
// Throws a UserError for data the program cannot read or write; Robin springs (robin_stiffness)
// only where can_robin.
void check_quantities(const std::vector<BodyBinding>& bindings, const std::string& program,
                      const std::vector<Quantity>& reads, const std::vector<Quantity>& writes,
                      bool can_robin = false);
// Values of a read binding in boundary-node order, and the inverse for writing.
std::vector<double> read_binding(const Participant& p, const BodyBinding& b);
void write_binding(Participant& p, const BodyBinding& b, const std::vector<double>& mine);

}  // namespace asperity::coupling
