#include "poro_solver/reference_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "base/text.hpp"
#include "config/metrics.hpp"
#include "poro_solver/analytic.hpp"

namespace asperity::poro {
namespace {

// Which of the comparison times t is (within round-off), or -1.
int time_index(const std::vector<double>& times, double t) {
  for (size_t i = 0; i < times.size(); ++i)
    if (std::abs(times[i] - t) <= 1e-9 * std::max(1.0, std::abs(t))) return int(i);
  return -1;
}

class TerzaghiCheck final : public ReferenceCheck {
 public:
  TerzaghiCheck(Terzaghi ref, std::vector<double> times, const PoroField& f, const RunDirectory& dir,
                const std::string& prefix)
      : ref_(ref),
        times_(std::move(times)),
        csv_(dir.path(prefix + "terzaghi.csv"), {"t", "z", "p", "p_exact", "settlement", "settlement_exact"}) {
    const MeshBounds b = mesh_bounds(f.mesh());
    top_ = b.y1;
    for (int n = 0; n < f.mesh().n_nodes(); ++n)
      if (std::abs(f.mesh().nodes[size_t(n)].y() - top_) <= 1e-9 * ref_.H) top_nodes_.push_back(n);
  }
  void record(const PoroField& f, double t, int step) override {
    const Mesh<2>& m = f.mesh();
    if (step == 1) {
      double hi = -1e300, lo = 1e300;
      for (int n = 0; n < m.n_nodes(); ++n)
        hi = std::max(hi, f.nodal_pressure(n)), lo = std::min(lo, f.nodal_pressure(n));
      overshoot_ = std::max({0.0, hi - ref_.p0(), -lo}) / ref_.load;
    }
    int k = time_index(times_, t);
    if (k < 0) return;
    double u = 0;
    for (int n : top_nodes_) u -= f.nodal_displacement(n).y() / double(top_nodes_.size());
    const double ue = ref_.settlement(t);
    u_err_ = std::max(u_err_, std::abs(u - ue) / ue);
    double worst = 0;
    for (int n = 0; n < m.n_nodes(); ++n) {
      double z = top_ - m.nodes[size_t(n)].y(), pe = ref_.pressure(z, t), ph = f.nodal_pressure(n);
      worst = std::max(worst, std::abs(ph - pe) / ref_.p0());
      csv_.row({t, z, ph, pe, u, ue});
    }
    p_err_ = std::max(p_err_, worst);
    char name[64];
    std::snprintf(name, sizeof name, "p_rel_err_td%g", ref_.cv() * t / (ref_.H * ref_.H));
    per_time_[name] = worst;
  }
  void finish(std::map<std::string, double>& metrics) override {
    metrics["p_rel_err_max"] = p_err_;
    metrics["u_rel_err_max"] = u_err_;
    metrics["p_overshoot"] = overshoot_;
    metrics["terzaghi_cv"] = ref_.cv();
    metrics["terzaghi_p0"] = ref_.p0();
    for (const auto& [k, v] : per_time_) metrics[k] = v;
  }

 private:
  Terzaghi ref_;
  std::vector<double> times_;
  TimeSeriesWriter csv_;
  double top_ = 0, p_err_ = 0, u_err_ = 0, overshoot_ = 0;
  std::vector<int> top_nodes_;
  std::map<std::string, double> per_time_;
};

class MandelCheck final : public ReferenceCheck {
 public:
  MandelCheck(Mandel ref, std::vector<double> times, const PoroField& f, const RunDirectory& dir,
              const std::string& prefix)
      : ref_(ref),
        times_(std::move(times)),
        csv_(dir.path(prefix + "mandel.csv"), {"t", "p_center", "p_center_exact"}) {
    const MeshBounds b = mesh_bounds(f.mesh());
    centre_ = f.mesh().nearest_node({b.x0, b.y0});
  }
  void record(const PoroField& f, double t, int) override {
    int k = time_index(times_, t);
    if (k < 0) return;
    const double ph = f.nodal_pressure(centre_), pe = ref_.pressure(0.0, t);
    err_ = std::max(err_, std::abs(ph - pe) / ref_.p0());
    peak_ = std::max(peak_, ph / ref_.p0());
    peak_exact_ = std::max(peak_exact_, pe / ref_.p0());
    csv_.row({t, ph, pe});
  }
  void finish(std::map<std::string, double>& metrics) override {
    metrics["p_center_rel_err_max"] = err_;
    metrics["mandel_peak"] = peak_;
    metrics["mandel_peak_exact"] = peak_exact_;
    metrics["mandel_p0"] = ref_.p0();
    metrics["mandel_c"] = ref_.c();
  }

 private:
  Mandel ref_;
  std::vector<double> times_;
  TimeSeriesWriter csv_;
  int centre_ = 0;
  double err_ = 0, peak_ = 0, peak_exact_ = 0;
};

class LayerLeakCheck final : public ReferenceCheck {
 public:
  LayerLeakCheck(std::string section, std::string stress, std::string inlet, std::string outlet,
                 std::vector<double> times, double length, const PoroField& f, const RunDirectory& dir,
                 const std::string& prefix)
      : section_(std::move(section)),
        stress_(std::move(stress)),
        inlet_(std::move(inlet)),
        outlet_(std::move(outlet)),
        times_(std::move(times)),
        csv_(dir.path(prefix + "leak_curve.csv"),
             {"t", "solid_stress", "p_in", "p_out", "leak_rate", "leak_rate_1d", "rel_err"}) {
    const MeshBounds b = mesh_bounds(f.mesh());
    H0_ = b.y1 - b.y0;
    L_ = length > 0 ? length : b.x1 - b.x0;
  }
  void record(const PoroField& f, double t, int) override {
    if (time_index(times_, t) < 0) return;
    ++seen_;
    const PoroSetup& s = f.setup();
    const double sigma = -boundary_traction_y(s, stress_, t);
    const double p_in = boundary_pressure(s, inlet_, t), p_out = boundary_pressure(s, outlet_, t);
    const double q = f.leak_rate(section_);
    const double q1 = layer_leak_rate(s.material, sigma, p_in, p_out, H0_, L_);
    const double e = std::abs(q - q1) / std::abs(q1);
    err_ = std::max(err_, e);
    csv_.row({t, sigma, p_in, p_out, q, q1, e});
  }
  void finish(std::map<std::string, double>& metrics) override {
    metrics["leak_rel_err_max"] = err_;
    metrics["leak_levels"] = seen_;
  }

 private:
  static double boundary_traction_y(const PoroSetup& s, const std::string& b, double t) {
    for (const LoadCondition& l : s.loads)
      if (l.boundary == b && !l.total_force) {
        const Vec2 X = s.mesh.nodes[size_t(s.mesh.boundary_nodes(b)[0])];
        return l.value[1]({X.x(), X.y(), t}) * l.curve(t);
      }
    throw UserError("layer_leak reference: boundary '" + b + "' has no traction condition");
  }
  static double boundary_pressure(const PoroSetup& s, const std::string& b, double t) {
    for (const PressureCondition& p : s.pressures)
      if (p.boundary == b) {
        const Vec2 X = s.mesh.nodes[size_t(s.mesh.boundary_nodes(b)[0])];
        return p.value({X.x(), X.y(), t}) * p.curve(t);
      }
    return 0;  // drained
  }
  std::string section_, stress_, inlet_, outlet_;
  std::vector<double> times_;
  TimeSeriesWriter csv_;
  double H0_ = 0, L_ = 0, err_ = 0;
  int seen_ = 0;
};

}  // namespace

std::unique_ptr<ReferenceCheck> make_reference_check(const cfg::CaseFile& c, const YAML::Node& body, const PoroField& f,
                                                     const std::vector<double>& step_times, const RunDirectory& dir,
                                                     const std::string& prefix) {
  const YAML::Node r = body["reference"];
  if (!r) return nullptr;
  std::vector<double> times;
  for (const YAML::Node& t : r["times"]) {
    times.push_back(t.as<double>());
    if (time_index(step_times, times.back()) < 0)
      c.fail(t, "comparison time " + t.as<std::string>() + " is not a step time",
             "add it to time.hit so that the stepping lands on it");
  }
  const std::string type = r["type"].as<std::string>();
  auto need = [&](const char* key) {
    if (!r[key]) c.fail(r, "a " + type + " reference needs '" + key + "'");
    return r[key];
  };
  const BiotConstants k = biot_constants(f.setup().material);
  const MeshBounds b = mesh_bounds(f.mesh());
  if (type == "terzaghi") {
    Terzaghi t{k, need("load").as<double>(), b.y1 - b.y0};
    return std::make_unique<TerzaghiCheck>(t, times, f, dir, prefix);
  }
  if (type == "mandel") {
    Mandel m{k, need("force").as<double>(), b.x1 - b.x0};
    if (!(k.nu_undrained() > k.nu()))
      c.fail(r, "Mandel's solution needs an undrained Poisson ratio above the drained one",
             "the constituents are incompressible in this limit only if kappa is finite: lower kappa");
    return std::make_unique<MandelCheck>(m, times, f, dir, prefix);
  }
  auto boundary = [&](const char* key) {
    YAML::Node n = need(key);
    std::string name = n.as<std::string>();
    if (!f.mesh().has_boundary(name))
      c.fail(n, "layer '" + f.setup().name + "' has no boundary '" + name + "'",
             "boundaries: " + f.mesh().boundary_names());
    return name;
  };
  std::string section = need("section").as<std::string>();
  bool found = false;
  for (const Section& s : f.setup().sections) found = found || s.name == section;
  if (!found) c.fail(r["section"], "layer '" + f.setup().name + "' has no section '" + section + "'");
  const double length = r["length"] ? c.number(r["length"]) : 0.0;
  return std::make_unique<LayerLeakCheck>(section, boundary("stress_boundary"), boundary("inlet"), boundary("outlet"),
                                          times, length, f, dir, prefix);
}

}  // namespace asperity::poro
