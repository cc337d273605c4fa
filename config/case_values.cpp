#include "config/case_values.hpp"

#include "config/case_checks.hpp"

namespace asperity::cfg {

TimeCurve curve_from_case(const CaseFile& c, const YAML::Node& holder) {
  if (!holder["curve"]) return TimeCurve();
  YAML::Node cv = require_curve(c, holder);
  if (cv["expression"]) return TimeCurve(c.expression(cv["expression"], {"t"}));
  std::vector<std::pair<double, double>> table;
  for (const auto& row : cv["table"]) table.emplace_back(row[0].as<double>(), row[1].as<double>());
  try {
    return TimeCurve(table);
  } catch (const UserError& e) {
    c.fail(cv["table"], e.what());
  }
}

VectorExpression vector_expression(const CaseFile& c, const YAML::Node& list, const std::vector<std::string>& vars) {
  VectorExpression v{Expression::constant(0), Expression::constant(0)};
  for (size_t i = 0; i < list.size() && i < 2; ++i) v[i] = c.expression(list[i], vars);
  return v;
}

void read_vector_conditions(const CaseFile& c, const Mesh<2>& mesh, const YAML::Node& list,
                            const std::string& dirichlet_type, std::vector<DirichletCondition>& dirichlet,
                            std::vector<LoadCondition>* loads) {
  static const std::vector<std::string> kXYT = {"x", "y", "t"};
  for (const YAML::Node& bc : list) {
    std::string type = bc["type"].as<std::string>();
    bool is_dirichlet = type == dirichlet_type;
    if (!is_dirichlet && !(loads && (type == "traction" || type == "force"))) continue;
    std::string comps = bc["components"].as<std::string>();
    size_t need = is_dirichlet && comps != "all" ? 1 : 2;
    if (bc["value"].size() != need)
      c.fail(
          bc["value"],
          "this condition needs " + std::to_string(need) + " value" + (need > 1 ? "s" : "") + ", got " +
              std::to_string(bc["value"].size()),
          need == 1 ? "components " + comps + " takes one value: value: [v]" : "give both components: value: [vx, vy]");
    if (is_dirichlet) {
      require_boundary(c, mesh, bc["boundary"], true);
      DirichletCondition d;
      d.boundary = bc["boundary"].as<std::string>();
      using C = DirichletCondition::Components;
      d.components = comps == "all" ? C::all : comps == "x" ? C::x : comps == "y" ? C::y : C::normal;
      if (d.components == C::normal && !mesh.has_boundary(d.boundary))
        c.fail(bc["boundary"], "a normal condition needs a boundary (a node set has no normal)");
      d.value = vector_expression(c, bc["value"], kXYT);
      d.curve = curve_from_case(c, bc);
      dirichlet.push_back(std::move(d));
    } else {
      require_boundary(c, mesh, bc["boundary"], false);
      if (comps != "all") c.fail(bc["components"], "'components' applies to " + dirichlet_type + " conditions only");
      LoadCondition l;
      l.boundary = bc["boundary"].as<std::string>();
      l.value = vector_expression(c, bc["value"], kXYT);
      l.curve = curve_from_case(c, bc);
      l.total_force = type == "force";
      loads->push_back(std::move(l));
    }
  }
}

NewtonOptions newton_options(const YAML::Node& time, LineSearch automatic) {
  const YAML::Node nw = time["newton"];
  NewtonOptions o;
  o.max_iterations = nw["max_iterations"].as<int>();
  o.rtol = nw["rtol"].as<double>();
  o.atol = nw["atol"].as<double>();
  o.stol = nw["stol"].as<double>();
  o.reuse_jacobian_below = nw["reuse_jacobian_below"].as<double>();
  const std::string ls = nw["line_search"].as<std::string>();
  o.line_search = ls == "auto"       ? automatic
                  : ls == "watchdog" ? LineSearch::watchdog
                  : ls == "residual" ? LineSearch::residual
                                     : LineSearch::none;
  return o;
}

LinearSolverOptions linear_solver_options(const YAML::Node& time) {
  const YAML::Node ls = time["linear_solver"];
  LinearSolverOptions o;
  o.method = ls["method"].as<std::string>();
  o.preconditioner = ls["preconditioner"].as<std::string>();
  o.rtol = ls["rtol"].as<double>();
  o.ilu_levels = ls["ilu_levels"].as<int>();
  o.restart = ls["restart"].as<int>();
  return o;
}

}  // namespace asperity::cfg
