#pragma once
// Reads a poro layer of a validated case into a PoroSetup, checking what the schema cannot see
// (boundary names, value counts, option combinations).
#include <yaml-cpp/yaml.h>

#include "config/case_file.hpp"
#include "poro_solver/poro_field.hpp"

namespace asperity::poro {

PoroSetup poro_setup_from_case(const cfg::CaseFile& c, const YAML::Node& body);

}  // namespace asperity::poro
