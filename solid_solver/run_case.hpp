#pragma once
// The standalone solid run: every solid body of a case stepped together (app::run_fields).
#include <string>

#include "app/standalone_main.hpp"
#include "config/case_file.hpp"
#include "config/run_dir.hpp"

namespace asperity::solid {

// One simulation of the case as given. Files get `prefix` (results/<prefix><body>.h5, ...).
app::RunResult simulate_case(const cfg::CaseFile& c, const RunDirectory& dir, const std::string& prefix);

}  // namespace asperity::solid
