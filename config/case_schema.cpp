#include "config/case_schema.hpp"

#include "config/hosts_schema.hpp"
#include "config/schema_helpers.hpp"

namespace asperity::cfg {
namespace {

SchemaPtr curve_schema() {
  auto s = object(
      {optional("expression", expression({"t"}), "value as an expression of time t"),
       optional("table", list(list(number(), 2, 2), 1), "rows [t, value], interpolated linearly, constant outside")},
      "A time curve multiplies a load or prescribed value.");
  s->one_of = {"expression", "table"};
  s->one_of_required = true;
  return s;
}

SchemaPtr newton_schema() {
  return object(
      {with_default("max_iterations", range(integer(), 1, 1000), "25",
                    "Newton iterations per step before the step fails"),
       with_default("rtol", positive(""), "1e-10", "convergence: residual norm relative to the first of the step"),
       with_default("atol", positive("N"), "1e-12", "convergence: absolute residual norm"),
       with_default("stol", nonnegative(""), "1e-12",
                    "convergence: Newton correction below stol times the solution norm "
                    "(the residual's round-off floor of stiff materials)"),
       with_default("line_search", choice({"auto", "watchdog", "residual", "none"}), "auto",
                    "how a Newton step is shortened: residual = backtrack until the "
                    "residual norm falls; watchdog = full steps even where the residual "
                    "rises, while it then falls fast, else back and backtrack "
                    "(slender solids); none = full steps; every mode "
                    "shortens steps into inadmissible states. auto = watchdog for "
                    "solids, residual for fluid and poro"),
       with_default("reuse_jacobian_below", range(number(), 0, 1), "0.01",
                    "chord steps: once a Newton step lowered the residual norm below "
                    "this fraction of the one before, the next steps reuse its Jacobian "
                    "and factorisation while each lowers the residual at least 10 times "
                    "(a residual and a back-substitution instead of a tangent and a "
                    "factorisation); 0 = a fresh Jacobian every step")},
      "Nonlinear solver of each step.");
}

SchemaPtr linear_solver_schema() {
  return object({with_default("method", choice({"direct", "gmres", "cg"}), "direct",
                              "direct = MUMPS LU; gmres/cg = preconditioned Krylov"),
                 with_default("preconditioner", choice({"gamg", "hypre", "ilu", "jacobi"}), "gamg",
                              "preconditioner for Krylov methods"),
                 with_default("rtol", positive(""), "1e-10", "Krylov relative tolerance"),
                 with_default("ilu_levels", range(integer(), 0, 10), "0",
                              "fill levels of the ILU preconditioner (the fluid's saddle point needs about 3)"),
                 with_default("restart", range(integer(), 5, 2000), "30", "GMRES restart length")},
                "Linear solver of each Newton iteration.");
}

SchemaPtr time_schema() {
  return object({with_default("mode", choice({"static", "dynamic", "steady"}), "static",
                              "static: quasi-static load steps (poro: consolidation without inertia); "
                              "dynamic: inertia and one-step-theta; steady: no time derivatives at all (the "
                              "stationary problem of each load step)"),
                 with_default("end", positive("s"), "1", "end time (static: pseudo-time of the load curves)"),
                 with_default("step", positive("s"), "1",
                              "time step (static: load step), the first one if "
                              "step_growth > 1"),
                 with_default("step_growth", range(number(), 1.0, 10.0), "1",
                              "each step is this factor longer than the one before (up to max_step)"),
                 optional("max_step", positive("s"), "longest step when step_growth > 1"),
                 with_default("hit", list(positive("s")), "[]",
                              "times the stepping lands on exactly (steps shortened), e.g. where results are "
                              "compared"),
                 with_default("theta", range(number(), 0.0, 1.0, true), "1",
                              "one-step-theta parameter: 1 = backward Euler, 0.5 = trapezoidal rule"),
                 with_default("max_cutbacks", range(integer(), 0, 20), "4",
                              "a step whose Newton solve fails is retried as two half steps, at most this "
                              "many times in a row"),
                 with_default("newton", newton_schema(), "{}", "Newton options"),
                 with_default("linear_solver", linear_solver_schema(), "{}", "linear solver options")},
                "Time stepping.");
}

SchemaPtr mesh_schema() {
  auto s = object({optional("file", string(), "Gmsh .msh 4.1 file (ASCII, quadrilaterals), relative to the case"),
                   optional("rectangle",
                            object({required("origin", vec2(number("m")), "lower-left corner [x, y]"),
                                    required("size", vec2(positive("m")), "width and height [w, h]")}),
                            "a generated rectangle"),
                   optional("quadrilateral", list(vec2(number("m")), 4, 4),
                            "a generated quadrilateral: corners counter-clockwise from the logical bottom-left"),
                   optional("cells", vec2(range(integer(), 1, 100000)), "cells [nx, ny] of a generated mesh"),
                   with_default("grading", vec2(positive("")), "[1, 1]",
                                "ratio of last to first cell size along x and y (generated meshes)"),
                   with_default("boundaries",
                                list(object({required("name", string(), "the new boundary's name"),
                                             required("of", list(string(), 1), "boundaries it is part of"),
                                             required("from", vec2(number("m")), "a corner of the box [x, y]"),
                                             required("to", vec2(number("m")), "the opposite corner [x, y]")},
                                            "The facets of `of` whose midpoints lie in the box from-to (its "
                                            "edges included): a part of a boundary with a name of its own.")),
                                "[]", "named parts of boundaries (an interface on part of a side)")},
                  "The body's mesh: a file or a generated structured mesh (boundaries bottom, right, top, "
                  "left, and outline = all four; corner points bottom_left, bottom_right, top_right, top_left).");
  s->one_of = {"file", "rectangle", "quadrilateral"};
  s->one_of_required = true;
  return s;
}

SchemaPtr solid_material_schema() {
  return object({with_default("model", choice({"neo_hookean", "saint_venant_kirchhoff"}), "neo_hookean",
                              "neo_hookean: the paper's law psi = c (tr C - 3) + c/beta (J^(-2 beta) - 1)"),
                 required("E", positive("Pa"), "Young's modulus"),
                 required("nu", range(number(), -1.0, 0.5, true, true), "Poisson's ratio"),
                 with_default("density", nonnegative("kg/m^3"), "0", "reference density (needed for dynamic runs)")},
                "Hyperelastic material.");
}

SchemaPtr solid_bc_schema() {
  return object({required("boundary", string(), "name of a mesh boundary (or a node set)"),
                 required("type", choice({"displacement", "traction", "force"}),
                          "displacement (Dirichlet), traction (nominal, per reference length) or force "
                          "(a total force spread uniformly over the boundary's reference length)"),
                 with_default("components", choice({"all", "x", "y", "normal"}), "all",
                              "which components a displacement condition fixes"),
                 required("value", list(expression(kXYT), 1, 2),
                          "[vx, vy] for all/traction/force, [v] for x, y or normal; expressions of x, y "
                          "(reference position) and t"),
                 optional("curve", string(), "name of a time curve multiplying the value")},
                "A boundary condition.");
}

std::vector<Field> solid_body_fields() {
  return {
      required("mesh", mesh_schema(), "the mesh"),
      required("material", solid_material_schema(), "material law and parameters"),
      with_default("kinematics", choice({"plane_strain", "plane_stress"}), "plane_strain",
                   "2D assumption (quantities are per unit depth)"),
      with_default("element", choice({"q1", "fbar"}), "q1",
                   "q1: standard displacement element; fbar: locking-free F-bar element for "
                   "nearly incompressible materials"),
      with_default("quadrature", range(integer(), 1, 6), "2", "Gauss points per direction"),
      with_default("time_scheme", choice({"theta", "bdf2"}), "theta",
                   "dynamic runs: theta = one-step-theta with time.theta (0.5: the trapezoidal rule, "
                   "which keeps the modes a step cannot resolve undamped); bdf2 = second-order BDF, "
                   "which damps them (coupled to a BDF2 fluid: both sides the same scheme)"),
      with_default("boundary_conditions", list(solid_bc_schema()), "[]", "boundary conditions"),
      optional("body_force",
               object({required("value", vec2(expression(kXYT, "N/m^3")), "force per unit reference volume [bx, by]"),
                       optional("curve", string(), "time curve multiplying the value")}),
               "a volume force"),
      optional("initial",
               object({optional("displacement", vec2(expression(kXY, "m")), "initial displacement"),
                       optional("velocity", vec2(expression(kXY, "m/s")), "initial velocity")}),
               "initial state (default: at rest, undeformed)"),
      optional("manufactured",
               object({required("displacement", vec2(expression(kXY, "m")),
                                "exact static displacement [ux, uy]; its body force is derived "
                                "exactly and L2/H1 errors are reported")}),
               "a manufactured solution for verification"),
  };
}

SchemaPtr poro_material_schema() {
  return object(
      {required("E", positive("Pa"), "Young's modulus of the skeleton's Neo-Hookean part (ex1:strainenergysp)"),
       required("nu", range(number(), -1.0, 0.5, true, true),
                "Poisson's ratio of the skeleton (0: the beta -> 0 limit)"),
       with_default("c_tilde", nonnegative("Pa"), "0", "c~ of the c~ (tr C - 3)^alpha term"),
       with_default("alpha", range(integer(), 2, 20), "2",
                    "exponent alpha of that term (even, >= 2: stress-free reference, stiffening in compression)"),
       required("kappa", positive("Pa"), "kappa^P of psi_vol (volume change of the solid phase)"),
       required("eta", nonnegative("Pa"),
                "eta^P of psi_pen, the penalty that keeps the porosity positive (0 switches it off)"),
       required("porosity", range(number(), 0.0, 1.0, true, true), "initial porosity phi0"),
       required("permeability", positive("m^2"), "initial material permeability K0"),
       with_default("permeability_model", choice({"kozeny_carman", "constant"}), "kozeny_carman",
                    "kozeny_carman: eq:kozcar; constant: K = K0"),
       with_default("density", nonnegative("kg/m^3"), "0",
                    "density of the solid phase (dynamic runs: mixture inertia (1 - phi0) rho)")},
      "Poroelastic material of the roughness layer (paper section 3.3 and eq:kozcar).");
}

SchemaPtr poro_bc_schema() {
  return object(
      {required("boundary", string(), "name of a mesh boundary (or a node set for displacement)"),
       required("type", choice({"displacement", "traction", "force", "fluid_velocity", "fluid_pressure", "no_outflow"}),
                "displacement, traction, force: skeleton / mixture as for solids; fluid_velocity: "
                "prescribed fluid velocity (normal: the Darcy normal velocity of eq:porof_bcs); "
                "fluid_pressure: prescribed pore pressure p (traction -p n on the fluid); "
                "no_outflow: impermeable wall moving with the skeleton, (v - v_s) . n = 0 by the "
                "Nitsche terms of eq:w_contact_f. Unlisted boundaries are drained (p = 0) and "
                "traction-free"),
       with_default("components", choice({"all", "x", "y", "normal"}), "all",
                    "which components a displacement or fluid_velocity condition fixes"),
       with_default("value", list(expression(kXYT), 0, 2), "[]",
                    "[vx, vy] for all/traction/force, [v] for x, y, normal and fluid_pressure; "
                    "none for no_outflow; expressions of x, y (reference position) and t"),
       optional("curve", string(), "name of a time curve multiplying the value")},
      "A boundary condition of a poro layer.");
}

std::vector<Field> poro_body_fields() {
  auto section =
      object({required("name", string(), "section name (leak-rate monitors refer to it)"),
              required("from", vec2(number("m")), "start point (reference configuration)"),
              required("to", vec2(number("m")), "end point; flow to the right of from -> to counts positive")},
             "A straight cross-section for the leak rate eq:leakrate.");
  auto stab =
      object({with_default("pspg", range(number(), 0.0, 2.0, true, true), "0.5",
                           "delta of the Darcy-residual pressure stabilisation (tau = delta k / mu); stable "
                           "for 0 < delta < 2"),
              with_default("undrained", nonnegative(""), "1",
                           "factor of tau_u = h^2 / (4 M_d) of the undrained-limit pressure stabilisation "
                           "(rate form; vanishes in steady states; 0 switches it off)"),
              with_default("nitsche", positive(""), "10", "no-outflow penalty 1/gamma_P = nitsche mu phi0 h / K0")},
             "Stabilisation of the equal-order element (docs/poro.md).");
  auto reference =
      object({required("type", choice({"terzaghi", "mandel", "layer_leak"}),
                       "terzaghi: 1D consolidation under a sudden load (pressure along the column and top "
                       "settlement); mandel: centre pressure of Mandel's problem (quarter model, centre at "
                       "the lower-left corner of the mesh); layer_leak: stationary leak rate against the 1D "
                       "reduction of docs/poro.md"),
              optional("load", positive("Pa"), "terzaghi: the applied total stress"),
              optional("force", positive("N/m"),
                       "mandel: the force on the plate per unit depth (quarter model: half the total)"),
              optional("section", string(), "layer_leak: the section whose leak rate is compared"),
              optional("stress_boundary", string(), "layer_leak: boundary with the squeezing traction"),
              optional("inlet", string(), "layer_leak: boundary with the inlet pressure"),
              optional("outlet", string(), "layer_leak: boundary with the outlet pressure"),
              optional("length", positive("m"),
                       "layer_leak: length of the squeezed part between inlet and outlet (default: the mesh's)"),
              required("times", list(nonnegative("s"), 1), "comparison times (make them step times with time.hit)")},
             "An analytic or reduced reference solution the run is compared with; the errors go to "
             "metrics (docs/poro.md lists them).");
  return {
      required("mesh", mesh_schema(), "the layer's mesh"),
      required("material", poro_material_schema(), "poroelastic material"),
      required("fluid",
               object({required("viscosity", positive("Pa s"), "dynamic viscosity mu"),
                       with_default("density", nonnegative("kg/m^3"), "1000", "density rho^f")}),
               "the fluid in the pores"),
      with_default("quadrature", range(integer(), 2, 6), "2", "Gauss points per direction"),
      with_default("boundary_conditions", list(poro_bc_schema()), "[]", "boundary conditions"),
      with_default("sections", list(section), "[]", "cross-sections for leak rates"),
      with_default("rigid_plates", list(string()), "[]",
                   "boundaries whose nodes share one vertical displacement (a rigid frictionless "
                   "plate; load it with a force condition)"),
      with_default("stabilisation", stab, "{}", "stabilisation parameters"),
      optional("manufactured",
               object({required("displacement", vec2(expression(kXY, "m")), "exact skeleton displacement"),
                       required("fluid_velocity", vec2(expression(kXY, "m/s")), "exact fluid velocity"),
                       required("pressure", expression(kXY, "Pa"), "exact pore pressure")}),
               "a stationary manufactured solution (time.mode steady): sources are derived exactly, "
               "errors of d, v, p reported"),
      optional("reference", reference, "a reference solution to compare with"),
  };
}

SchemaPtr body_schema() {
  auto s = object({required("name", string(), "unique name of the body")}, "A body of the scene, chosen by its type.");
  s->discriminator = "type";
  s->variants["solid"] = solid_body_fields();
  s->variants["poro"] = poro_body_fields();
  s->variants["fluid"] = fluid_body_fields();
  return s;
}

SchemaPtr interface_schema() {
  return object(
      {required("name", string(), "interface name"),
       required("type", choice({"contact", "tied", "fsi", "fpi"}),
                "contact: frictionless contact resolved by the contact broker; tied: matching "
                "nodes glued (poro layer on its solid); fsi: a solid boundary wetted by the fluid "
                "(between: [fluid.NAME, solid.boundary]; NAME becomes an embedded body of the fluid "
                "driven by the solid); fpi: a poro layer's boundary wetted by the fluid "
                "(between: [fluid.NAME, layer.boundary]; eq:w_fpi with Beavers-Joseph)"),
       required("between", list(string(), 2, 2),
                "the two sides as body.boundary (e.g. [layer.top, stamp.bottom]); for contact the "
                "first is the slave side, where the Lagrange multiplier lives"),
       optional("c_n", positive("Pa/m"),
                "contact: complementarity constant of eq:w_KKT (default: the smaller Young's "
                "modulus of the two bodies over the mean slave segment length)"),
       with_default("search_distance", positive("m"), "0.1", "contact: surfaces farther apart are not paired"),
       optional("closing_gap", positive("m"),
                "contact: where the surfaces are closer than this (or in contact) the fluid has no film: "
                "the broker carries the layer's pore pressure there (f_n of eq:w_KKT), the layer is "
                "impermeable and the fluid's outline is closed (docs/wet-contact.md; default: 2e-2 of "
                "the mean slave segment length)"),
       with_default("alpha_bj", positive(""), "1",
                    "fpi: the Beavers-Joseph constant of eq: bjcoeff, kappa = sqrt(K) / (alpha_bj mu) with K "
                    "the layer's current material permeability"),
       with_default("robin_resistance", number("Pa s/m"), "0",
                    "fpi: Robin weight beta of the layer's pore-pressure condition, p + beta w.n = p_f + beta "
                    "(u - v_s).n (w the seepage, u the fluid velocity; the fixed point is unchanged). 0: the "
                    "Dirichlet-Neumann split. Thin films over a permeable layer need beta of the film's "
                    "resistance ~ mu L^2 / h^3 (docs/wet-contact.md)"),
       with_default("saffman", boolean(), "false",
                    "fpi: drop the seepage from the tangential condition eq:fpi_bj (Saffman 1971)"),
       with_default("beyond_box", boolean(), "false",
                    "fsi, fpi: the body reaches beyond the fluid's box, which ends at it (a wall); only its "
                    "part inside the box is wetted (else an outline leaving the box is an error)"),
       optional("robin_stiffness", positive("Pa/m"),
                "tied: the side that reads the force adds a spring of this stiffness per area towards "
                "its last coupling iterate (a Robin condition, zero once the iterates agree): for a "
                "body held only by the tie (a floating stamp on a layer) and to make the iteration "
                "contract; about the neighbour's stiffness per area, e.g. E / thickness of a layer"),
       optional("nitsche_tangential", positive(""),
                "fpi: 1/gamma_t of the Beavers-Joseph terms (default: the fluid's stabilisation.nitsche)")},
      "An interface between two bodies of the scene.");
}

SchemaPtr participants_schema() {
  return map_of(
      object({optional("executable", string(),
                       "program playing this participant: a name in build/bin, or a path (default: the scene's "
                       "solver for a body, contact_broker for `contact`)"),
              with_default("args", list(string()), "[]", "extra arguments"),
              optional("host", string(), "the host it runs on (a name in `hosts`; default: the orchestrator's)")},
             "Which program plays a participant (to swap in another implementation), and where."));
}

SchemaPtr monitor_schema() {
  return object({required("name", string(), "name of the time series and of its final-value metric"),
                 required("type", choice({"point", "energy", "momentum", "reaction", "leak_rate", "force", "pressure_difference"}),
                          "point: a nodal value at the node nearest to `point` (fluid: the value at the "
                          "point); energy: kinetic + strain energy of the body; momentum: a solid's linear momentum "
                          "(its rate is the inertial force, e.g. in a force balance); reaction: total reaction "
                          "force on a boundary; leak_rate: eq:leakrate through a section of a poro layer "
                          "(m^2/s per unit depth); force: force of the fluid on an embedded body (`boundary` "
                          "names it); pressure_difference: fluid p(point) - p(to)"),
                 required("body", string(), "the body monitored"),
                 optional("point", vec2(number("m")), "reference position (type point)"),
                 optional("boundary", string(), "boundary (type reaction)"),
                 optional("section", string(), "section of a poro layer (type leak_rate)"),
                 optional("to", vec2(number("m")), "second point (type pressure_difference)"),
                 with_default("quantity",
                              choice({"displacement", "velocity", "position", "pressure", "fluid_velocity", "porosity",
                                      "seepage"}),
                              "displacement",
                              "nodal quantity (type point); velocity is the skeleton's for poro layers; "
                              "pressure, fluid_velocity, porosity, seepage (phi (v - v_s)) only for poro layers"),
                 with_default("component", choice({"x", "y", "magnitude"}), "y", "component"),
                 with_default("scale", expression({}), "1", "factor applied to the value (e.g. 1/load)"),
                 optional("unit", string(),
                          "unit of the value on plot axes (default: from type and quantity, with the scale "
                          "named when one is applied)")},
                "A monitored quantity, written to monitors.csv every step.");
}

SchemaPtr metric_schema() {
  return object(
      {required("name", string(), "metric name in summary.json"),
       required("type",
                choice({"final", "max", "min", "max_abs", "amplitude", "period", "relative_drift", "relative_error",
                        "at_time", "at_times", "first_time", "max_of", "expression", "roughness", "spread",
                        "median_spread", "max_abs_expression"}),
                "final/max/min/max_abs (largest |value|)/amplitude of a monitor; period: mean period from upward zero "
                "crossings about the mean; relative_drift: max |m(t) - m(0)| / |m(0)|; "
                "relative_error: |value - reference| / |reference| of a metric or monitor; "
                "at_time: a monitor's value at `time` (linear interpolation); at_times: a list, a monitor's or a "
                "case curve's values at `times`; first_time: the first time a monitor is `below` or `above` a level "
                "(linear interpolation between samples; NaN if never); max_of: the largest "
                "of this run's metrics matching the pattern `of` (a * wildcard); expression: `of` is "
                "an expression of the metrics defined before it and the parameters; roughness: the "
                "largest second difference of a monitor over its range (spikes in a smooth history); "
                "spread: max / min over the metrics matching `of` (a * wildcard, e.g. "
                "'shift*_vel_l2_error', over study variants); median_spread: the largest factor "
                "between one of them and their median; max_abs_expression: the largest |value| over the run of "
                "`of`, an expression of the monitors (rate_NAME: a monitor's backward difference in time), "
                "the case's curves, the parameters and t at each sample time (e.g. a force balance), "
                "divided by |reference| if given"),
       required("of", string(), "monitor (or, for relative_error, metric; for spreads a pattern) it is computed from"),
       optional("reference", expression({}), "reference value (relative_error; max_abs_expression: the scale)"),
       optional("time", number("s"), "time of an at_time metric"),
       optional("times", list(number("s")), "times of an at_times metric"),
       optional("below", number(""), "first_time: the level the monitor falls below"),
       optional("above", number(""), "first_time: the level the monitor rises above"),
       optional("from", number("s"), "monitor metrics: use only the history from this time on")},
      "A derived metric.");
}

SchemaPtr study_schema() {
  return object({optional("refinement",
                          object({required("cells", list(vec2(range(integer(), 1, 100000)), 2),
                                           "meshes [nx, ny] from coarse to fine, for every generated mesh")}),
                          "mesh refinement study: errors per level and observed rates (needs a "
                          "manufactured solution)"),
                 optional("variants",
                          list(object({required("name", string(), "prefix of the variant's metrics"),
                                       required("set", map_of(any()), "overrides key.path: value, as with --set")})),
                          "extra runs with overrides; each metric m of variant v is reported as v_m")},
                "Studies run inside one invocation.");
}

SchemaPtr output_schema() {
  return object(
      {with_default("every", range(integer(), 0, 1e9), "1", "write fields every n steps (0 = only the final state)"),
       with_default("checkpoint_every", range(integer(), 0, 1e9), "100",
                    "coupled runs: write the restart state every n windows and after the last "
                    "one (0 = only after the last; `orchestrator run --restart-from`)")},
      "Field output (HDF5 + XDMF).");
}

SchemaPtr plot_schema() {
  return object(
      {required("name", string(), "file name of the picture in plots/ (NAME.png, or NAME_tT.png per time)"),
       required("type", choice({"metrics_xy", "fields"}),
                "metrics_xy: one list metric over another (e.g. a leak per load level); fields: a body's "
                "nodal fields on its deformed mesh at given times"),
       optional("x", string(), "metrics_xy: the list metric on the horizontal axis"),
       optional("y", string(), "metrics_xy: the list metric on the vertical axis"),
       optional("xlabel", string(), "axis label (default: the metric's name)"),
       optional("ylabel", string(), "axis label (default: the metric's name)"),
       optional("body", string(), "fields: the body"),
       optional("fields", list(string()), "fields: nodal fields of the body's output (e.g. pressure, porosity)"),
       optional("times", list(number("s")), "fields: times (the last output at or before each)"),
       with_default("stretch", positive(""), "1", "fields: vertical stretch of the picture (thin layers)"),
       with_default("log_y", boolean(), "false", "metrics_xy: logarithmic vertical axis")},
      "A plot the run's post-processing draws into plots/.");
}

SchemaPtr coupling_schema() {
  auto mesh = object({required("name", string(), "interface mesh name"),
                      required("owner", string(), "participant that defines its nodes"),
                      with_default("dim", range(integer(), 1, 3), "2", "spatial dimension"),
                      optional("interface", string(),
                               "a case interface: body participants use their side of it (the "
                               "owner's side defines the nodes)")});
  auto data = object({required("name", string(), "data set name"), required("mesh", string(), "mesh it lives on"),
                      with_default("components", range(integer(), 1, 9), "1", "values per node"),
                      required("from", string(), "the participant that writes it"),
                      required("to", list(string(), 1), "the participants that read it"),
                      optional("quantity",
                               choice({"displacement", "position", "velocity", "force", "fluid_force", "seepage",
                                       "porosity", "permeability", "pressure", "active", "multiplier", "compliance"}),
                               "meaning for field solvers: displacement, velocity, position, "
                               "force; poro layers also fluid_force, active (contact flags from the "
                               "broker), seepage, porosity, permeability, pressure; the broker: "
                               "multiplier, active; a solid to the broker: compliance (its "
                               "interface's linearised response, (n components)^2 values: the "
                               "broker's interface Newton, docs/contact.md) (default: the name)")});
  auto measure = object({required("data", string(), "measured data set"),
                         optional("relative", positive(""), "converged when |change| <= relative |value|"),
                         optional("absolute", positive(""), "converged when |change| <= absolute")},
                        "A convergence measure: the change of a data set between the input readers "
                        "used and the new output. All measures must hold.");
  auto accel = object(
      {with_default("type", choice({"none", "constant", "aitken", "iqn-ils", "iqn-imvj"}), "iqn-ils",
                    "acceleration of implicit schemes (iqn-imvj: keeps an inverse Jacobian across windows, "
                    "docs/coupling.md)"),
       with_default("initial_relaxation", range(number(), 0.0, 1.0, true), "0.1",
                    "constant factor; first factor of Aitken; IQN-ILS's first step"),
       with_default("reuse", range(integer(), 0, 1000), "8", "IQN-ILS: past windows whose secants are kept"),
       with_default("filter", nonnegative(""), "1e-4", "IQN-ILS QR2 filter threshold"),
       with_default("max_columns", range(integer(), 1, 100000), "100", "IQN-ILS: most secant columns kept"),
       with_default("drop_reused_above", nonnegative(""), "0",
                    "IQN-ILS: when an iteration's residual grows more than this factor over the "
                    "one before, the columns reused from earlier windows misled the step: they "
                    "are dropped and the window goes on with its own secants; 0 = never"),
       with_default("data", list(string()), "[]",
                    "accelerated data; empty: serial = what the first participant reads, parallel = all"),
       with_default("scaling", choice({"none", "value"}), "value", "per-data-set scaling by the RMS of its values"),
       with_default("on_topology_change", choice({"drop_all", "drop_spanning"}), "drop_all",
                    "when a participant reports a topology change (contact active set): drop every "
                    "stored secant, or only the one spanning the change (secants of the old active "
                    "set can then extrapolate to forces the solids cannot carry)")});
  return object(
      {required("participants", list(string(), 2), "participant names"),
       with_default("scheme",
                    choice({"serial-explicit", "parallel-explicit", "serial-implicit", "parallel-implicit", "multi"}),
                    "serial-implicit", "coupling scheme (multi = parallel-implicit, 3+ participants)"),
       optional("first", string(), "serial schemes: who solves first"),
       optional("controller", string(), "parallel schemes: who accelerates (default: the last participant)"),
       required("window", positive("s"), "time window size"),
       optional("start", nonnegative("s"),
                "time of the first window (default 0; `orchestrator run --restart-from` sets it to the "
                "checkpoint's time)"),
       optional("end", positive("s"), "end time (default: time.end)"),
       with_default("min_iterations", range(integer(), 1, 100000), "1", "iterations at least per window"),
       with_default("max_iterations", range(integer(), 1, 100000), "50", "iterations at most per window"),
       with_default("allow_unconverged", boolean(), "false", "go on after max_iterations instead of stopping the run"),
       with_default("divergence_factor", positive(""), "1e8", "a window whose residual grows by this factor diverged"),
       with_default("cutback_on_divergence", boolean(), "false",
                    "restart a diverged window at half size instead of stopping"),
       with_default("cutback_on_max_iterations", boolean(), "false",
                    "restart a window not converged after max_iterations at half size, with a fresh "
                    "quasi-Newton history, instead of stopping (before allow_unconverged applies)"),
       with_default("max_cutbacks", range(integer(), 0, 50), "4", "cut-backs at most per window"),
       with_default("iterate_backtracks", range(integer(), 0, 50), "0",
                    "a participant that cannot solve an iterate after the window's first gets it "
                    "moved halfway back to the last iterate all solved, at most this many times at "
                    "each window size, before the window is cut back"),
       with_default("extrapolation", range(integer(), 0, 1), "0",
                    "first iterate of a window: 0 the last window's values, 1 extrapolated linearly "
                    "from the last two windows"),
       with_default("peer_timeout", positive("s"), "600", "silence of an awaited peer that ends the run"),
       required("meshes", list(mesh, 1), "interface meshes"),
       required("data", list(data, 1), "exchanged data"),
       with_default("convergence", list(measure), "[]", "convergence measures (implicit schemes)"),
       with_default("acceleration", accel, "{}", "acceleration")},
      "Coupling of the participants (coupling_lib). All participants read this same section.");
}

Schema build() {
  auto s = object({optional("name", string(), "case name (default: the file name)"),
                   with_default("description", string(), "\"\"", "what the case shows"),
                   with_default("parameters", map_of(any()), "{}",
                                "named numbers (or expressions of the parameters above) usable in any number "
                                "or expression of the case"),
                   with_default("curves", map_of(curve_schema()), "{}", "named time curves"),
                   with_default("time", time_schema(), "{}", "time stepping"),
                   with_default("bodies", list(body_schema()), "[]", "the bodies of the scene"),
                   with_default("interfaces", list(interface_schema()), "[]", "interfaces between bodies"),
                   optional("coupling", coupling_schema(), "coupling of participants"),
                   with_default("participants", participants_schema(), "{}",
                                "programs of the participants (default: derived from the scene)"),
                   optional("hosts", hosts_schema(), "hosts of a run across machines (or `run --hosts FILE`)"),
                   with_default("monitors", list(monitor_schema()), "[]", "monitored time series"),
                   with_default("metrics", list(metric_schema()), "[]", "derived metrics"),
                   with_default("study", study_schema(), "{}", "refinement and variant studies"),
                   with_default("plots", list(plot_schema()), "[]", "extra plots of the results"),
                   with_default("output", output_schema(), "{}", "field output")},
                  "A case describes one scene. Numbers may be written as expressions of `parameters`; SI "
                  "units throughout; 2D quantities are per unit depth.");
  return *s;
}

}  // namespace

const Schema& case_schema() {
  static const Schema s = build();
  return s;
}

}  // namespace asperity::cfg
