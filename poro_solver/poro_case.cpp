#include "poro_solver/poro_case.hpp"

#include <algorithm>

#include "base/text.hpp"
#include "config/case_checks.hpp"
#include "config/case_mesh.hpp"
#include "config/case_values.hpp"

namespace asperity::poro {
namespace {
const std::vector<std::string> kXY = {"x", "y"};
const std::vector<std::string> kXYT = {"x", "y", "t"};
}  // namespace

PoroSetup poro_setup_from_case(const cfg::CaseFile& c, const YAML::Node& body) {
  PoroSetup s;
  s.name = body["name"].as<std::string>();
  s.mesh = cfg::mesh_from_case(c, body["mesh"]);
  const YAML::Node mat = body["material"], fluid = body["fluid"];
  PoroMaterial& m = s.material;
  m.E = mat["E"].as<double>();
  m.nu = mat["nu"].as<double>();
  m.c_tilde = mat["c_tilde"].as<double>();
  m.alpha = mat["alpha"].as<int>();
  if (m.c_tilde > 0 && m.alpha % 2 != 0)
    c.fail(mat["alpha"],
           "alpha = " + std::to_string(m.alpha) +
               " is odd: c~ (tr C - 3)^alpha would be "
               "negative and unbounded below in compression",
           "use an even alpha (the paper's layers use 8), or c_tilde: 0");
  m.kappa = mat["kappa"].as<double>();
  m.eta = mat["eta"].as<double>();
  m.phi0 = mat["porosity"].as<double>();
  m.K0 = mat["permeability"].as<double>();
  m.kozeny_carman = mat["permeability_model"].as<std::string>() == "kozeny_carman";
  m.solid_density = mat["density"].as<double>();
  m.viscosity = fluid["viscosity"].as<double>();
  m.fluid_density = fluid["density"].as<double>();
  s.quadrature = body["quadrature"].as<int>();

  const YAML::Node bcs = body["boundary_conditions"];
  cfg::read_vector_conditions(c, s.mesh, bcs, "displacement", s.skeleton_dirichlet, &s.loads);
  cfg::read_vector_conditions(c, s.mesh, bcs, "fluid_velocity", s.fluid_dirichlet, nullptr);
  for (const YAML::Node& bc : bcs) {
    const std::string type = bc["type"].as<std::string>();
    if (type != "fluid_pressure" && type != "no_outflow") continue;
    cfg::require_boundary(c, s.mesh, bc["boundary"], false);
    if (bc["components"].as<std::string>() != "all")
      c.fail(bc["components"], "'components' does not apply to " + type + " conditions");
    const std::string b = bc["boundary"].as<std::string>();
    if (type == "no_outflow") {
      if (bc["value"].size() != 0) c.fail(bc["value"], "a no_outflow condition takes no value", "remove 'value'");
      s.no_outflow.push_back(b);
      continue;
    }
    if (bc["value"].size() != 1)
      c.fail(bc["value"], "a fluid_pressure condition needs one value, got " + std::to_string(bc["value"].size()),
             "value: [p]");
    PressureCondition pc;
    pc.boundary = b;
    pc.value = c.expression(bc["value"][0], kXYT);
    pc.curve = cfg::curve_from_case(c, bc);
    s.pressures.push_back(std::move(pc));
  }
  // A Robin weight on the pore-pressure condition of an fpi boundary (docs/wet-contact.md).
  for (const YAML::Node& in : c.root()["interfaces"]) {
    if (in["type"].as<std::string>() != "fpi" || in["robin_resistance"].as<double>() <= 0) continue;
    const std::string side = in["between"][1].as<std::string>();
    if (side.substr(0, side.find('.')) == s.name)
      s.fluid_robin[side.substr(side.find('.') + 1)] = in["robin_resistance"].as<double>();
  }
  // A boundary tied to a solid is impermeable (eq:psci_nopen: the solid takes no fluid): no
  // outflow there unless the case says so already.
  for (const YAML::Node& in : c.root()["interfaces"]) {
    if (in["type"].as<std::string>() != "tied") continue;
    const std::string a = in["between"][0].as<std::string>(), b = in["between"][1].as<std::string>();
    for (const auto& [mine, other] : {std::pair{a, b}, std::pair{b, a}}) {
      if (mine.substr(0, mine.find('.')) != s.name) continue;
      const bool solid = cfg::body_type(c, other.substr(0, other.find('.'))) == "solid";
      const std::string boundary = mine.substr(mine.find('.') + 1);
      if (solid && std::find(s.no_outflow.begin(), s.no_outflow.end(), boundary) == s.no_outflow.end())
        s.no_outflow.push_back(boundary);
    }
  }
  for (const YAML::Node& sec : body["sections"]) {
    Section x;
    x.name = sec["name"].as<std::string>();
    x.from = {sec["from"][0].as<double>(), sec["from"][1].as<double>()};
    x.to = {sec["to"][0].as<double>(), sec["to"][1].as<double>()};
    if (!((x.to - x.from).norm() > 0)) c.fail(sec, "section '" + x.name + "' has zero length");
    for (const Section& other : s.sections)
      if (other.name == x.name) c.fail(sec["name"], "section '" + x.name + "' is defined twice");
    s.sections.push_back(x);
  }
  for (const YAML::Node& b : body["rigid_plates"]) {
    cfg::require_boundary(c, s.mesh, b, false);
    s.rigid_plates.push_back(b.as<std::string>());
  }
  const YAML::Node st = body["stabilisation"];
  s.stabilisation.pspg = st["pspg"].as<double>();
  s.stabilisation.undrained = st["undrained"].as<double>();
  s.stabilisation.nitsche = st["nitsche"].as<double>();
  const YAML::Node time = c.root()["time"];
  const std::string mode = time["mode"].as<std::string>();
  s.steady = mode == "steady";
  s.inertia = mode == "dynamic";
  s.theta = time["theta"].as<double>();
  if (s.inertia && !(m.solid_density > 0))
    c.fail(mat, "layer '" + s.name + "': a dynamic run needs material.density > 0",
           "set material.density, or time.mode: static (consolidation without inertia)");
  if (const YAML::Node man = body["manufactured"]) {
    if (!s.steady) c.fail(man, "the manufactured solution is stationary: it needs time.mode: steady");
    Manufactured mm;
    mm.displacement = cfg::vector_expression(c, man["displacement"], kXY);
    mm.velocity = cfg::vector_expression(c, man["fluid_velocity"], kXY);
    mm.pressure = c.expression(man["pressure"], kXY);
    s.manufactured = mm;
  }
  s.newton = cfg::newton_options(time, LineSearch::residual);
  s.linear = cfg::linear_solver_options(time);
  return s;
}

}  // namespace asperity::poro
