#pragma once
// The standalone poro run: every poro layer of a case stepped together (app::run_fields), with
// the reference comparisons its layers name.
#include "app/standalone_main.hpp"
#include "config/case_file.hpp"
#include "config/run_dir.hpp"

namespace asperity::poro {

app::RunResult simulate_case(const cfg::CaseFile& c, const RunDirectory& dir, const std::string& prefix);

}  // namespace asperity::poro
