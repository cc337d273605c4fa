#pragma once
// fluid_solver's standalone run of a case (the run directory of DESIGN.md section 3).
#include "config/standalone.hpp"

namespace asperity::fluid {

cfg::RunResult simulate_case(const cfg::CaseFile& c, const RunDirectory& dir, const std::string& prefix);
int fluid_main(int argc, char** argv);

}  // namespace asperity::fluid
