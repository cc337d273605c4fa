#pragma once
// Reads a solid body of a validated case into a SolidSetup, checking what the schema cannot see
// (boundary names against the mesh, curve names, value counts, option combinations).
#include <yaml-cpp/yaml.h>

#include "config/case_file.hpp"
#include "solid_solver/solid_field.hpp"

namespace asperity::solid {

SolidSetup solid_setup_from_case(const cfg::CaseFile& c, const YAML::Node& body);

}  // namespace asperity::solid
