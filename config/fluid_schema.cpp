// The case-file schema of a fluid body: the background box and grid, the fluid, the conditions
// on the box sides, the embedded (cut) bodies, stabilisation and cut options.
#include "config/schema_helpers.hpp"

namespace asperity::cfg {
namespace {

SchemaPtr axis_segment_schema() {
  return object({required("to", number("m"), "end coordinate of the segment"),
                 required("cells", range(integer(), 1, 100000), "cells in the segment"),
                 with_default("grading", positive(""), "1", "ratio of the last to the first cell size in the segment")},
                "A piece of a grid axis; segments follow each other from the box origin.");
}

SchemaPtr grid_schema() {
  auto s = object({required("origin", vec2(number("m")), "lower-left corner of the fluid box"),
                   required("size", vec2(positive("m")), "box extent [Lx, Ly]"),
                   optional("cells", vec2(range(integer(), 1, 100000)), "uniform grid [nx, ny]"),
                   optional("x", list(axis_segment_schema(), 1), "graded x axis as segments (instead of cells)"),
                   optional("y", list(axis_segment_schema(), 1), "graded y axis as segments (instead of cells)")},
                  "The axis-aligned background grid the bodies cut. Either cells (uniform) or x and y segments "
                  "(local refinement: each axis a sequence of uniformly or geometrically graded pieces that "
                  "must end at the box edge). Sides: left, right, bottom, top.");
  return s;
}

SchemaPtr side_condition_schema() {
  return object({required("side", choice({"left", "right", "bottom", "top"}), "side of the box"),
                 required("type", choice({"velocity", "traction", "do_nothing"}),
                          "velocity: Dirichlet (strong); traction: prescribed (2 mu eps(u) - p I) n; "
                          "do_nothing: mu grad(u) n - p n = 0 (the usual outflow condition)"),
                 with_default("components", choice({"all", "normal", "tangential"}), "all",
                              "velocity sides: prescribe all components, only u.n (normal: with zero value a "
                              "slip wall) or only the tangential one (the normal traction is then free); "
                              "traction sides: normal = only the traction's normal part is prescribed and "
                              "the tangential velocity is zero (an inlet or outlet of fully developed flow)"),
                 optional("value", vec2(expression(kXYT, "m/s or Pa")),
                          "[vx, vy] or [tx, ty]; expressions of x, y, t (not for do_nothing; default: zero)"),
                 optional("curve", string(), "time curve multiplying the value")},
                "A condition on one side of the fluid box.");
}

SchemaPtr embedded_schema() {
  auto circle = object({required("centre", vec2(number("m")), "centre"), required("radius", positive("m"), "radius"),
                        with_default("segments", range(integer(), 8, 100000), "256",
                                     "polygon segments approximating the circle (vertices on it)")},
                       "A circle, approximated by a polygon.");
  auto motion = object(
      {with_default("offset", vec2(expression({"t"}, "m")), "[0, 0]", "translation of the body as a function of t"),
       with_default("angle", expression({"t"}, "rad"), "0", "rotation about the reference centre")},
      "Prescribed rigid motion; the body's velocity (Nitsche data) is its rigid velocity.");
  auto s = object({required("name", string(), "name of the body (forces are reported as <name>_fx, <name>_fy)"),
                   optional("circle", circle, "a circle"),
                   optional("polygon", list(vec2(number("m")), 3), "a closed polygon [[x, y], ...], vertices in order"),
                   optional("motion", motion, "prescribed rigid motion (default: at rest)"),
                   with_default("beyond_box", boolean(), "false",
                                "the body reaches beyond the fluid's box (the box ends at it): only its part "
                                "inside is wetted (else a vertex outside the box is an error)")},
                  "A rigid body embedded in the fluid box: its boundary cuts the background grid.");
  s->one_of = {"circle", "polygon"};
  s->one_of_required = true;
  return s;
}

SchemaPtr fluid_stabilisation_schema() {
  return object({with_default("convective", nonnegative(""), "0.01", "gamma_beta of the streamline CIP term"),
                 with_default("divergence", nonnegative(""), "0.05", "gamma_div of the divergence CIP term"),
                 with_default("pressure", nonnegative(""), "0.2",
                              "gamma_p of the pressure-gradient CIP term (0.2: docs/fluid.md, Schaefer-Turek study)"),
                 with_default("grad_div", nonnegative("Pa s"), "0",
                              "nu_gd of the grad-div term nu_gd (div u, div v), which also joins mu in the pressure "
                              "weight: for steady flows of water-like fluids (rho/mu >= 1e5) at rest or slow, where "
                              "the pressure CIP's weight h^3/mu drives spurious flow (docs/fluid.md); 0 = off"),
                 with_default("ghost_viscous", nonnegative(""), "0.05", "gamma_nu of the viscous ghost penalty"),
                 with_default("ghost_full_below", range(number(), 0.0, 1.0), "1",
                              "the ghost penalty acts fully on the faces of cut cells with less fluid than this "
                              "fraction and fades linearly to zero as a cell's fraction reaches 1, so that a body "
                              "edge entering a fluid cell switches nothing on (0.5 for moving bodies, docs/fluid.md); "
                              "1: full on the faces of every cut cell"),
                 with_default("nitsche", positive(""), "10", "1/gamma of the Nitsche penalty on embedded boundaries"),
                 with_default("nitsche_variant", choice({"skew", "symmetric"}), "skew",
                              "sign of the viscous adjoint term: skew (the paper's eq:w_fsi, stable for any "
                              "penalty) or symmetric (adjoint consistent, needs nitsche large enough)"),
                 with_default("nitsche_penalty", choice({"mean", "pointwise"}), "mean",
                              "where the Nitsche penalty acts: on the mean of u - g over a cut cell's boundary "
                              "pieces of each body (one constraint per cell, so a strong penalty cannot pin the "
                              "velocity of a cut cell to zero along a curve or past a corner) or at every quadrature "
                              "point; the symmetric variant always uses pointwise (its stability needs the penalty "
                              "on the whole trace; docs/fluid.md)")},
                "Face-oriented stabilisation and Nitsche parameters (docs/fluid.md).");
}

SchemaPtr cut_options_schema() {
  return object({with_default("order", range(integer(), 1, 6), "3", "Gauss points per direction of the cut-cell rule"),
                 with_default("min_fraction", range(number(), 0.0, 0.5), "1e-12",
                              "cells with a smaller fluid area fraction are treated as outside"),
                 with_default("aggregate_fraction", range(number(), 0.0, 0.05), "0",
                              "cut cells with less fluid use the polynomial of the neighbour their fluid "
                              "touches most (cell aggregation; 0.01 recommended for steady scenes, larger values lose "
                              "accuracy); 0: off (docs/fluid.md)"),
                 with_default("island_fraction", range(number(), 0.0, 1.0), "1e-3",
                              "fluid regions smaller than this share of the fluid area are dropped"),
                 with_default("recut_tolerance", nonnegative(""), "1e-10",
                              "re-cut only when a boundary vertex moved more than this times the smallest cell")},
                "Options of the geometry engine.");
}

}  // namespace

std::vector<Field> fluid_body_fields() {
  return {
      required("grid", grid_schema(), "background box and grid"),
      required("fluid",
               object({required("viscosity", positive("Pa s"), "dynamic viscosity mu"),
                       required("density", positive("kg/m^3"), "density rho")}),
               "the fluid"),
      with_default("boundary_conditions", list(side_condition_schema()), "[]",
                   "conditions on the box sides (a side without one is a no-slip wall)"),
      with_default("embedded", list(embedded_schema()), "[]", "rigid bodies cutting the grid"),
      with_default("stabilisation", fluid_stabilisation_schema(), "{}", "stabilisation parameters"),
      with_default("cut", cut_options_schema(), "{}", "geometry engine options"),
      with_default("time_scheme", choice({"bdf2", "backward_euler"}), "bdf2",
                   "time integration of dynamic runs (BDF2 starts with one backward Euler step)"),
      with_default("condition_estimate", boolean(), "false",
                   "report condition_number: the 2-norm condition number of the final Jacobian "
                   "(dense SVD: small grids only)"),
      optional("manufactured",
               object({required("velocity", vec2(expression(kXY, "m/s")), "exact divergence-free velocity"),
                       required("pressure", expression(kXY, "Pa"), "exact pressure")}),
               "a stationary manufactured solution: forcing and boundary data (velocity sides, embedded "
               "boundaries, traction sides) follow from it; errors reported (time.mode dynamic: the fluid "
               "starts at rest and approaches it; the errors of the last step)"),
  };
}

}  // namespace asperity::cfg
