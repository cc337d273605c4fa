#include "solid_solver/solid_case.hpp"

#include "config/case_checks.hpp"
#include "config/case_mesh.hpp"
#include "fem/text.hpp"

namespace asperity::solid {
namespace {

const std::vector<std::string> kXY = {"x", "y"};
const std::vector<std::string> kXYT = {"x", "y", "t"};

TimeCurve curve_from_case(const cfg::CaseFile& c, const YAML::Node& holder) {
  if (!holder["curve"]) return TimeCurve();
  YAML::Node cv = cfg::require_curve(c, holder);
  if (cv["expression"]) return TimeCurve(c.expression(cv["expression"], {"t"}));
  std::vector<std::pair<double, double>> table;
  for (const auto& row : cv["table"]) table.emplace_back(row[0].as<double>(), row[1].as<double>());
  try {
    return TimeCurve(table);
  } catch (const UserError& e) {
    c.fail(cv["table"], e.what());
  }
}

VectorExpression vector_expression(const cfg::CaseFile& c, const YAML::Node& list,
                                   const std::vector<std::string>& vars) {
  VectorExpression v{Expression::constant(0), Expression::constant(0)};
  for (size_t i = 0; i < list.size() && i < 2; ++i) v[i] = c.expression(list[i], vars);
  return v;
}

}  // namespace

SolidSetup solid_setup_from_case(const cfg::CaseFile& c, const YAML::Node& body) {
  SolidSetup s;
  s.name = body["name"].as<std::string>();
  s.mesh = cfg::mesh_from_case(c, body["mesh"]);
  const YAML::Node mat = body["material"];
  ElasticConstants k{mat["E"].as<double>(), mat["nu"].as<double>()};
  s.material = make_material(mat["model"].as<std::string>(), k);
  s.density = mat["density"].as<double>();
  s.plane_stress = body["kinematics"].as<std::string>() == "plane_stress";
  s.fbar = body["element"].as<std::string>() == "fbar";
  if (s.fbar && s.plane_stress)
    c.fail(body["element"], "element 'fbar' is for plane strain",
           "plane stress does not lock volumetrically: use element: q1");
  s.quadrature = body["quadrature"].as<int>();

  for (const YAML::Node& bc : body["boundary_conditions"]) {
    std::string type = bc["type"].as<std::string>();
    std::string comps = bc["components"].as<std::string>();
    size_t need = type == "displacement" && comps != "all" ? 1 : 2;
    if (bc["value"].size() != need)
      c.fail(bc["value"], "this condition needs " + std::to_string(need) + " value" +
                              (need > 1 ? "s" : "") + ", got " + std::to_string(bc["value"].size()),
             need == 1 ? "components " + comps + " takes one value: value: [v]"
                       : "give both components: value: [vx, vy]");
    if (type == "displacement") {
      cfg::require_boundary(c, s.mesh, bc["boundary"], true);
      DirichletCondition d;
      d.boundary = bc["boundary"].as<std::string>();
      using C = DirichletCondition::Components;
      d.components = comps == "all" ? C::all : comps == "x" ? C::x : comps == "y" ? C::y : C::normal;
      if (d.components == C::normal && !s.mesh.has_boundary(d.boundary))
        c.fail(bc["boundary"], "a normal condition needs a boundary (a node set has no normal)");
      d.value = vector_expression(c, bc["value"], kXYT);
      d.curve = curve_from_case(c, bc);
      s.dirichlet.push_back(std::move(d));
    } else {
      cfg::require_boundary(c, s.mesh, bc["boundary"], false);
      if (comps != "all")
        c.fail(bc["components"], "'components' applies to displacement conditions only");
      LoadCondition l;
      l.boundary = bc["boundary"].as<std::string>();
      l.value = vector_expression(c, bc["value"], kXYT);
      l.curve = curve_from_case(c, bc);
      l.total_force = type == "force";
      s.loads.push_back(std::move(l));
    }
  }
  if (body["body_force"]) {
    s.body_force = vector_expression(c, body["body_force"]["value"], kXYT);
    s.body_force_curve = curve_from_case(c, body["body_force"]);
  }
  s.initial_displacement = {Expression::constant(0), Expression::constant(0)};
  s.initial_velocity = s.initial_displacement;
  if (const YAML::Node init = body["initial"]) {
    if (init["displacement"]) s.initial_displacement = vector_expression(c, init["displacement"], kXY);
    if (init["velocity"]) s.initial_velocity = vector_expression(c, init["velocity"], kXY);
  }
  if (body["manufactured"]) s.manufactured = vector_expression(c, body["manufactured"]["displacement"], kXY);

  const YAML::Node time = c.root()["time"];
  s.dynamic = time["mode"].as<std::string>() == "dynamic";
  s.theta = time["theta"].as<double>();
  if (s.dynamic && !(s.density > 0))
    c.fail(mat, "body '" + s.name + "': a dynamic run needs material.density > 0",
           "set material.density, or time.mode: static");
  const YAML::Node nw = time["newton"];
  s.newton.max_iterations = nw["max_iterations"].as<int>();
  s.newton.rtol = nw["rtol"].as<double>();
  s.newton.atol = nw["atol"].as<double>();
  s.newton.stol = nw["stol"].as<double>();
  s.newton.line_search = nw["line_search"].as<bool>();
  const YAML::Node ls = time["linear_solver"];
  s.linear.method = ls["method"].as<std::string>();
  s.linear.preconditioner = ls["preconditioner"].as<std::string>();
  s.linear.rtol = ls["rtol"].as<double>();
  return s;
}

}  // namespace asperity::solid
