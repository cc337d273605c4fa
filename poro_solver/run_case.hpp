#pragma once
// The standalone poro run: time loop over every poro layer of a case, monitors, field output,
// reference comparisons, metrics.
#include "config/case_file.hpp"
#include "config/run_dir.hpp"
#include "config/standalone.hpp"

namespace asperity::poro {

cfg::RunResult simulate_case(const cfg::CaseFile& c, const RunDirectory& dir, const std::string& prefix);

// The poro_solver executable. Returns the exit code.
int poro_main(int argc, char** argv);

}  // namespace asperity::poro
