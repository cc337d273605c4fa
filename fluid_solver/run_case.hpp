#pragma once
// fluid_solver's standalone run of a case (app::run_fields): the fluid body with its embedded
// rigid or prescribed bodies.
#include "app/standalone_main.hpp"

namespace asperity::fluid {

app::RunResult simulate_case(const cfg::CaseFile& c, const RunDirectory& dir, const std::string& prefix);

}  // namespace asperity::fluid
