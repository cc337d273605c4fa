#include "verification/fpi_monolithic.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>

#include "config/case_schema.hpp"
#include "config/run_dir.hpp"
#include "fem/linear_solver.hpp"
#include "fem/petsc.hpp"
#include "fluid_solver/fluid_case.hpp"
#include "fluid_solver/fluid_field.hpp"
#include "poro_solver/poro_case.hpp"
#include "poro_solver/poro_field.hpp"

namespace asperity::fpi {
namespace {

using fluid::FluidField;
using poro::PoroField;
using Vec2 = Eigen::Vector2d;

double norm(std::span<const double> v) {
  double s = 0;
  for (double x : v) s += x * x;
  return std::sqrt(s);
}

YAML::Node body_named(const cfg::CaseFile& c, const std::string& name) {
  for (const YAML::Node& b : c.root()["bodies"])
    if (b["name"].as<std::string>() == name) return b;
  throw UserError("the case has no body '" + name + "'");
}

// The order of the interface nodes along the layer's boundary, as the fluid's coupling adapter
// builds it from the interface mesh (an open chain starts at its end, a loop at node 0).
std::vector<int> boundary_loop(const InterfaceMesh& m) {
  const int n = int(m.nodes.size());
  std::vector<std::vector<int>> next(static_cast<size_t>(n));
  for (const auto& s : m.segments) {
    next[size_t(s[0])].push_back(s[1]);
    next[size_t(s[1])].push_back(s[0]);
  }
  int start = 0;
  for (int i = 0; i < n; ++i)
    if (next[size_t(i)].size() == 1) start = i;
  std::vector<int> loop{start};
  std::vector<char> seen(size_t(n), 0);
  seen[size_t(start)] = 1;
  while (true) {
    int nxt = -1;
    for (int k : next[size_t(loop.back())])
      if (!seen[size_t(k)]) nxt = k;
    if (nxt < 0) break;
    seen[size_t(nxt)] = 1;
    loop.push_back(nxt);
  }
  if (int(loop.size()) != n) throw UserError("the layer's fpi boundary is not one connected curve");
  return loop;
}

// Both fields, the data between them, and the Newton over all their unknowns.
class MonolithicFpi {
 public:
  explicit MonolithicFpi(const cfg::CaseFile& c) {
    YAML::Node fpi;
    int count = 0;
    for (const YAML::Node& in : c.root()["interfaces"])
      if (in["type"].as<std::string>() == "fpi") ++count, fpi.reset(in);
    if (count != 1) throw UserError("the monolithic reference takes one fpi interface (the case has " +
                                    std::to_string(count) + ")");
    const std::string side0 = fpi["between"][0].as<std::string>(), side1 = fpi["between"][1].as<std::string>();
    const std::string fluid_name = side0.substr(0, side0.find('.')), layer_name = side1.substr(0, side1.find('.'));
    body_name_ = side0.substr(side0.find('.') + 1);
    layer_name_ = layer_name;
    boundary_ = side1.substr(side1.find('.') + 1);
    if (c.root()["bodies"].size() != 2) throw UserError("the monolithic reference takes one fluid and one layer");
    poro_ = std::make_unique<PoroField>(poro::poro_setup_from_case(c, body_named(c, layer_name)));
    fluid::FluidSetup fs = fluid::fluid_setup_from_case(c, body_named(c, fluid_name));
    for (size_t b = 0; b < fs.bodies.size(); ++b)
      if (fs.bodies[b].name == body_name_) body_ = int(b);
    if (body_ < 0) throw UserError("the fluid has no embedded body '" + body_name_ + "' for the fpi interface");
    fluid_ = std::make_unique<FluidField>(std::move(fs));
    const InterfaceMesh im = poro_->interface_mesh(boundary_);
    nodes_ = im.nodes;
    loop_ = boundary_loop(im);
  }

  void initialize(double t0) {
    poro_->initialize(t0);
    reference_ = positions();
    to_fluid();
    fluid_->initialize(t0);
  }

  // One step to t: both fields prepared, then Newton on [fluid; layer]. Returns the residual
  // norms of each block before every iteration.
  std::vector<std::array<double, 2>> solve_step(double t) {
    to_fluid();
    poro_->begin_step(t);
    fluid_->prepare_step(t);
    std::vector<std::array<double, 2>> history;
    double rf0 = 0, rp0 = 0;
    for (int it = 0; it <= kMaxIterations; ++it) {
      to_fluid();
      fluid_->assemble(true);
      to_poro();
      poro_->assemble(true);
      const std::vector<double> rf(fluid_->residual().begin(), fluid_->residual().end());
      const std::vector<double> rp(poro_->residual().begin(), poro_->residual().end());
      history.push_back({norm(rf), norm(rp)});
      if (it == 0) rf0 = std::max(norm(rf), 1e-300), rp0 = std::max(norm(rp), 1e-300);
      const bool small = norm(rf) <= kRtol * rf0 && norm(rp) <= kRtol * rp0;
      if (small || (it >= 2 && last_step_ <= kStepFloor)) {
        fluid_->accept_step();
        poro_->accept_step();
        return history;
      }
      if (it == kMaxIterations) break;
      newton_step(rf, rp);
    }
    throw SolverError("the monolithic Newton did not converge in " + std::to_string(kMaxIterations) +
                      " iterations at t = " + std::to_string(t));
  }

  // The case's monitors this reference evaluates (fluid point velocity or pressure, the layer's
  // leak rate, unscaled); the others are listed as skipped.
  nlohmann::json monitors(const cfg::CaseFile& c, std::vector<std::string>& skipped) const {
    nlohmann::json m = nlohmann::json::object();
    for (const YAML::Node& mon : c.root()["monitors"]) {
      const std::string name = mon["name"].as<std::string>(), type = mon["type"].as<std::string>();
      const std::string scale = mon["scale"] ? mon["scale"].as<std::string>() : "1";
      const std::string body = mon["body"].as<std::string>();
      if (scale != "1") {
        skipped.push_back(name);
        continue;
      }
      if (type == "leak_rate") {
        m[name] = poro_->leak_rate(mon["section"].as<std::string>());
      } else if (type == "point" && body != layer_name_) {
        const Vec2 x(mon["point"][0].as<double>(), mon["point"][1].as<double>());
        const std::string q = mon["quantity"].as<std::string>(), comp = mon["component"].as<std::string>();
        if (q == "pressure") {
          m[name] = fluid_->pressure(x);
        } else if (q == "velocity") {
          const Vec2 u = fluid_->velocity(x);
          m[name] = comp == "x" ? u.x() : comp == "y" ? u.y() : u.norm();
        } else {
          skipped.push_back(name);
        }
      } else {
        skipped.push_back(name);
      }
    }
    return m;
  }

  void check_jacobian() { check_jacobian_ = true; }
  const nlohmann::json& jacobian_check() const { return jacobian_check_; }
  long unknowns() const { return long(fluid_->n_free_dofs()) + poro_->n_free_dofs(); }

 private:
  static constexpr int kMaxIterations = 30;
  static constexpr double kRtol = 1e-12, kStepFloor = 1e-14;

  std::vector<Vec2> positions() const {
    std::vector<Vec2> x;
    for (int k : loop_) {
      const int n = nodes_[size_t(k)];
      x.push_back(poro_->mesh().nodes[size_t(n)] + poro_->nodal_displacement(n));
    }
    return x;
  }

  // The layer's data on the fluid's embedded boundary, per vertex along the loop.
  void to_fluid() {
    const std::vector<Vec2> x = positions();
    if (!reference_.empty())
      for (size_t k = 0; k < x.size(); ++k)
        if ((x[k] - reference_[k]).norm() > 1e-12 * (1 + reference_[k].norm())) {
          char what[200];
          std::snprintf(what, sizeof what, "the layer's fpi boundary moved by %.3g at (%.6g, %.6g)",
                        (x[k] - reference_[k]).norm(), reference_[k].x(), reference_[k].y());
          throw UserError(std::string(what) +
                          ": the monolithic reference keeps the cut geometry fixed (hold the layer's skeleton)");
        }
    const PoroField::BoundaryValues bv = poro_->boundary_values(boundary_);
    std::vector<Vec2> v, seepage;
    std::vector<double> permeability;
    for (int k : loop_) {
      v.push_back(poro_->nodal_skeleton_velocity(nodes_[size_t(k)]));
      seepage.emplace_back(bv.seepage[size_t(2 * k)], bv.seepage[size_t(2 * k + 1)]);
      permeability.push_back(bv.permeability[size_t(k)]);
    }
    fluid_->drive_body(body_, x, v);
    fluid_->drive_porous(body_, seepage, permeability);
  }

  // The fluid's tractions on the layer: on the mixture and on its pore fluid, per boundary node.
  std::array<std::vector<double>, 2> fluid_forces() const {
    std::array<std::vector<double>, 2> f{std::vector<double>(2 * nodes_.size()), std::vector<double>(2 * nodes_.size())};
    const std::vector<Vec2> mixture = fluid_->body_nodal_forces(body_), pore = fluid_->body_nodal_fluid_forces(body_);
    for (size_t k = 0; k < loop_.size(); ++k)
      for (int d = 0; d < 2; ++d) {
        f[0][size_t(2 * loop_[k] + d)] = mixture[k][d];
        f[1][size_t(2 * loop_[k] + d)] = pore[k][d];
      }
    return f;
  }

  void to_poro() {
    const auto f = fluid_forces();
    poro_->set_interface_forces(boundary_, "fluid traction", PoroField::Phase::skeleton, f[0]);
    poro_->set_interface_forces(boundary_, "fluid pressure", PoroField::Phase::fluid, f[1]);
  }

  // [J_ff J_fp; J_pf J_pp] delta = -[R_f; R_p]; the coupling blocks by forward differences.
  void newton_step(const std::vector<double>& rf, const std::vector<double>& rp) {
    const int nf = int(rf.size()), np = int(rp.size()), n = nf + np;
    std::vector<std::map<int, double>> extra(static_cast<size_t>(n));  // coupling entries per row
    const double hf = 1e-7 * (fluid_->state_norm() / std::sqrt(double(nf)) + 1e-6);
    const double hp = 1e-7 * (poro_->state_norm() / std::sqrt(double(np)) + 1e-6);
    std::vector<double> e;
    // layer unknowns -> fluid rows (through the seepage and permeability)
    const PoroField::BoundaryValues bv0 = poro_->boundary_values(boundary_);
    e.assign(size_t(np), 0.0);
    for (int j = 0; j < np; ++j) {
      e[size_t(j)] = 1;
      poro_->update(e, hp);
      const PoroField::BoundaryValues bv = poro_->boundary_values(boundary_);
      if (bv.seepage != bv0.seepage || bv.permeability != bv0.permeability) {
        to_fluid();
        fluid_->assemble(false);
        const std::span<const double> r = fluid_->residual();
        for (int i = 0; i < nf; ++i)
          if (const double d = (r[size_t(i)] - rf[size_t(i)]) / hp; d != 0) extra[size_t(i)][nf + j] = d;
        // The seepage enters the fluid's tractions too (its Nitsche terms), and they load the
        // layer: the layer's rows change through them beyond its own tangent.
        poro_->assemble(false);
        const std::vector<double> held(poro_->residual().begin(), poro_->residual().end());
        to_poro();
        poro_->assemble(false);
        const std::span<const double> moved = poro_->residual();
        for (int i = 0; i < np; ++i)
          if (const double d = (moved[size_t(i)] - held[size_t(i)]) / hp; d != 0) extra[size_t(nf + i)][nf + j] = d;
        poro_->update(e, -hp);
        to_fluid();
        to_poro();  // back to the unperturbed data and tractions for the next column
      } else {
        poro_->update(e, -hp);
      }
      e[size_t(j)] = 0;
    }
    to_fluid();
    to_poro();
    // fluid unknowns -> layer rows (through the tractions)
    const auto f0 = fluid_forces();
    e.assign(size_t(nf), 0.0);
    for (int j = 0; j < nf; ++j) {
      e[size_t(j)] = 1;
      fluid_->update(e, hf);
      if (fluid_forces() != f0) {
        to_poro();
        poro_->assemble(false);
        const std::span<const double> r = poro_->residual();
        for (int i = 0; i < np; ++i)
          if (const double d = (r[size_t(i)] - rp[size_t(i)]) / hf; d != 0) extra[size_t(nf + i)][j] = d;
      }
      fluid_->update(e, -hf);
      e[size_t(j)] = 0;
    }
    to_poro();
    // the blocks' own tangents at the state (assembled again: the differences overwrote them)
    to_fluid();
    fluid_->assemble(true);
    poro_->assemble(true);
    Mat J = combined(extra, nf, np);
    if (check_jacobian_ && jacobian_check_.empty()) fd_check(J, rf, rp);
    std::vector<double> rhs(static_cast<size_t>(n)), delta(static_cast<size_t>(n));
    for (int i = 0; i < nf; ++i) rhs[size_t(i)] = -rf[size_t(i)];
    for (int i = 0; i < np; ++i) rhs[size_t(nf + i)] = -rp[size_t(i)];
    struct Destroy {  // the matrix goes also when the solve throws
      Mat& m;
      ~Destroy() { MatDestroy(&m); }
    } destroy{J};
    LinearSolver solver;
    solver.solve(J, rhs, delta);
    fluid_->update(std::span<const double>(delta.data(), size_t(nf)), 1.0);
    poro_->update(std::span<const double>(delta.data() + nf, size_t(np)), 1.0);
    last_step_ = norm(delta) / std::max(1e-300, std::hypot(fluid_->state_norm(), poro_->state_norm()));
  }

  // The whole combined Jacobian against forward differences of both residuals (--check-jacobian,
  // first iteration): the largest difference per block over the block's largest entry.
  void fd_check(Mat J, const std::vector<double>& rf, const std::vector<double>& rp) {
    const int nf = int(rf.size()), np = int(rp.size()), n = nf + np;
    double worst[4] = {0, 0, 0, 0}, scale[4] = {0, 0, 0, 0};
    std::vector<double> e;
    for (int j = 0; j < n; ++j) {
      const bool fcol = j < nf;
      const double h = 1e-7;
      e.assign(size_t(fcol ? nf : np), 0.0);
      e[size_t(fcol ? j : j - nf)] = 1;
      (fcol ? static_cast<NonlinearProblem&>(*fluid_) : *poro_).update(e, h);
      to_fluid();
      fluid_->assemble(false);
      std::vector<double> a(fluid_->residual().begin(), fluid_->residual().end());
      to_poro();
      poro_->assemble(false);
      a.insert(a.end(), poro_->residual().begin(), poro_->residual().end());
      (fcol ? static_cast<NonlinearProblem&>(*fluid_) : *poro_).update(e, -h);
      for (int i = 0; i < n; ++i) {
        const double fd = (a[size_t(i)] - (i < nf ? rf[size_t(i)] : rp[size_t(i - nf)])) / h;
        PetscInt r = i, c = j;
        PetscScalar v = 0;
        MatGetValues(J, 1, &r, 1, &c, &v);
        const int blk = (i < nf ? 0 : 2) + (fcol ? 0 : 1);
        if (!std::isfinite(fd) || !std::isfinite(v)) worst[blk] = std::nan("");
        if (!std::isnan(worst[blk])) worst[blk] = std::max(worst[blk], std::abs(fd - v));
        scale[blk] = std::max({scale[blk], std::abs(fd), std::abs(v)});
      }
    }
    to_fluid();
    to_poro();
    const char* names[4] = {"fluid_fluid", "fluid_layer", "layer_fluid", "layer_layer"};
    for (int b = 0; b < 4; ++b) jacobian_check_[names[b]] = scale[b] > 0 ? worst[b] / scale[b] : 0.0;
  }

  Mat combined(const std::vector<std::map<int, double>>& extra, int nf, int np) const {
    const int n = nf + np;
    Mat blocks[2] = {fluid_->jacobian(), poro_->jacobian()};
    std::vector<PetscInt> nnz(static_cast<size_t>(n));
    for (int r = 0; r < n; ++r) {
      PetscInt nc;
      const int b = r < nf ? 0 : 1, row = r < nf ? r : r - nf;
      MatGetRow(blocks[b], row, &nc, nullptr, nullptr);
      nnz[size_t(r)] = nc + PetscInt(extra[size_t(r)].size());
      MatRestoreRow(blocks[b], row, &nc, nullptr, nullptr);
    }
    Mat J;
    ASP_PETSC(MatCreateSeqAIJ(PETSC_COMM_SELF, n, n, 0, nnz.data(), &J));
    for (int r = 0; r < n; ++r) {
      const int b = r < nf ? 0 : 1, row = r < nf ? r : r - nf, off = r < nf ? 0 : nf;
      PetscInt nc;
      const PetscInt* cols;
      const PetscScalar* vals;
      MatGetRow(blocks[b], row, &nc, &cols, &vals);
      std::vector<PetscInt> gc(cols, cols + nc);
      for (auto& col : gc) col += off;
      PetscInt grow = r;
      MatSetValues(J, 1, &grow, nc, gc.data(), vals, ADD_VALUES);
      MatRestoreRow(blocks[b], row, &nc, &cols, &vals);
      for (const auto& [col, v] : extra[size_t(r)]) {
        PetscInt c = col;
        MatSetValues(J, 1, &grow, 1, &c, &v, ADD_VALUES);  // onto the block's own entry, if any
      }
    }
    ASP_PETSC(MatAssemblyBegin(J, MAT_FINAL_ASSEMBLY));
    ASP_PETSC(MatAssemblyEnd(J, MAT_FINAL_ASSEMBLY));
    return J;
  }

  std::unique_ptr<PoroField> poro_;
  std::unique_ptr<FluidField> fluid_;
  std::string body_name_, layer_name_, boundary_;
  int body_ = -1;
  std::vector<int> nodes_, loop_;  // the layer's boundary nodes; their order along the fluid's loop
  std::vector<Vec2> reference_;
  double last_step_ = 1;
  bool check_jacobian_ = false;
  nlohmann::json jacobian_check_ = nlohmann::json::object();
};

}  // namespace

int run_monolithic(const std::string& case_path, const std::vector<std::string>& overrides, const std::string& out,
                   bool check_jacobian) {
  try {
    const auto t0 = std::chrono::steady_clock::now();
    const cfg::CaseFile c = cfg::CaseFile::load(case_path, overrides, cfg::case_schema());
    MonolithicFpi scene(c);
    if (check_jacobian) scene.check_jacobian();
    const double t_end = c.root()["time"]["end"].as<double>(), dt = c.root()["time"]["step"].as<double>();
    const int steps = std::max(1, int(std::ceil(t_end / dt - 1e-9)));
    scene.initialize(0);
    nlohmann::json newton = nlohmann::json::array();
    for (int step = 1; step <= steps; ++step) {
      const double t = step == steps ? t_end : step * dt;
      const auto history = scene.solve_step(t);
      nlohmann::json h = nlohmann::json::array();
      for (const auto& r : history) h.push_back({{"fluid", r[0]}, {"layer", r[1]}});
      newton.push_back(h);
      std::printf("fpi_monolithic: step %d/%d t = %g, %zu Newton iterations, residuals fluid %.2e layer %.2e\n", step,
                  steps, t, history.size() - 1, history.back()[0], history.back()[1]);
    }
    std::vector<std::string> skipped;
    nlohmann::json summary = {{"status", "ok"},
                              {"case", case_path},
                              {"solver", "fpi_monolithic"},
                              {"steps", steps},
                              {"dofs", scene.unknowns()},
                              {"metrics", scene.monitors(c, skipped)},
                              {"newton_residuals", newton},
                              {"wall_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()}};
    if (!skipped.empty()) summary["metrics_skipped"] = skipped;
    if (check_jacobian) summary["jacobian_check"] = scene.jacobian_check();
    RunDirectory(out).write_summary(summary);
    for (auto it = summary["metrics"].begin(); it != summary["metrics"].end(); ++it)
      std::printf("  %s = %.12g\n", it.key().c_str(), it.value().get<double>());
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "fpi_monolithic: error: " << e.what() << "\n";
    return dynamic_cast<const UserError*>(&e) ? 2 : 1;
  }
}

}  // namespace asperity::fpi
