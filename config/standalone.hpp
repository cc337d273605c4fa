#pragma once
// The command line of a field solver run on its own (`solid_solver CASE --out DIR`,
// `poro_solver CASE --out DIR`): argument parsing, the run directory, summary.json, the case's
// refinement and variant studies, and the --participant mode the orchestrator starts.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "config/case_file.hpp"
#include "config/run_dir.hpp"

namespace asperity::cfg {

struct RunResult {
  std::map<std::string, double> metrics;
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
  std::function<RunResult(const CaseFile&, const RunDirectory&, const std::string& prefix)> simulate;
  // The coupled participant (case, overrides, participant name, report file); empty if none.
  std::function<int(const std::string&, const std::vector<std::string>&, const std::string&,
                    const std::string&)>
      participant;
};

// Returns the exit code: 0 ok, 1 solver failure, 2 bad input or usage.
int standalone_main(int argc, char** argv, const SolverProgram& program);

}  // namespace asperity::cfg
