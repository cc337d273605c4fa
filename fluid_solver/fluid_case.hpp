#pragma once
// FluidSetup from a validated case file (a body of type fluid).
#include "config/case_file.hpp"
#include "fluid_solver/fluid_field.hpp"

namespace asperity::fluid {

FluidSetup fluid_setup_from_case(const cfg::CaseFile& c, const YAML::Node& body);

}  // namespace asperity::fluid
