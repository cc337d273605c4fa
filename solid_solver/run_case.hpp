#pragma once
// The standalone solid run: time loop over every solid body of a case, monitors, field output,
// metrics, and the refinement / variant studies of the case.
#include <map>
#include <string>

#include "config/case_file.hpp"
#include "config/run_dir.hpp"
#include "config/standalone.hpp"

namespace asperity::solid {

using cfg::RunResult;

// One simulation of the case as given. Files get `prefix` (results/<prefix><body>.h5, ...).
RunResult simulate_case(const cfg::CaseFile& c, const RunDirectory& dir, const std::string& prefix);

// The solid_solver executable: CASE.yaml --out DIR [--set key=value]... Returns the exit code.
int solid_main(int argc, char** argv);

}  // namespace asperity::solid
