#include "verification/contact_monolithic.hpp"

#include <chrono>
#include <cstdlib>
#include <cmath>
#include <fstream>
#include <iostream>

#include "config/case_schema.hpp"
#include "config/run_dir.hpp"
#include "contact_broker/mortar.hpp"
#include "fem/linear_solver.hpp"
#include "fem/petsc.hpp"
#include "config/contact_gap.hpp"
#include "verification/contact_bodies.hpp"

namespace asperity::contact {
namespace {

Surface current_surface(const ContactBody& b) {
  Surface s;
  const std::vector<double> x = b.positions();
  for (size_t i = 0; i < b.nodes().size(); ++i) s.x.emplace_back(x[2 * i], x[2 * i + 1]);
  s.segments = b.segments();
  return s;
}

double norm(std::span<const double> v) {
  double s = 0;
  for (double x : v) s += x * x;
  return std::sqrt(s);
}

// The two bodies and the contact interface of the scene, and the Newton over all of them. With a
// poro layer as the slave, the multipliers carry the pore-pressure offset and the layer's closed
// facets are impermeable, with the sets decided as the broker decides them (docs/wet-contact.md).
class MonolithicContact {
 public:
  MonolithicContact(const cfg::CaseFile& c) {
    for (const YAML::Node& in : c.root()["interfaces"])
      if (in["type"].as<std::string>() == "contact") pair_.reset(in);
    if (!pair_) throw UserError("the case has no contact interface");
    for (int s = 0; s < 2; ++s) {
      const std::string side = pair_["between"][s].as<std::string>();
      bodies_[s] = make_contact_body(c, side.substr(0, side.find('.')), side.substr(side.find('.') + 1));
    }
    if (master().has_pressure())
      throw UserError("the monolithic contact reference takes a poro layer as the slave (the first side) only");
    search_ = pair_["search_distance"].as<double>();
    c_n_ = cfg::contact_c_n(c, pair_);
    closing_ = cfg::contact_closing_gap(c, pair_);
    ns_ = int(slave().nodes().size());
    lambda_.assign(size_t(ns_), 0.0);
    offset_.assign(size_t(ns_), 0.0);
    active_.assign(size_t(ns_), 0);
    closed_.assign(size_t(ns_), 0);
    for (auto& b : bodies_) b->initialize(0);
  }

  // Solves the step to t; returns the Newton iterations.
  int solve_step(double t) {
    for (auto& b : bodies_) b->begin_step(t);
    std::array<double, 3> r0{-1, -1, -1};
    int it = 0;
    for (;; ++it) {
      mc_ = mortar_coupling(current_surface(slave()), current_surface(master()), search_);
      offset_ = pore_offset(pressures());
      const std::vector<double> R = residual();
      // Each body against its own first norm (a layer's rows are scaled, a solid's are forces),
      // or the other's if it starts (nearly) unloaded (Hertz's block); the complementarity rows
      // against the larger one: 1e-10 of it.
      const int nA = slave().n_free(), nB = master().n_free();
      const std::array<double, 3> r{norm({R.data(), size_t(nA)}), norm({R.data() + nA, size_t(nB)}),
                                    norm({R.data() + nA + nB, size_t(ns_)})};
      for (int k = 0; k < 3; ++k)
        if (r0[size_t(k)] < 0) r0[size_t(k)] = r[size_t(k)];
      const double larger = std::max(r0[0], r0[1]);
      auto own = [&](double first) { return first > 1e-6 * larger ? first : larger; };
      const bool small = r[0] <= 1e-10 * own(r0[0]) + 1e-13 && r[1] <= 1e-10 * own(r0[1]) + 1e-13 &&
                         r[2] <= 1e-10 * larger + 1e-13;
      if (it > 0 && small && !sets_changed_) break;
      if (it >= 100)
        throw SolverError("monolithic contact Newton did not converge in 100 iterations at t = " + std::to_string(t));
      newton_update(R);
      update_sets();
    }
    for (auto& b : bodies_) b->accept_step();
    return it;
  }

  int active_nodes() const { return int(std::count(active_.begin(), active_.end(), 1)); }

  // The assembled Jacobian against central differences of the residual, column by column, at
  // the current state and sets: the largest |difference| over the largest |entry| of its column.
  // The mortar operators, normals and the offset's weights are held at the state and the weighted
  // gaps move with their linearisation (Dt, Mt): what the Jacobian leaves out by design, their
  // change with the geometry (header), is left out of the differences too.
  double jacobian_fd_error(double h = 1e-6) {
    const int nA = slave().n_free(), nB = master().n_free(), n = nA + nB + ns_;
    const MortarCoupling base = mc_;
    const Surface s0 = current_surface(slave());
    const std::vector<double> xs0 = slave().positions(), xm0 = master().positions();
    auto evaluate = [&] {
      mc_ = base;
      const std::vector<double> xs = slave().positions(), xm = master().positions();
      for (int j = 0; j < ns_; ++j) {
        const Vec2& nj = base.normal[size_t(j)];
        double& g = mc_.gap[size_t(j)];
        for (const auto& [l, v] : base.Dt[size_t(j)])
          g -= v * (nj.x() * (xs[2 * size_t(l)] - xs0[2 * size_t(l)]) + nj.y() * (xs[2 * size_t(l) + 1] - xs0[2 * size_t(l) + 1]));
        for (const auto& [k, v] : base.Mt[size_t(j)])
          g += v * (nj.x() * (xm[2 * size_t(k)] - xm0[2 * size_t(k)]) + nj.y() * (xm[2 * size_t(k) + 1] - xm0[2 * size_t(k) + 1]));
      }
      offset_ = slave().has_pressure() ? pore_pressure_offset(s0, base.normal, pressures(), closed_)
                                       : std::vector<double>(size_t(ns_), 0.0);
      return residual();
    };
    evaluate();
    Mat J = jacobian();
    double worst = 0;
    std::vector<double> e(size_t(std::max(nA, nB)), 0.0);
    auto shift = [&](int k, double by) {
      if (k >= nA + nB) return void(lambda_[size_t(k - nA - nB)] += by);
      const bool a = k < nA;
      e[size_t(a ? k : k - nA)] = by;
      (a ? slave() : master()).update(std::span<const double>(e.data(), size_t(a ? nA : nB)));
      e[size_t(a ? k : k - nA)] = 0;
    };
    for (int k = 0; k < n; ++k) {
      shift(k, h);
      const std::vector<double> up = evaluate();
      shift(k, -2 * h);
      const std::vector<double> down = evaluate();
      shift(k, h);
      double col = 0, diff = 0;
      int at = -1;
      for (int r = 0; r < n; ++r) {
        PetscScalar v = 0;
        const PetscInt row = r, c = k;
        MatGetValues(J, 1, &row, 1, &c, &v);
        col = std::max(col, std::abs(v));
        const double d = std::abs((up[size_t(r)] - down[size_t(r)]) / (2 * h) - v);
        if (d > diff) diff = d, at = r;
      }
      if (col > 0 && diff / col > worst && std::getenv("ASPERITY_FD_TRACE"))  // where it differs most
        std::fprintf(stderr, "column %d row %d (of %d + %d + %d): %.3e of %.3e\n", k, at, nA, nB, ns_, diff, col);
      if (col > 0) worst = std::max(worst, diff / col);
    }
    MatDestroy(&J);
    mc_ = mortar_coupling(current_surface(slave()), current_surface(master()), search_);
    offset_ = pore_offset(pressures());
    residual();
    return worst;
  }

  // The monitors of the broker for this step (config/contact_monitors.hpp): force, pore offset
  // (mean over the active nodes), effective force, active nodes.
  std::vector<double> monitors() const {
    double force = 0, offset = 0, weight = 0, effective = 0;
    for (int j = 0; j < ns_; ++j) {
      force += mc_.D[size_t(j)] * lambda_[size_t(j)];
      effective += mc_.D[size_t(j)] * (lambda_[size_t(j)] - offset_[size_t(j)]);
      if (active_[size_t(j)]) offset += mc_.D[size_t(j)] * offset_[size_t(j)], weight += mc_.D[size_t(j)];
    }
    return {force, weight > 0 ? offset / weight : 0.0, effective, double(active_nodes())};
  }

  // OUT/contact_<interface>.csv in the broker's format, and the summary's metrics.
  void write_results(const RunDirectory& dir, nlohmann::json& summary) const {
    std::string csv = "x,y,lambda,active,weight,offset,gap,closed\n";
    const std::vector<double> xs = slave().positions();
    double peak = 0;
    for (int j = 0; j < ns_; ++j) {
      char row[240];
      const size_t k = size_t(j);
      std::snprintf(row, sizeof row, "%.12g,%.12g,%.12g,%d,%.12g,%.12g,%.12g,%d\n", xs[2 * k], xs[2 * k + 1],
                    lambda_[k], int(active_[k]), mc_.D[k], offset_[k], mc_.D[k] > 0 ? mc_.gap[k] / mc_.D[k] : 0.0,
                    int(closed_[k]));
      csv += row;
      peak = std::max(peak, lambda_[k]);
    }
    dir.write_text("contact_" + pair_["name"].as<std::string>() + ".csv", csv);
    const std::vector<double> m = monitors();
    summary["metrics"] = {{"touch_force", m[0]},          {"touch_peak_pressure", peak},
                          {"touch_active_nodes", m[3]},   {"touch_pore_offset", m[1]},
                          {"touch_effective_force", m[2]}};
  }

 private:
  ContactBody& slave() { return *bodies_[0]; }
  ContactBody& master() { return *bodies_[1]; }
  const ContactBody& slave() const { return *bodies_[0]; }
  const ContactBody& master() const { return *bodies_[1]; }

  std::vector<double> pressures() const {
    return slave().has_pressure() ? slave().pressures() : std::vector<double>(size_t(ns_), 0.0);
  }
  // f_n of eq:w_KKT on the closed set as it stands (as the broker: from the last update).
  std::vector<double> pore_offset(const std::vector<double>& p) const {
    if (!slave().has_pressure()) return std::vector<double>(size_t(ns_), 0.0);
    return pore_pressure_offset(current_surface(slave()), mc_.normal, p, closed_);
  }

  // Both bodies under the current contact forces (the layer with its closed facets), then the
  // complementarity rows (the gap on active nodes, lambda - f_n elsewhere).
  std::vector<double> residual() {
    std::vector<double> fs, fm, flags(closed_.size());
    contact_forces(mc_, lambda_, fs, fm, int(master().nodes().size()));
    for (int j = 0; j < ns_; ++j) flags[size_t(j)] = closed_[size_t(j)] ? 1.0 : 0.0;
    slave().set_forces(fs);
    slave().set_closed(flags);
    master().set_forces(fm);
    slave().assemble();
    master().assemble();
    const int nA = slave().n_free(), nB = master().n_free();
    std::vector<double> R(size_t(nA + nB + ns_), 0.0);
    auto RA = slave().residual(), RB = master().residual();
    std::copy(RA.begin(), RA.end(), R.begin());
    std::copy(RB.begin(), RB.end(), R.begin() + nA);
    for (int j = 0; j < ns_; ++j)
      R[size_t(nA + nB + j)] = active_[size_t(j)] ? mc_.gap[size_t(j)] : lambda_[size_t(j)] - offset_[size_t(j)];
    return R;
  }

  // The Jacobian: both bodies' tangents, the multipliers' columns (the rows their forces enter:
  // slave -D_j n_j, master M_jk n_j per unit multiplier), the rows of the gaps (active) or of
  // lambda - f_n (inactive; f_n is linear in the layer's pore pressure).
  Mat jacobian() {
    const int nA = slave().n_free(), nB = master().n_free(), n = nA + nB + ns_;
    std::vector<PetscInt> nnz(size_t(n), 0);
    Mat KA = slave().jacobian(), KB = master().jacobian();
    for (int r = 0; r < nA + nB; ++r) {
      PetscInt nc;
      MatGetRow(r < nA ? KA : KB, r < nA ? r : r - nA, &nc, nullptr, nullptr);
      nnz[size_t(r)] = nc + 40;
      MatRestoreRow(r < nA ? KA : KB, r < nA ? r : r - nA, &nc, nullptr, nullptr);
    }
    for (int j = 0; j < ns_; ++j)
      nnz[size_t(nA + nB + j)] = 4 * PetscInt(mc_.Mt[size_t(j)].size() + mc_.Dt[size_t(j)].size()) + 4 + 2 * ns_;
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
    auto add = [&](PetscInt r, PetscInt c, PetscScalar v) { MatSetValues(J, 1, &r, 1, &c, &v, ADD_VALUES); };
    for (int j = 0; j < ns_; ++j) {
      const PetscInt lj = nA + nB + j;
      const Vec2& nj = mc_.normal[size_t(j)];
      for (int i = 0; i < 2; ++i) {
        for (const auto& [row, w] : slave().force_rows(j, i)) add(row, lj, -w * mc_.D[size_t(j)] * nj[i]);
        for (const auto& [k, m] : mc_.M[size_t(j)])
          for (const auto& [row, w] : master().force_rows(k, i)) add(nA + row, lj, w * m * nj[i]);
      }
      if (!active_[size_t(j)]) continue;
      for (int i = 0; i < 2; ++i) {  // d g_j / d u
        for (const auto& [l, v] : mc_.Dt[size_t(j)])
          for (const auto& [col, w] : slave().position_cols(l, i)) add(lj, col, -v * nj[i] * w);
        for (const auto& [k, v] : mc_.Mt[size_t(j)])
          for (const auto& [col, w] : master().position_cols(k, i)) add(lj, nA + col, v * nj[i] * w);
      }
    }
    // The inactive rows: lambda_j - f_n,j(p), f_n linear in the pore pressure (column k: the
    // offset of a unit pressure at node k).
    for (int j = 0; j < ns_; ++j)
      if (!active_[size_t(j)]) add(nA + nB + j, nA + nB + j, 1.0);
    std::vector<double> unit(size_t(ns_), 0.0);
    for (int k = 0; k < ns_ && slave().has_pressure(); ++k) {
      unit[size_t(k)] = 1;
      const std::vector<double> column = pore_offset(unit);
      unit[size_t(k)] = 0;
      for (int j = 0; j < ns_; ++j)
        if (!active_[size_t(j)] && column[size_t(j)] != 0)
          for (const auto& [col, w] : slave().pressure_cols(k)) add(nA + nB + j, col, -column[size_t(j)] * w);
    }
    ASP_PETSC(MatAssemblyBegin(J, MAT_FINAL_ASSEMBLY));
    ASP_PETSC(MatAssemblyEnd(J, MAT_FINAL_ASSEMBLY));
    return J;
  }

  void newton_update(const std::vector<double>& R) {
    const int nA = slave().n_free(), nB = master().n_free(), n = nA + nB + ns_;
    Mat J = jacobian();
    std::vector<double> rhs(static_cast<size_t>(n)), delta(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) rhs[size_t(i)] = -R[size_t(i)];
    LinearSolver step_solver;
    step_solver.solve(J, rhs, delta);
    MatDestroy(&J);
    slave().update(std::span<const double>(delta.data(), size_t(nA)));
    master().update(std::span<const double>(delta.data() + nA, size_t(nB)));
    for (int j = 0; j < ns_; ++j) lambda_[size_t(j)] += delta[size_t(nA + nB + j)];
  }

  // Primal-dual active set, as the broker: active where lambda - f_n - c_n g > 0 with the new
  // state's gaps; closed where active or nearer than the closing gap.
  void update_sets() {
    mc_ = mortar_coupling(current_surface(slave()), current_surface(master()), search_);
    const std::vector<double> f = pore_offset(pressures());
    sets_changed_ = false;
    for (int j = 0; j < ns_; ++j) {
      const size_t k = size_t(j);
      const char a = mc_.projected[k] && lambda_[k] - f[k] - c_n_ * mc_.gap[k] > 0;
      const char cl = a || (mc_.projected[k] && mc_.D[k] > 0 && mc_.gap[k] / mc_.D[k] < closing_);
      sets_changed_ = sets_changed_ || a != active_[k] || cl != closed_[k];
      active_[k] = a;
      closed_[k] = cl;
    }
  }

  YAML::Node pair_;
  std::unique_ptr<ContactBody> bodies_[2];
  double search_ = 0, c_n_ = 0, closing_ = 0;
  int ns_ = 0;
  bool sets_changed_ = true;
  std::vector<double> lambda_, offset_;
  std::vector<char> active_, closed_;
  MortarCoupling mc_;
};

}  // namespace

namespace {
// The step end times: the case's steps, or the t_end column of a partitioned run's
// coupling_windows.csv (so that its cut-back windows are stepped alike).
std::vector<double> step_times(const cfg::CaseFile& c, const std::string& windows_csv) {
  std::vector<double> times;
  if (windows_csv.empty()) {
    const double t_end = c.root()["time"]["end"].as<double>(), dt = c.root()["time"]["step"].as<double>();
    const int steps = std::max(1, int(std::ceil(t_end / dt - 1e-9)));
    for (int step = 1; step <= steps; ++step) times.push_back(step == steps ? t_end : step * dt);
    return times;
  }
  std::ifstream in(windows_csv);
  std::string line;
  if (!in || !std::getline(in, line)) throw UserError("cannot read the windows file '" + windows_csv + "'");
  int column = 0;
  for (size_t at = 0, k = 0;; ++k) {
    const size_t comma = line.find(',', at);
    if (line.substr(at, comma - at) == "t_end") {
      column = int(k);
      break;
    }
    if (comma == std::string::npos)
      throw UserError("'" + windows_csv + "' has no t_end column (a run's coupling_windows.csv has one)");
    at = comma + 1;
  }
  while (std::getline(in, line)) {
    size_t at = 0;
    for (int k = 0; k < column && at != std::string::npos; ++k)
      if ((at = line.find(',', at)) != std::string::npos) ++at;
    if (at == std::string::npos) throw UserError("'" + windows_csv + "': a row without a t_end value: " + line);
    times.push_back(std::stod(line.substr(at)));
  }
  return times;
}
}  // namespace

int run_monolithic(const std::string& case_path, const std::vector<std::string>& overrides, const std::string& out,
                   const std::string& windows_csv, double check_jacobian) {
  try {
    const auto t0 = std::chrono::steady_clock::now();
    const cfg::CaseFile c = cfg::CaseFile::load(case_path, overrides, cfg::case_schema());
    MonolithicContact scene(c);
    const std::vector<double> times = step_times(c, windows_csv);
    const int steps = int(times.size());
    std::vector<int> newton_steps;
    std::string series = "t,touch_force,touch_pore_offset,touch_effective_force,touch_active_nodes\n";
    const auto loop0 = std::chrono::steady_clock::now();  // the steps alone, for side-by-side timing
    for (int step = 1; step <= steps; ++step) {
      const double t = times[size_t(step - 1)];
      newton_steps.push_back(scene.solve_step(t));
      const std::vector<double> m = scene.monitors();
      char row[200];
      std::snprintf(row, sizeof row, "%.12g,%.12g,%.12g,%.12g,%g\n", t, m[0], m[1], m[2], m[3]);
      series += row;
      if (check_jacobian > 0 && step == 1) {
        const double err = scene.jacobian_fd_error();
        std::cout << "monolithic contact: Jacobian against central differences after step 1: " << err
                  << " of the largest entry per column (bound " << check_jacobian << ")\n";
        if (!(err <= check_jacobian)) throw SolverError("the monolithic Jacobian differs from the finite differences");
      }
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
    dir.write_text("contact_monitors.csv", series);  // per step, the broker's monitor names
    dir.write_summary(summary);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "contact_monolithic: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace asperity::contact
