#pragma once
// What a field-solver body (solid, poro layer) exchanges through the coupling: its coupling meshes
// are its sides of the case's interfaces, its data sets are the ones it writes or reads there.
// Matching interfaces only: every boundary node has a node of the interface mesh at the same place.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "config/case_file.hpp"
#include "config/run_dir.hpp"
#include "coupling_lib/core/config.hpp"
#include "coupling_lib/core/participant.hpp"
#include "fem/mesh.hpp"
#include "fem/xdmf_writer.hpp"

namespace asperity::coupling {

struct BodyBinding {
  std::string data, mesh, boundary, quantity;
  int components = 2;
  bool read = false;
  std::vector<int> to_mesh;  // boundary node j (mesh.boundary_nodes order) -> interface mesh node
};

// The case's body `name` of type `type` (solid, fluid, poro); throws a UserError naming the
// bodies of that type otherwise. `what` names the kind in the message ("solid body").
YAML::Node case_body(const cfg::CaseFile& c, const std::string& name, const std::string& type,
                     const std::string& what);
// This body's side of a case interface: its boundary name.
std::string interface_side(const cfg::CaseFile& c, const std::string& interface, const std::string& body);
// The data sets `body` reads or writes, with the boundary each lives on.
std::vector<BodyBinding> body_bindings(const cfg::CaseFile& c, const CouplingConfig& config,
                                       const std::string& body);
// Defines the coupling meshes `body` owns (before Participant::initialize).
void set_owned_meshes(Participant& p, const cfg::CaseFile& c, const CouplingConfig& config,
                      const std::string& body, const Mesh<2>& mesh);
// Maps boundary nodes to interface-mesh nodes (after initialize); throws for non-matching meshes.
void match_nodes(std::vector<BodyBinding>& bindings, const Participant& p, const Mesh<2>& mesh,
                 const std::string& body);
// Values of a read binding in boundary-node order, and the inverse for writing.
std::vector<double> read_binding(const Participant& p, const BodyBinding& b);
void write_binding(Participant& p, const BodyBinding& b, const std::vector<double>& mine);

// Field output of a body under the orchestrator (ASPERITY_RUN_DIR/results/<name>.*), else null.
std::unique_ptr<XdmfWriter> run_dir_writer(const std::string& name, const Mesh<2>& mesh);
// Monitored values of a coupled body under the orchestrator: per window into
// $ASPERITY_RUN_DIR/<name>_monitors.csv (plotted; the orchestrator derives the case's metrics from
// it) and per coupling iteration into <name>_iterations.csv (how the fixed point was reached).
// Without a run directory nothing is written.
class MonitorLog {
 public:
  MonitorLog(const std::string& name, const std::vector<std::string>& monitors);
  void iteration(int window, int iteration, double t, const std::vector<double>& values);
  void window(double t, const std::vector<double>& values);

 private:
  std::unique_ptr<TimeSeriesWriter> windows_, iterations_;
};

// The participant's report for the orchestrator: iterations, times, and `extra` numbers.
void write_body_report(const std::string& path, const Participant& p, const std::string& name, double wall_s,
                       const std::map<std::string, double>& extra);

}  // namespace asperity::coupling
