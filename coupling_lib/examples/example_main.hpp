#pragma once
// Shared command line of the example participants:
//   PROGRAM CASE.yaml --participant NAME [--report FILE.json] [--set key=value]...
// The run id comes from $ASPERITY_RUN_ID (the orchestrator or tests/tools/run_coupled.py set it).
#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

#include "config/case_file.hpp"
#include "coupling_lib/core/participant.hpp"

namespace asperity::coupling::examples {

struct ExampleArgs {
  std::string case_path, participant, report;
  std::vector<std::string> overrides;
};

// Parses the arguments, loads the case, runs `body(case, config, participant)` and writes the
// report (iterations per window, times, plus what body adds to `extra`). Returns the exit code;
// every error becomes one message on stderr and a non-zero exit.
// Where a participant writes fields: $ASPERITY_RUN_DIR/results (set by the orchestrator), or
// nowhere (empty) when it runs outside one.
std::string results_dir();

int run_example(int argc, char** argv, const std::string& program,
                const std::function<void(const cfg::CaseFile&, Participant&, nlohmann::json& extra)>& body);

}  // namespace asperity::coupling::examples
