#include "fluid_solver/fluid_case.hpp"

#include <cmath>

#include "config/case_values.hpp"
#include "fem/jet.hpp"
#include "fem/structured_mesh.hpp"

namespace asperity::fluid {
namespace {
const std::vector<std::string> kXY = {"x", "y"};
const std::vector<std::string> kXYT = {"x", "y", "t"};

// Node coordinates of one grid axis: uniform `cells`, or graded segments.
std::vector<double> axis_points(const cfg::CaseFile& c, const YAML::Node& grid, int axis) {
  const double x0 = c.number(grid["origin"][axis]), L = c.number(grid["size"][axis]);
  const char* key = axis == 0 ? "x" : "y";
  std::vector<double> xs;
  if (const YAML::Node seg = grid[key]) {
    if (grid["cells"]) c.fail(grid["cells"], "give either cells or x/y segments, not both");
    double start = x0;
    xs.push_back(x0);
    for (const YAML::Node& s : seg) {
      const double to = c.number(s["to"]);
      if (!(to > start))
        c.fail(s["to"], "segment end " + std::to_string(to) + " is not beyond its start " + std::to_string(start));
      for (double u : graded_points(s["cells"].as<int>(), c.number(s["grading"])))
        if (u > 0) xs.push_back(start + u * (to - start));
      start = to;
    }
    if (std::abs(start - (x0 + L)) > 1e-12 * L)
      c.fail(seg,
             std::string("the ") + key + " segments end at " + std::to_string(start) + ", the box at " +
                 std::to_string(x0 + L),
             "make the last segment's 'to' the box edge");
    xs.back() = x0 + L;
    return xs;
  }
  if (!grid["cells"]) c.fail(grid, std::string("the grid needs cells: [nx, ny] or ") + key + " segments");
  const int n = grid["cells"][axis].as<int>();
  for (int i = 0; i <= n; ++i) xs.push_back(x0 + L * i / n);
  return xs;
}

// Exact flow from expressions: gradient and Laplacian by second-order AD (Jet).
std::shared_ptr<const ExactFlow> exact_from_expressions(const cfg::CaseFile& c, const YAML::Node& man,
                                                        const kernels::Flow& flow) {
  const VectorExpression u = cfg::vector_expression(c, man["velocity"], kXY);
  const Expression p = c.expression(man["pressure"], kXY);
  auto jets = [u](const Vec2& x, Jet<2>* out) {
    Jet<2> v[2] = {Jet<2>::variable(x.x(), 0), Jet<2>::variable(x.y(), 1)};
    std::span<const Jet<2>> s(v, 2);
    for (int i = 0; i < 2; ++i) out[i] = u[size_t(i)].evaluate<Jet<2>>(s);
  };
  auto e = std::make_shared<ExactFlow>();
  e->u = [u](const Vec2& x) { return Vec2(u[0]({x.x(), x.y()}), u[1]({x.x(), x.y()})); };
  e->grad_u = [jets](const Vec2& x) {
    Jet<2> j[2];
    jets(x, j);
    Eigen::Matrix2d G;
    G.row(0) = j[0].g.transpose();
    G.row(1) = j[1].g.transpose();
    return G;
  };
  e->p = [p](const Vec2& x) { return p({x.x(), x.y()}); };
  const double rho = flow.rho, mu = flow.mu;
  e->force = [jets, p, rho, mu](const Vec2& x) {
    Jet<2> j[2];
    jets(x, j);
    Jet<2> v[2] = {Jet<2>::variable(x.x(), 0), Jet<2>::variable(x.y(), 1)};
    const Jet<2> pj = p.evaluate<Jet<2>>(std::span<const Jet<2>>(v, 2));
    Vec2 f;
    for (int i = 0; i < 2; ++i) f[i] = rho * (j[0].v * j[i].g[0] + j[1].v * j[i].g[1]) - mu * j[i].h.trace() + pj.g[i];
    return f;
  };
  // The forcing assumes div u = 0; check it on a few points of the box.
  for (double a : {0.13, 0.51, 0.87})
    for (double b : {0.21, 0.64}) {
      const Vec2 x(a, b);
      const Eigen::Matrix2d G = e->grad_u(x);
      if (std::abs(G.trace()) > 1e-9 * (G.norm() + 1e-30) && std::abs(G.trace()) > 1e-12)
        c.fail(man["velocity"],
               "the manufactured velocity is not divergence-free (div u = " + std::to_string(G.trace()) + " at (" +
                   std::to_string(a) + ", " + std::to_string(b) + "))",
               "derive it from a stream function psi: u = (d psi/dy, -d psi/dx)");
    }
  return e;
}
}  // namespace

FluidSetup fluid_setup_from_case(const cfg::CaseFile& c, const YAML::Node& body) {
  FluidSetup s;
  s.name = body["name"].as<std::string>();
  const YAML::Node grid = body["grid"];
  s.grid.xs = axis_points(c, grid, 0);
  s.grid.ys = axis_points(c, grid, 1);
  s.flow.mu = body["fluid"]["viscosity"].as<double>();
  s.flow.rho = body["fluid"]["density"].as<double>();
  const YAML::Node st = body["stabilisation"];
  s.stabilisation.convective = st["convective"].as<double>();
  s.stabilisation.divergence = st["divergence"].as<double>();
  s.stabilisation.pressure = st["pressure"].as<double>();
  s.stabilisation.grad_div = st["grad_div"].as<double>();
  s.stabilisation.ghost_viscous = st["ghost_viscous"].as<double>();
  s.stabilisation.ghost_full_below = st["ghost_full_below"].as<double>();
  s.stabilisation.nitsche = st["nitsche"].as<double>();
  s.stabilisation.nitsche_adjoint = st["nitsche_variant"].as<std::string>() == "symmetric" ? -1 : 1;
  s.stabilisation.nitsche_mean_penalty = st["nitsche_penalty"].as<std::string>() == "mean";
  const YAML::Node co = body["cut"];
  s.cut.order = co["order"].as<int>();
  s.cut.min_fraction = co["min_fraction"].as<double>();
  s.aggregate_fraction = co["aggregate_fraction"].as<double>();
  s.cut.island_fraction = co["island_fraction"].as<double>();
  s.cut.recut_tolerance = co["recut_tolerance"].as<double>();
  const YAML::Node time = c.root()["time"];
  s.steady = time["mode"].as<std::string>() != "dynamic";
  s.bdf2 = body["time_scheme"].as<std::string>() == "bdf2";
  // A dynamic run with a (stationary) manufactured solution starts at rest and approaches it:
  // its errors are those of the last step.
  if (const YAML::Node man = body["manufactured"]) s.exact = exact_from_expressions(c, man, s.flow);
  // Box sides.
  std::vector<std::string> given;
  for (const YAML::Node& bc : body["boundary_conditions"]) {
    const std::string side = bc["side"].as<std::string>(), type = bc["type"].as<std::string>();
    for (const std::string& g : given)
      if (g == side) c.fail(bc["side"], "side '" + side + "' has two conditions", "keep one per side");
    given.push_back(side);
    SideCondition sc;
    sc.side = side;
    sc.type = type == "velocity"   ? SideCondition::Type::velocity
              : type == "traction" ? SideCondition::Type::traction
                                   : SideCondition::Type::do_nothing;
    if (type == "do_nothing" && bc["value"]) c.fail(bc["value"], "a do_nothing side takes no value", "remove 'value'");
    const std::string comps = bc["components"].as<std::string>();
    if (comps != "all" && type != "velocity" && !(type == "traction" && comps == "normal"))
      c.fail(bc["components"], "'components: " + comps + "' applies to velocity sides (and normal to traction sides)");
    sc.components = comps == "normal"       ? SideCondition::Components::normal
                    : comps == "tangential" ? SideCondition::Components::tangential
                                            : SideCondition::Components::all;
    if (s.exact && sc.type != SideCondition::Type::do_nothing) {
      // Manufactured: the data follow from the exact solution.
      auto ex = s.exact;
      const double mu = s.flow.mu;
      const Vec2 n = side == "left"     ? Vec2(-1, 0)
                     : side == "right"  ? Vec2(1, 0)
                     : side == "bottom" ? Vec2(0, -1)
                                        : Vec2(0, 1);
      if (sc.type == SideCondition::Type::velocity) sc.value = [ex](const Vec2& x, double) { return ex->u(x); };
      else
        sc.value = [ex, mu, n](const Vec2& x, double) {
          const Eigen::Matrix2d G = ex->grad_u(x);
          return Vec2(-ex->p(x) * n + mu * (G + G.transpose()) * n);
        };
    } else if (sc.type != SideCondition::Type::do_nothing) {
      const VectorExpression v = bc["value"] ? cfg::vector_expression(c, bc["value"], kXYT) : VectorExpression{};
      const TimeCurve curve = cfg::curve_from_case(c, bc);
      sc.value = [v, curve](const Vec2& x, double t) -> Vec2 {  // a Vec2, not an Eigen expression of a temporary
        return curve(t) * Vec2(v[0]({x.x(), x.y(), t}), v[1]({x.x(), x.y(), t}));
      };
    }
    s.sides.push_back(sc);
  }
  for (const char* side : {"left", "right", "bottom", "top"}) {
    bool has = false;
    for (const std::string& g : given) has = has || g == side;
    if (has) continue;
    SideCondition wall{side, SideCondition::Type::velocity, [](const Vec2&, double) { return Vec2(0, 0); }};
    if (s.exact) {
      auto ex = s.exact;
      wall.value = [ex](const Vec2& x, double) { return ex->u(x); };
    }
    s.sides.push_back(wall);
  }
  // Embedded rigid bodies.
  for (const YAML::Node& e : body["embedded"]) {
    EmbeddedBody b;
    b.name = e["name"].as<std::string>();
    for (const EmbeddedBody& o : s.bodies)
      if (o.name == b.name) c.fail(e["name"], "embedded body '" + b.name + "' is defined twice");
    if (const YAML::Node ci = e["circle"]) {
      b.centre = {c.number(ci["centre"][0]), c.number(ci["centre"][1])};
      b.vertices = cut::circle_polygon(b.centre, c.number(ci["radius"]), ci["segments"].as<int>());
    } else {
      for (const YAML::Node& v : e["polygon"]) b.vertices.push_back({c.number(v[0]), c.number(v[1])});
      Vec2 m = Vec2::Zero();
      for (const Vec2& v : b.vertices) m += v;
      b.centre = m / double(b.vertices.size());
    }
    if (const YAML::Node mo = e["motion"]) {
      const Expression ox = c.expression(mo["offset"][0], {"t"}), oy = c.expression(mo["offset"][1], {"t"});
      const Expression an = c.expression(mo["angle"], {"t"});
      b.offset = [ox, oy](double t) { return Vec2(ox({t}), oy({t})); };
      b.angle = [an](double t) { return an({t}); };
    }
    b.beyond_box = e["beyond_box"].as<bool>();
    s.bodies.push_back(std::move(b));
  }
  // Solid boundaries wetted by this fluid (fsi interfaces): embedded bodies driven by the solid;
  // poro layers' boundaries (fpi): driven by the layer, with eq:w_fpi.
  for (const YAML::Node& in : c.root()["interfaces"]) {
    const std::string type = in["type"].as<std::string>();
    if (type != "fsi" && type != "fpi") continue;
    for (const YAML::Node& side : in["between"]) {
      const std::string sd = side.as<std::string>();
      if (sd.substr(0, sd.find('.')) != s.name) continue;
      EmbeddedBody b;
      b.name = sd.substr(sd.find('.') + 1);
      for (const EmbeddedBody& o : s.bodies)
        if (o.name == b.name)
          c.fail(side, "the fluid already has an embedded body '" + b.name + "'", "name the interface side differently");
      b.driven = true;  // vertices and velocities come from the solid or the layer
      b.beyond_box = in["beyond_box"].as<bool>();
      if (type == "fpi") {
        EmbeddedBody::Porous pb;
        pb.alpha_bj = in["alpha_bj"].as<double>();
        pb.saffman = in["saffman"].as<bool>();
        pb.robin = in["robin_resistance"].as<double>();
        pb.nitsche_tangential = in["nitsche_tangential"] ? in["nitsche_tangential"].as<double>() : s.stabilisation.nitsche;
        b.porous = pb;
      }
      s.bodies.push_back(std::move(b));
    }
  }
  s.newton = cfg::newton_options(time, LineSearch::residual);
  s.linear = cfg::linear_solver_options(time);
  return s;
}

}  // namespace asperity::fluid
