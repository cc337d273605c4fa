// The elastic tube's participants as processes: --participant fluid or --participant solid.
// Case parameters (all optional): cells, length, E, u0, amplitude, frequency.
#include <cmath>

#include "config/run_dir.hpp"
#include "coupling_lib/examples/elastic_tube/tube.hpp"
#include "coupling_lib/examples/example_main.hpp"
#include "fem/structured_mesh.hpp"
#include "fem/xdmf_writer.hpp"

using namespace asperity;
using namespace asperity::coupling;

namespace {
tube::TubeParameters parameters(const cfg::CaseFile& c) {
  tube::TubeParameters p;
  auto get = [&](const char* k, double& v) {
    auto it = c.parameters().find(k);
    if (it != c.parameters().end()) v = it->second;
  };
  double cells = p.cells;
  get("cells", cells);
  p.cells = int(cells);
  get("length", p.length);
  get("E", p.E);
  get("u0", p.u0);
  get("amplitude", p.amplitude);
  get("frequency", p.frequency);
  return p;
}
}  // namespace

int main(int argc, char** argv) {
  return examples::run_example(
      argc, argv, "tube_participant", [](const cfg::CaseFile& c, Participant& p, nlohmann::json& extra) {
        const tube::TubeParameters par = parameters(c);
        const int n = par.cells;
        const double dx = par.length / n;
        std::vector<double> coords(static_cast<size_t>(n));
        for (int i = 0; i < n; ++i) coords[size_t(i)] = (i + 0.5) * dx;
        Eigen::VectorXd pressure = Eigen::VectorXd::Zero(n), area = Eigen::VectorXd::Constant(n, par.A0());
        auto span = [](Eigen::VectorXd& v) { return std::span<double>(v.data(), size_t(v.size())); };
        auto cspan = [](const Eigen::VectorXd& v) { return std::span<const double>(v.data(), size_t(v.size())); };
        if (p.name() == "fluid") {
          tube::TubeFluid fluid(par);
          p.initialize();  // receives the solid's mesh and its initial cross-sections
          // Fields for ParaView: the tube's upper half as a strip of cells, the wall displaced by the
          // radius change (a view of the 1D model, not a 2D computation).
          std::unique_ptr<XdmfWriter> out;
          std::unique_ptr<TimeSeriesWriter> monitors;
          Mesh<2> strip = make_structured_quad_mesh(rectangle({0, 0}, {par.length, par.r0}, n, 1));
          const std::string dir = examples::results_dir();
          if (!dir.empty()) {
            out = std::make_unique<XdmfWriter>(dir + "/fluid.h5", dir + "/fluid.xdmf", strip, "fluid");
            monitors = std::make_unique<TimeSeriesWriter>(
                dir + "/../fluid_monitors.csv",
                std::vector<std::string>{"t", "inlet_pressure", "mid_pressure", "outlet_pressure", "mid_area"});
          }
          auto write_fields = [&](double t) {
            if (!out) return;
            OutputField pf{"pressure", OutputField::Center::cell, 1, {}}, af{"area", OutputField::Center::cell, 1, {}},
                uf{"velocity", OutputField::Center::cell, 1, {}},
                disp{"displacement", OutputField::Center::node, 3, {}};
            for (int i = 0; i < n; ++i) {
              pf.values.push_back(fluid.pressure()[i]);
              af.values.push_back(area[i]);
              uf.values.push_back(fluid.velocity()[i]);
            }
            for (int nd = 0; nd < strip.n_nodes(); ++nd) {
              int i = std::min(n - 1, int(strip.nodes[size_t(nd)].x() / dx));
              double r = std::sqrt(area[i] / M_PI);
              disp.values.insert(disp.values.end(), {0.0, (r - par.r0) * strip.nodes[size_t(nd)].y() / par.r0, 0.0});
            }
            out->write_step(t, {pf, af, uf, disp});
            monitors->row({t, fluid.pressure()[0], fluid.pressure()[n / 2], fluid.pressure()[n - 1], area[n / 2]});
          };
          write_fields(0);
          tube::TubeFluid::State saved = fluid.checkpoint();
          int newton = 0;
          while (p.is_coupling_ongoing()) {
            if (p.requires_writing_checkpoint()) saved = fluid.checkpoint();
            double dt = p.max_time_step_size();
            p.read_data("tube", "area", span(area));
            newton += fluid.solve(p.time() + dt, dt, area);
            p.write_data("tube", "pressure", cspan(fluid.pressure()));
            p.advance(dt);
            if (p.requires_reading_checkpoint()) {
              fluid.restore(saved);
            } else {
              fluid.accept();
              write_fields(p.time());
            }
          }
          p.finalize();
          extra["newton_iterations"] = newton;
          extra["dofs"] = 2 * n;  // velocity and pressure per node
          extra["outlet_pressure"] = fluid.pressure()[n - 1];
          extra["pressure_mid"] = fluid.pressure()[n / 2];
          std::vector<double> pv(fluid.pressure().data(), fluid.pressure().data() + n);
          extra["pressure"] = pv;
        } else if (p.name() == "solid") {
          p.set_mesh("tube", coords);
          p.write_data("tube", "area", cspan(area));  // initial data: A = A0
          p.initialize();
          while (p.is_coupling_ongoing()) {
            double dt = p.max_time_step_size();
            p.read_data("tube", "pressure", span(pressure));
            area = tube::tube_law(par, pressure);
            p.write_data("tube", "area", cspan(area));
            p.advance(dt);
          }
          p.finalize();
          std::vector<double> av(area.data(), area.data() + n);
          extra["area"] = av;
          extra["dofs"] = n;  // one area per node
        } else {
          throw UserError("tube participants are 'fluid' and 'solid', not '" + p.name() + "'");
        }
      });
}
