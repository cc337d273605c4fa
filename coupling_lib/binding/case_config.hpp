#pragma once
// The coupling configuration from a case file's `coupling:` section.
#include "config/case_file.hpp"
#include "coupling_lib/core/config.hpp"

namespace asperity::coupling {

// Throws InputError at the offending line when the section is inconsistent.
CouplingConfig coupling_config_from_case(const cfg::CaseFile& c);

}  // namespace asperity::coupling
