#include "solid_solver/solid_case.hpp"

#include "base/text.hpp"
#include "config/case_checks.hpp"
#include "config/case_mesh.hpp"
#include "config/case_values.hpp"

namespace asperity::solid {
using cfg::curve_from_case;
using cfg::vector_expression;

namespace {
const std::vector<std::string> kXY = {"x", "y"};
const std::vector<std::string> kXYT = {"x", "y", "t"};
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

  cfg::read_vector_conditions(c, s.mesh, body["boundary_conditions"], "displacement", s.dirichlet, &s.loads);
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
  s.bdf2 = body["time_scheme"].as<std::string>() == "bdf2";
  if (s.bdf2 && s.dynamic && time["step_growth"].as<double>() > SolidField::kMaxBdfStepGrowth)
    c.fail(time["step_growth"],
           "body '" + s.name +
               "': BDF2 is unstable when every step is more than 1 + sqrt(2) = 2.414 times "
               "the one before",
           "set time.step_growth <= 2.4, or time_scheme: theta for this body");
  if (s.dynamic && !(s.density > 0))
    c.fail(mat, "body '" + s.name + "': a dynamic run needs material.density > 0",
           "set material.density, or time.mode: static");
  s.newton = cfg::newton_options(time, LineSearch::watchdog);
  s.linear = cfg::linear_solver_options(time);
  return s;
}

}  // namespace asperity::solid
