#pragma once
// Checks of a validated case that the schema cannot express: names that must refer to something
// (bodies, boundaries of their meshes, curves, monitors), unique names, mesh files. Used by the
// solvers while reading and by `orchestrator validate` before anything is launched.
#include <yaml-cpp/yaml.h>

#include <string>

#include "config/case_file.hpp"
#include "fem/mesh.hpp"

namespace asperity::cfg {

// `name_node` names a boundary of `mesh` (or a node set, if allowed); fails at that line.
void require_boundary(const CaseFile& c, const Mesh<2>& mesh, const YAML::Node& name_node, bool allow_node_set);
// The curve named by holder["curve"]; fails with the defined names if there is none.
YAML::Node require_curve(const CaseFile& c, const YAML::Node& holder);
// The body named by `name_node`; fails with "did you mean" if there is none.
YAML::Node require_body(const CaseFile& c, const YAML::Node& name_node, const std::string& what);
// The type (solid, poro, fluid) of the case's body `name`; empty if there is none (a participant
// that is not a body, such as the contact broker).
std::string body_type(const CaseFile& c, const std::string& name);

// Every cross-reference of the scene, the variants of its study included.
void check_scene(const CaseFile& c, const std::vector<std::string>& overrides = {});

}  // namespace asperity::cfg
