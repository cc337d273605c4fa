#pragma once
// Readers of the value types every field solver takes from a validated case: time curves, vector
// expressions, boundary-condition lists, Newton and linear-solver options.
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "config/case_file.hpp"
#include "fem/conditions.hpp"
#include "fem/linear_solver.hpp"
#include "fem/mesh.hpp"
#include "fem/newton.hpp"

namespace asperity::cfg {

// holder["curve"] as a TimeCurve (the constant 1 if absent).
TimeCurve curve_from_case(const CaseFile& c, const YAML::Node& holder);
// A list of up to two expressions in `vars` (missing components are 0).
VectorExpression vector_expression(const CaseFile& c, const YAML::Node& list, const std::vector<std::string>& vars);

// Displacement-type and traction-type conditions of a solid-like boundary-condition list: entries
// of type `dirichlet_type` become DirichletConditions, `traction` and `force` LoadConditions.
// Others are left to the caller.
void read_vector_conditions(const CaseFile& c, const Mesh<2>& mesh, const YAML::Node& list,
                            const std::string& dirichlet_type, std::vector<DirichletCondition>& dirichlet,
                            std::vector<LoadCondition>* loads);

// automatic: the line search "auto" stands for (the field knows whether it has a potential)
NewtonOptions newton_options(const YAML::Node& time, LineSearch automatic);
LinearSolverOptions linear_solver_options(const YAML::Node& time);

}  // namespace asperity::cfg
