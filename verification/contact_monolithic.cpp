#include "verification/contact_monolithic.hpp"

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

// The two bodies and the contact interface of the scene, and the Newton over all of them.
class MonolithicContact {
 public:
  MonolithicContact(const cfg::CaseFile& c) {
    for (const YAML::Node& in : c.root()["interfaces"])
      if (in["type"].as<std::string>() == "contact") pair_.reset(in);
    if (!pair_) throw UserError("the case has no contact interface");
    for (int s = 0; s < 2; ++s) {
      const std::string side = pair_["between"][s].as<std::string>();
      const std::string name = side.substr(0, side.find('.'));
      bodies_[s].boundary = side.substr(side.find('.') + 1);
      for (const YAML::Node& b : c.root()["bodies"])
        if (b["name"].as<std::string>() == name)
          bodies_[s].field = std::make_unique<SolidField>(solid::solid_setup_from_case(c, b));
      if (!bodies_[s].field) throw UserError("no solid body '" + name + "'");
      auto im = bodies_[s].field->interface_mesh(bodies_[s].boundary);
      bodies_[s].nodes = im.nodes;
      bodies_[s].segments = im.segments;
    }
    search_ = pair_["search_distance"].as<double>();
    c_n_ = pair_["c_n"] ? pair_["c_n"].as<double>() : default_c_n(c);
    ns_ = int(slave().nodes.size());
    lambda_.assign(size_t(ns_), 0.0);
    active_.assign(size_t(ns_), 0);
    for (auto& b : bodies_) b.field->initialize(0);
  }

  // Solves the step to t; returns the Newton iterations.
  int solve_step(double t) {
    for (auto& b : bodies_) b.field->begin_step(t);
    double r0 = -1;
    int it = 0;
    for (;; ++it) {
      mc_ = mortar_coupling(current_surface(slave()), current_surface(master()), search_);
      const std::vector<double> R = residual();
      const double rn = norm(R);
      if (r0 < 0) r0 = std::max(rn, 1e-300);
      if (it > 0 && rn <= 1e-10 * r0 + 1e-13) break;
      if (it >= 100)
        throw SolverError("monolithic contact Newton did not converge in 100 iterations at t = " + std::to_string(t));
      newton_update(R);
      update_active_set();
    }
    for (auto& b : bodies_) b.field->accept_step();
    return it;
  }

  int active_nodes() const { return int(std::count(active_.begin(), active_.end(), 1)); }
  // OUT/contact_<interface>.csv in the broker's format, and the summary's metrics.
  void write_results(const RunDirectory& dir, nlohmann::json& summary) const {
    std::string csv = "x,y,lambda,active,weight\n";
    auto xs = slave().field->interface_positions(slave().boundary);
    double force = 0, peak = 0;
    for (int j = 0; j < ns_; ++j) {
      char row[160];
      std::snprintf(row, sizeof row, "%.12g,%.12g,%.12g,%d,%.12g\n", xs[size_t(2 * j)], xs[size_t(2 * j + 1)],
                    lambda_[size_t(j)], int(active_[size_t(j)]), mc_.D[size_t(j)]);
      csv += row;
      force += mc_.D[size_t(j)] * lambda_[size_t(j)];
      peak = std::max(peak, lambda_[size_t(j)]);
    }
    dir.write_text("contact_" + pair_["name"].as<std::string>() + ".csv", csv);
    summary["metrics"] = {
        {"touch_force", force}, {"touch_peak_pressure", peak}, {"touch_active_nodes", active_nodes()}};
  }

 private:
  Body& slave() { return bodies_[0]; }
  Body& master() { return bodies_[1]; }
  const Body& slave() const { return bodies_[0]; }
  int n_a() const { return slave().field->n_free_dofs(); }
  int n_b() const { return bodies_[1].field->n_free_dofs(); }

  // As the broker: E of the softer body over the mean slave segment length.
  double default_c_n(const cfg::CaseFile& c) const {
    double E = 1e300, len = 0;
    for (const YAML::Node& b : c.root()["bodies"]) E = std::min(E, b["material"]["E"].as<double>());
    const Surface s0 = current_surface(slave());
    for (const auto& seg : s0.segments) len += (s0.x[size_t(seg[1])] - s0.x[size_t(seg[0])]).norm();
    return E / (len / double(s0.segments.size()));
  }

  // Both bodies under the current contact forces, then the complementarity rows (the gap on
  // active nodes, lambda elsewhere).
  std::vector<double> residual() {
    std::vector<double> fs, fm;
    contact_forces(mc_, lambda_, fs, fm, int(master().nodes.size()));
    slave().field->set_interface_forces(slave().boundary, fs);
    master().field->set_interface_forces(master().boundary, fm);
    slave().field->assemble(true);
    master().field->assemble(true);
    const int nA = n_a(), nB = n_b();
    std::vector<double> R(size_t(nA + nB + ns_), 0.0);
    auto RA = slave().field->residual(), RB = master().field->residual();
    std::copy(RA.begin(), RA.end(), R.begin());
    std::copy(RB.begin(), RB.end(), R.begin() + nA);
    for (int j = 0; j < ns_; ++j) R[size_t(nA + nB + j)] = active_[size_t(j)] ? mc_.gap[size_t(j)] : lambda_[size_t(j)];
    return R;
  }

  // The Jacobian: both bodies' tangents, the multipliers' columns (slave +D_j n_j, master
  // -M_jk n_j) and the rows of the gaps (active) or of lambda (inactive).
  Mat jacobian() {
    const int nA = n_a(), nB = n_b(), n = nA + nB + ns_;
    std::vector<PetscInt> nnz(size_t(n), 0);
    Mat KA = slave().field->jacobian(), KB = master().field->jacobian();
    for (int r = 0; r < nA + nB; ++r) {
      PetscInt nc;
      MatGetRow(r < nA ? KA : KB, r < nA ? r : r - nA, &nc, nullptr, nullptr);
      nnz[size_t(r)] = nc + 40;
      MatRestoreRow(r < nA ? KA : KB, r < nA ? r : r - nA, &nc, nullptr, nullptr);
    }
    for (int j = 0; j < ns_; ++j)
      nnz[size_t(nA + nB + j)] = 2 * PetscInt(mc_.Mt[size_t(j)].size() + mc_.Dt[size_t(j)].size()) + 4;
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
    auto add = [&](PetscInt r, PetscInt c, PetscScalar v) { MatSetValues(J, 1, &r, 1, &c, &v, ADD_VALUES); };
    for (int j = 0; j < ns_; ++j) {
      const PetscInt lj = nA + nB + j;
      const Vec2& nj = mc_.normal[size_t(j)];
      for (int i = 0; i < 2; ++i) {
        if (const int d = dof(slave(), j, i); d >= 0) add(d, lj, mc_.D[size_t(j)] * nj[i]);
        for (const auto& [k, m] : mc_.M[size_t(j)])
          if (const int e = dof(master(), k, i); e >= 0) add(nA + e, lj, -m * nj[i]);
      }
      if (!active_[size_t(j)]) {
        add(lj, lj, 1.0);
        continue;
      }
      for (int i = 0; i < 2; ++i) {  // d g_j / d u
        for (const auto& [l, v] : mc_.Dt[size_t(j)])
          if (const int d = dof(slave(), l, i); d >= 0) add(lj, d, -v * nj[i]);
        for (const auto& [k, v] : mc_.Mt[size_t(j)])
          if (const int e = dof(master(), k, i); e >= 0) add(lj, nA + e, v * nj[i]);
      }
    }
    ASP_PETSC(MatAssemblyBegin(J, MAT_FINAL_ASSEMBLY));
    ASP_PETSC(MatAssemblyEnd(J, MAT_FINAL_ASSEMBLY));
    return J;
  }

  void newton_update(const std::vector<double>& R) {
    const int nA = n_a(), nB = n_b(), n = nA + nB + ns_;
    Mat J = jacobian();
    std::vector<double> rhs(static_cast<size_t>(n)), delta(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) rhs[size_t(i)] = -R[size_t(i)];
    LinearSolver step_solver;
    step_solver.solve(J, rhs, delta);
    MatDestroy(&J);
    slave().field->update(std::span<const double>(delta.data(), size_t(nA)), 1.0);
    master().field->update(std::span<const double>(delta.data() + nA, size_t(nB)), 1.0);
    for (int j = 0; j < ns_; ++j) lambda_[size_t(j)] += delta[size_t(nA + nB + j)];
  }

  // Primal-dual active set: active where lambda - c_n g > 0, with the new state's gaps.
  void update_active_set() {
    const MortarCoupling after = mortar_coupling(current_surface(slave()), current_surface(master()), search_);
    for (int j = 0; j < ns_; ++j)
      active_[size_t(j)] = after.projected[size_t(j)] && lambda_[size_t(j)] - c_n_ * after.gap[size_t(j)] > 0;
  }

  YAML::Node pair_;
  Body bodies_[2];
  double search_ = 0, c_n_ = 0;
  int ns_ = 0;
  std::vector<double> lambda_;
  std::vector<char> active_;
  MortarCoupling mc_;
};

}  // namespace

int run_monolithic(const std::string& case_path, const std::vector<std::string>& overrides, const std::string& out) {
  try {
    const auto t0 = std::chrono::steady_clock::now();
    const cfg::CaseFile c = cfg::CaseFile::load(case_path, overrides, cfg::case_schema());
    MonolithicContact scene(c);
    const double t_end = c.root()["time"]["end"].as<double>(), dt = c.root()["time"]["step"].as<double>();
    const int steps = std::max(1, int(std::ceil(t_end / dt - 1e-9)));
    std::vector<int> newton_steps;
    const auto loop0 = std::chrono::steady_clock::now();  // the steps alone, for side-by-side timing
    for (int step = 1; step <= steps; ++step) {
      const double t = step == steps ? t_end : step * dt;
      newton_steps.push_back(scene.solve_step(t));
      std::cout << "monolithic contact: step " << step << "/" << steps << " t = " << t << ", " << newton_steps.back()
                << " Newton iterations, " << scene.active_nodes() << " active\n";
    }
    const double steps_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - loop0).count();
    RunDirectory dir(out);
    nlohmann::json summary = {{"status", "ok"},
                              {"case", case_path},
                              {"solver", "contact_monolithic"},
                              {"steps", steps},
                              {"newton_iterations", newton_steps},
                              {"wall_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()},
                              {"steps_s", steps_s}};
    scene.write_results(dir, summary);
    dir.write_summary(summary);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "contact_monolithic: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace asperity::contact
