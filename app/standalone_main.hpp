#pragma once
// The command line every solver executable shares: run on its own (`solid_solver CASE --out DIR`:
// the run directory, summary.json, the case's refinement and variant studies) or as the coupling
// participant the orchestrator starts (`--participant NAME --report FILE`).
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "app/participant_driver.hpp"
#include "config/case_file.hpp"
#include "config/metrics.hpp"
#include "config/run_dir.hpp"

namespace asperity::app {

struct RunResult {
  std::map<std::string, double> metrics;
  ListMetrics list_metrics;  // at_times metrics of the run as given
  int steps = 0;
  long dofs = 0;
  int newton_iterations = 0;
  double wall_s = 0, assemble_s = 0, solve_s = 0;
};

struct SolverProgram {
  std::string name;  // executable name, e.g. "poro_solver"
  std::string tag;   // log tag, e.g. "poro"
  std::string what;  // "the solid bodies", "the poro layers"
  // One simulation of the case as given; files get `prefix` (results/<prefix><body>.h5, ...).
  // Empty: the program runs only as a participant (the contact broker).
  std::function<RunResult(const cfg::CaseFile&, const RunDirectory&, const std::string& prefix)> simulate;
  // The coupled participant (run_participant<Adapter>).
  std::function<int(const ParticipantArgs&)> participant;
};

// Returns the exit code: 0 ok, 1 solver failure, 2 bad input or usage, 3 an internal error.
int program_main(int argc, char** argv, const SolverProgram& program);

}  // namespace asperity::app
