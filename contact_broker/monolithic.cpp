#include "contact_broker/monolithic.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>

#include "config/case_schema.hpp"
#include "config/run_dir.hpp"
#include "contact_broker/mortar.hpp"
#include "fem/linear_solver.hpp"
#include "fem/petsc.hpp"
#include "solid_solver/solid_case.hpp"

namespace asperity::contact {
namespace {

using solid::SolidField;

struct Body {
  std::unique_ptr<SolidField> field;
  std::string boundary;
  std::vector<int> nodes;  // surface nodes (mesh ids), interface order
  std::vector<std::array<int, 2>> segments;
};

Surface current_surface(const Body& b) {
  Surface s;
  auto x = b.field->interface_positions(b.boundary);
  for (size_t i = 0; i < b.nodes.size(); ++i) s.x.emplace_back(x[2 * i], x[2 * i + 1]);
  s.segments = b.segments;
  return s;
}

double norm(std::span<const double> v) {
  double s = 0;
  for (double x : v) s += x * x;
  return std::sqrt(s);
}

}  // namespace

int run_monolithic(const std::string& case_path, const std::vector<std::string>& overrides,
                   const std::string& out) {
  try {
    const auto t0 = std::chrono::steady_clock::now();
    cfg::CaseFile c = cfg::CaseFile::load(case_path, overrides, cfg::case_schema());
    YAML::Node pair;
    for (const YAML::Node& in : c.root()["interfaces"])
      if (in["type"].as<std::string>() == "contact") pair.reset(in);
    if (!pair) throw UserError("the case has no contact interface");
    Body bodies[2];
    for (int s = 0; s < 2; ++s) {
      std::string side = pair["between"][s].as<std::string>();
      std::string name = side.substr(0, side.find('.'));
      bodies[s].boundary = side.substr(side.find('.') + 1);
      for (const YAML::Node& b : c.root()["bodies"])
        if (b["name"].as<std::string>() == name) bodies[s].field = std::make_unique<SolidField>(solid::solid_setup_from_case(c, b));
      if (!bodies[s].field) throw UserError("no solid body '" + name + "'");
      auto im = bodies[s].field->interface_mesh(bodies[s].boundary);
      bodies[s].nodes = im.nodes;
      bodies[s].segments = im.segments;
    }
    Body& S = bodies[0];
    Body& Mb = bodies[1];
    const double search = pair["search_distance"].as<double>();
    double c_n = 0;
    if (pair["c_n"]) {
      c_n = pair["c_n"].as<double>();
    } else {  // as the broker: E of the softer body over the mean slave segment length
      double E = 1e300, len = 0;
      for (const YAML::Node& b : c.root()["bodies"]) E = std::min(E, b["material"]["E"].as<double>());
      Surface s0 = current_surface(S);
      for (const auto& seg : s0.segments) len += (s0.x[size_t(seg[1])] - s0.x[size_t(seg[0])]).norm();
      c_n = E / (len / double(s0.segments.size()));
    }
    const int ns = int(S.nodes.size());
    std::vector<double> lambda(size_t(ns), 0.0);
    std::vector<char> active(size_t(ns), 0);
    for (auto& b : bodies) b.field->initialize(0);
    const double t_end = c.root()["time"]["end"].as<double>(), dt = c.root()["time"]["step"].as<double>();
    const int steps = std::max(1, int(std::ceil(t_end / dt - 1e-9)));
    LinearSolver solver;
    std::vector<int> newton_steps;
    MortarCoupling mc;
    for (int step = 1; step <= steps; ++step) {
      const double t = step == steps ? t_end : step * dt;
      for (auto& b : bodies) b.field->begin_step(t);
      const int nA = S.field->n_free_dofs(), nB = Mb.field->n_free_dofs(), n = nA + nB + ns;
      double r0 = -1;
      int it = 0;
      for (;; ++it) {
        mc = mortar_coupling(current_surface(S), current_surface(Mb), search);
        std::vector<double> fs, fm;
        contact_forces(mc, lambda, fs, fm, int(Mb.nodes.size()));
        S.field->set_interface_forces(S.boundary, fs);
        Mb.field->set_interface_forces(Mb.boundary, fm);
        S.field->assemble(true);
        Mb.field->assemble(true);
        // Residual: both bodies, then the complementarity rows (gap on active, lambda elsewhere).
        std::vector<double> R(size_t(n), 0.0);
        auto RA = S.field->residual(), RB = Mb.field->residual();
        std::copy(RA.begin(), RA.end(), R.begin());
        std::copy(RB.begin(), RB.end(), R.begin() + nA);
        for (int j = 0; j < ns; ++j) R[size_t(nA + nB + j)] = active[size_t(j)] ? mc.gap[size_t(j)] : lambda[size_t(j)];
        const double rn = norm(R);
        if (r0 < 0) r0 = std::max(rn, 1e-300);
        if (it > 0 && rn <= 1e-10 * r0 + 1e-13) break;
        if (it >= 100) throw SolverError("monolithic contact Newton did not converge in 100 iterations at t = " + std::to_string(t));
        // Jacobian.
        std::vector<PetscInt> nnz(size_t(n), 0);
        Mat KA = S.field->jacobian(), KB = Mb.field->jacobian();
        for (int r = 0; r < nA + nB; ++r) {
          PetscInt nc;
          MatGetRow(r < nA ? KA : KB, r < nA ? r : r - nA, &nc, nullptr, nullptr);
          nnz[size_t(r)] = nc + 40;
          MatRestoreRow(r < nA ? KA : KB, r < nA ? r : r - nA, &nc, nullptr, nullptr);
        }
        for (int j = 0; j < ns; ++j) nnz[size_t(nA + nB + j)] = 2 * PetscInt(mc.Mt[size_t(j)].size() + mc.Dt[size_t(j)].size()) + 4;
        Mat J;
        ASP_PETSC(MatCreateSeqAIJ(PETSC_COMM_SELF, n, n, 0, nnz.data(), &J));
        ASP_PETSC(MatSetOption(J, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_FALSE));
        for (int r = 0; r < nA + nB; ++r) {
          Mat K = r < nA ? KA : KB;
          const PetscInt row = r < nA ? r : r - nA, off = r < nA ? 0 : nA;
          PetscInt nc;
          const PetscInt* cols;
          const PetscScalar* vals;
          MatGetRow(K, row, &nc, &cols, &vals);
          std::vector<PetscInt> gc(cols, cols + nc);
          for (auto& col : gc) col += off;
          PetscInt grow = r;
          MatSetValues(J, 1, &grow, nc, gc.data(), vals, ADD_VALUES);
          MatRestoreRow(K, row, &nc, &cols, &vals);
        }
        auto dof = [&](const Body& b, int surface_node, int comp) {
          return b.field->free_dof(b.nodes[size_t(surface_node)], comp);
        };
        for (int j = 0; j < ns; ++j) {
          const PetscInt lj = nA + nB + j;
          const Vec2& nj = mc.normal[size_t(j)];
          // d R / d lambda_j: slave +D_j n_j, master -M_jk n_j.
          for (int i = 0; i < 2; ++i) {
            int d = dof(S, j, i);
            if (d >= 0) {
              PetscInt rr = d;
              PetscScalar v = mc.D[size_t(j)] * nj[i];
              MatSetValues(J, 1, &rr, 1, &lj, &v, ADD_VALUES);
            }
            for (const auto& [k, m] : mc.M[size_t(j)]) {
              int e = dof(Mb, k, i);
              if (e < 0) continue;
              PetscInt rr = nA + e;
              PetscScalar v = -m * nj[i];
              MatSetValues(J, 1, &rr, 1, &lj, &v, ADD_VALUES);
            }
          }
          if (active[size_t(j)]) {  // d g_j / d u
            for (int i = 0; i < 2; ++i) {
              for (const auto& [l, v] : mc.Dt[size_t(j)]) {
                int d = dof(S, l, i);
                if (d < 0) continue;
                PetscInt cc = d;
                PetscScalar w = -v * nj[i];
                MatSetValues(J, 1, &lj, 1, &cc, &w, ADD_VALUES);
              }
              for (const auto& [k, v] : mc.Mt[size_t(j)]) {
                int e = dof(Mb, k, i);
                if (e < 0) continue;
                PetscInt cc = nA + e;
                PetscScalar w = v * nj[i];
                MatSetValues(J, 1, &lj, 1, &cc, &w, ADD_VALUES);
              }
            }
          } else {
            PetscScalar one = 1;
            MatSetValues(J, 1, &lj, 1, &lj, &one, ADD_VALUES);
          }
        }
        ASP_PETSC(MatAssemblyBegin(J, MAT_FINAL_ASSEMBLY));
        ASP_PETSC(MatAssemblyEnd(J, MAT_FINAL_ASSEMBLY));
        std::vector<double> rhs(static_cast<size_t>(n)), delta(static_cast<size_t>(n));
        for (int i = 0; i < n; ++i) rhs[size_t(i)] = -R[size_t(i)];
        LinearSolver step_solver;
        step_solver.solve(J, rhs, delta);
        MatDestroy(&J);
        S.field->update(std::span<const double>(delta.data(), size_t(nA)), 1.0);
        Mb.field->update(std::span<const double>(delta.data() + nA, size_t(nB)), 1.0);
        for (int j = 0; j < ns; ++j) lambda[size_t(j)] += delta[size_t(nA + nB + j)];
        // Primal-dual active set: active where lambda - c_n g > 0, with the new state's gaps.
        MortarCoupling after = mortar_coupling(current_surface(S), current_surface(Mb), search);
        for (int j = 0; j < ns; ++j)
          active[size_t(j)] = after.projected[size_t(j)] && lambda[size_t(j)] - c_n * after.gap[size_t(j)] > 0;
      }
      newton_steps.push_back(it);
      for (auto& b : bodies) b.field->accept_step();
      std::cout << "monolithic contact: step " << step << "/" << steps << " t = " << t << ", " << it
                << " Newton iterations, " << std::count(active.begin(), active.end(), 1) << " active\n";
    }
    RunDirectory dir(out);
    std::string csv = "x,y,lambda,active,weight\n";
    auto xs = S.field->interface_positions(S.boundary);
    double force = 0, peak = 0;
    for (int j = 0; j < ns; ++j) {
      char row[160];
      std::snprintf(row, sizeof row, "%.12g,%.12g,%.12g,%d,%.12g\n", xs[size_t(2 * j)], xs[size_t(2 * j + 1)],
                    lambda[size_t(j)], int(active[size_t(j)]), mc.D[size_t(j)]);
      csv += row;
      force += mc.D[size_t(j)] * lambda[size_t(j)];
      peak = std::max(peak, lambda[size_t(j)]);
    }
    dir.write_text("contact_" + pair["name"].as<std::string>() + ".csv", csv);
    nlohmann::json summary = {{"status", "ok"}, {"case", case_path}, {"solver", "contact_monolithic"},
                              {"steps", steps}, {"newton_iterations", newton_steps},
                              {"wall_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()}};
    summary["metrics"] = {{"touch_force", force}, {"touch_peak_pressure", peak},
                          {"touch_active_nodes", std::count(active.begin(), active.end(), 1)}};
    dir.write_summary(summary);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "contact_monolithic: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace asperity::contact
