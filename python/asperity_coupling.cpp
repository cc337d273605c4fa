// Python bindings of the coupling core's participant API (pybind11; numpy arrays in and out), plus
// the two helpers of the binding layer a Python participant of an asperity case needs: the
// coupling section and the parameters of a case file, and the progress lines for the orchestrator.
//
//   import asperity_coupling as ac
//   config = ac.coupling_config_from_case("case.yaml", ["parameters.E=2e4"])
//   p = ac.Participant("solid", config)
//   p.set_mesh("tube", coords)              # numpy array, node-major
//   p.write_data("tube", "area", area)      # initial data
//   p.initialize()
//   while p.is_coupling_ongoing():
//       pressure = p.read_data("tube", "pressure")
//       p.write_data("tube", "area", law(pressure))
//       p.advance(p.max_time_step_size())
//   p.finalize()
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "config/case_file.hpp"
#include "config/case_schema.hpp"
#include "coupling_lib/binding/case_config.hpp"
#include "coupling_lib/binding/progress_observer.hpp"
#include "coupling_lib/core/participant.hpp"

namespace py = pybind11;
using namespace asperity::coupling;

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::span<const double> values_of(const Array& a) { return {a.data(), size_t(a.size())}; }

Array read_values(const Participant& p, const std::string& mesh, const std::string& data) {
  const DataConfig& d = p.config().data_config(data);
  Array out(py::ssize_t(d.values(p.mesh(mesh).n_nodes())));
  p.read_data(mesh, data, std::span<double>(out.mutable_data(), size_t(out.size())));
  return out;
}

void set_mesh(Participant& p, const std::string& mesh, const Array& coords, py::object segments) {
  std::vector<std::array<int, 2>> segs;
  if (!segments.is_none()) {
    const auto s = segments.cast<py::array_t<int, py::array::c_style | py::array::forcecast>>();
    if (s.size() % 2 != 0) throw py::value_error("segments: pairs of node indices");
    for (py::ssize_t k = 0; k + 1 < s.size(); k += 2) segs.push_back({s.data()[k], s.data()[k + 1]});
  }
  p.set_mesh(mesh, values_of(coords), segs);
}

py::dict report_of(const Participant& p) {
  const ParticipantReport& r = p.report();
  py::dict d;
  d["windows"] = r.windows;
  d["iterations_total"] = r.iterations_total;
  d["iterations_max"] = r.iterations_max;
  d["iterations"] = r.iterations;
  d["coupling_s"] = r.coupling_s;
  d["solver_s"] = r.solver_s;
  d["bytes_sent"] = r.bytes_sent;
  return d;
}

asperity::cfg::CaseFile load_case(const std::string& path, const std::vector<std::string>& overrides) {
  return asperity::cfg::CaseFile::load(path, overrides, asperity::cfg::case_schema());
}

}  // namespace

PYBIND11_MODULE(asperity_coupling, m) {
  m.doc() = "asperity's coupling participant API (docs/coupling.md)";
  // Errors as Python exceptions that keep the library's message; every one is a RuntimeError.
  static py::exception<CouplingError> coupling_error(m, "CouplingError", PyExc_RuntimeError);
  static py::exception<ConvergenceError> convergence_error(m, "ConvergenceError", coupling_error.ptr());
  static py::exception<PeerLostError> peer_lost(m, "PeerLostError", coupling_error.ptr());
  py::register_exception_translator([](std::exception_ptr e) {
    try {
      if (e) std::rethrow_exception(e);
    } catch (const PeerLostError& x) {
      peer_lost(x.what());
    } catch (const ConvergenceError& x) {
      convergence_error(x.what());
    } catch (const CouplingError& x) {
      coupling_error(x.what());
    }
  });

  py::enum_<SchemeKind>(m, "Scheme")
      .value("serial_explicit", SchemeKind::serial_explicit)
      .value("parallel_explicit", SchemeKind::parallel_explicit)
      .value("serial_implicit", SchemeKind::serial_implicit)
      .value("parallel_implicit", SchemeKind::parallel_implicit);
  py::class_<MeshConfig>(m, "MeshConfig")
      .def(py::init([](std::string name, std::string owner, int dim) {
             return MeshConfig{name, owner, dim, ""};
           }),
           py::arg("name"), py::arg("owner"), py::arg("dim") = 2)
      .def_readwrite("name", &MeshConfig::name)
      .def_readwrite("owner", &MeshConfig::owner)
      .def_readwrite("dim", &MeshConfig::dim);
  py::class_<DataConfig>(m, "DataConfig")
      .def(py::init([](std::string name, std::string mesh, std::string writer, std::vector<std::string> readers,
                       int components) { return DataConfig{name, mesh, components, writer, readers, ""}; }),
           py::arg("name"), py::arg("mesh"), py::arg("writer"), py::arg("readers"), py::arg("components") = 1)
      .def_readwrite("name", &DataConfig::name)
      .def_readwrite("mesh", &DataConfig::mesh)
      .def_readwrite("components", &DataConfig::components)
      .def_readwrite("writer", &DataConfig::writer)
      .def_readwrite("readers", &DataConfig::readers);
  py::class_<MeasureConfig>(m, "MeasureConfig")
      .def(py::init([](std::string data, std::optional<double> relative, std::optional<double> absolute) {
             return MeasureConfig{data, relative, absolute};
           }),
           py::arg("data"), py::arg("relative") = py::none(), py::arg("absolute") = py::none());
  py::class_<CouplingConfig>(m, "CouplingConfig")
      .def(py::init<>())
      .def_readwrite("participants", &CouplingConfig::participants)
      .def_readwrite("scheme", &CouplingConfig::scheme)
      .def_readwrite("first", &CouplingConfig::first)
      .def_readwrite("controller", &CouplingConfig::controller)
      .def_readwrite("window_size", &CouplingConfig::window_size)
      .def_readwrite("start_time", &CouplingConfig::start_time)
      .def_readwrite("end_time", &CouplingConfig::end_time)
      .def_readwrite("max_iterations", &CouplingConfig::max_iterations)
      .def_readwrite("meshes", &CouplingConfig::meshes)
      .def_readwrite("data", &CouplingConfig::data)
      .def_readwrite("convergence", &CouplingConfig::convergence)
      .def("validate", &CouplingConfig::validate);

  py::class_<Participant>(m, "Participant")
      .def(py::init([](std::string name, CouplingConfig config) { return new Participant(name, config); }),
           py::arg("name"), py::arg("config"))
      .def("set_mesh", &set_mesh, py::arg("mesh"), py::arg("coords"), py::arg("segments") = py::none(),
           "the nodes of a mesh this participant owns, node-major (before initialize)")
      .def("initialize", &Participant::initialize, py::call_guard<py::gil_scoped_release>())
      .def("mesh_coords",
           [](const Participant& p, const std::string& mesh) {
             const MeshView& v = p.mesh(mesh);
             return Array(py::ssize_t(v.coords.size()), v.coords.data());
           })
      .def("is_coupling_ongoing", &Participant::is_coupling_ongoing)
      .def("max_time_step_size", &Participant::max_time_step_size)
      .def("is_time_window_complete", &Participant::is_time_window_complete)
      .def("requires_writing_checkpoint", &Participant::requires_writing_checkpoint)
      .def("requires_reading_checkpoint", &Participant::requires_reading_checkpoint)
      .def("write_data", [](Participant& p, const std::string& mesh, const std::string& data,
                            const Array& values) { p.write_data(mesh, data, values_of(values)); })
      .def("read_data", &read_values, "the data's values as the coupling gives them, node-major")
      .def("advance", &Participant::advance, py::call_guard<py::gil_scoped_release>())
      .def("finalize", &Participant::finalize)
      .def("abort", &Participant::abort)
      .def("mark_topology_changed", &Participant::mark_topology_changed)
      .def("request_window_cutback", &Participant::request_window_cutback)
      .def("reject_if_converged", &Participant::reject_if_converged)
      .def("time", &Participant::time)
      .def("window", &Participant::window)
      .def("iteration", &Participant::iteration)
      .def("is_controller", &Participant::is_controller)
      .def("report", &report_of)
      .def_property_readonly("name", &Participant::name);

  m.def(
      "coupling_config_from_case",
      [](const std::string& path, const std::vector<std::string>& overrides) {
        return coupling_config_from_case(load_case(path, overrides));
      },
      py::arg("path"), py::arg("overrides") = std::vector<std::string>{},
      "the coupling section of a case file, validated as every solver reads it");
  m.def(
      "case_parameters",
      [](const std::string& path, const std::vector<std::string>& overrides) {
        return load_case(path, overrides).parameters();
      },
      py::arg("path"), py::arg("overrides") = std::vector<std::string>{}, "the case's parameters, evaluated");
  m.def("report_progress", &report_progress, py::arg("participant"), py::arg("windows_before") = 0,
        "write the orchestrator's progress lines from this participant (the controller's)");
}
