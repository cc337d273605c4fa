#include "app/participant_driver.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>

#include "base/run_context.hpp"
#include "config/case_schema.hpp"
#include "coupling_lib/binding/case_config.hpp"

namespace asperity::app {

int guarded_participant(const ParticipantArgs& args, std::string_view program,
                        const std::function<void(const ParticipantContext&, std::unique_ptr<Participant>&)>& body) {
  std::unique_ptr<Participant> participant;
  try {
    const cfg::CaseFile c = cfg::CaseFile::load(args.case_path, args.overrides, cfg::case_schema());
    const coupling::CouplingConfig config = coupling::coupling_config_from_case(c);
    const ParticipantContext ctx{c, config, args.name};
    body(ctx, participant);
    return 0;
  } catch (const std::exception& e) {
    if (participant) participant->abort(e.what());  // tell the peers why, before they notice we are gone
    std::cerr << program << " (" << args.name << "): error: " << e.what() << "\n";
    return dynamic_cast<const InputError*>(&e) ? 2 : 1;
  }
}

MonitorLog::MonitorLog(const std::string& name, const std::vector<std::string>& monitors) {
  const std::string& run = RunContext::get().run_dir;
  if (run.empty() || monitors.empty()) return;
  std::vector<std::string> cols{"t"};
  cols.insert(cols.end(), monitors.begin(), monitors.end());
  windows_ = std::make_unique<TimeSeriesWriter>(run + "/" + name + "_monitors.csv", cols);
  cols.insert(cols.begin(), {"window", "iteration"});
  iterations_ = std::make_unique<TimeSeriesWriter>(run + "/" + name + "_iterations.csv", cols);
}

void MonitorLog::iteration(int window, int iteration, double t, const std::vector<double>& values) {
  if (!iterations_) return;
  std::vector<double> row{double(window + 1), double(iteration + 1), t};
  row.insert(row.end(), values.begin(), values.end());
  iterations_->row(row);
}

void MonitorLog::window(double t, const std::vector<double>& values) {
  if (!windows_) return;
  std::vector<double> row{t};
  row.insert(row.end(), values.begin(), values.end());
  windows_->row(row);
}

std::unique_ptr<XdmfWriter> run_dir_writer(const std::string& name, const Mesh<2>* mesh) {
  const std::string dir = RunContext::get().path("results");
  if (dir.empty() || !mesh) return nullptr;
  std::filesystem::create_directories(dir);
  return std::make_unique<XdmfWriter>(dir + "/" + name + ".h5", dir + "/" + name + ".xdmf", *mesh, name);
}

void write_report(const std::string& path, const Participant& p, double wall_s, const nlohmann::json& extra) {
  if (path.empty()) return;
  const auto& r = p.report();
  nlohmann::json j = {{"participant", p.name()},
                      {"windows", r.windows},
                      {"iterations", r.iterations},
                      {"iterations_total", r.iterations_total},
                      {"iterations_max", r.iterations_max},
                      {"coupling_s", r.coupling_s},
                      {"solver_s", r.solver_s},
                      {"wall_s", wall_s}};
  // Numbers go under "extra" (the orchestrator makes them metrics <participant>_<key>); lists and
  // objects (the broker's active-set changes per window) stand at the top level.
  j["extra"] = nlohmann::json::object();
  for (auto it = extra.begin(); it != extra.end(); ++it) {
    if (it.value().is_number()) j["extra"][it.key()] = it.value();
    else j[it.key()] = it.value();
  }
  std::ofstream(path) << j.dump(2) << "\n";
}

}  // namespace asperity::app
