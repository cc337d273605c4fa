#include "coupling_lib/examples/example_main.hpp"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "base/cli.hpp"
#include "base/run_context.hpp"
#include "config/case_schema.hpp"
#include "coupling_lib/binding/case_config.hpp"
#include "coupling_lib/binding/progress_observer.hpp"

namespace asperity::coupling::examples {

std::string results_dir() {
  const std::string r = RunContext::get().path("results");
  if (r.empty()) return "";
  std::filesystem::create_directories(r);
  return r;
}

int run_example(int argc, char** argv, const std::string& program,
                const std::function<void(const cfg::CaseFile&, Participant&, nlohmann::json&)>& body) {
  if (answered_help_or_version(argc, argv, program,
                               "usage: " + program + " CASE.yaml --participant NAME [--report FILE] [--set k=v]...\n"
                               "  a coupling-library example participant (started by the orchestrator)\n"))
    return 0;
  ExampleArgs a;
  for (int i = 1; i < argc; ++i) {
    std::string s = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw UserError(s + " needs a value");
      return argv[++i];
    };
    try {
      if (s == "--participant") a.participant = value();
      else if (s == "--report") a.report = value();
      else if (s == "--set") a.overrides.push_back(value());
      else if (!s.empty() && s[0] == '-') throw UserError("unknown option '" + s + "'");
      else a.case_path = s;
    } catch (const UserError& e) {
      std::cerr << program << ": " << e.what() << "\n";
      return 2;
    }
  }
  if (a.case_path.empty() || a.participant.empty()) {
    std::cerr << "usage: " << program << " CASE.yaml --participant NAME [--report FILE] [--set k=v]...\n";
    return 2;
  }
  auto t0 = std::chrono::steady_clock::now();
  try {
    cfg::CaseFile c = cfg::CaseFile::load(a.case_path, a.overrides, cfg::case_schema());
    CouplingConfig config = coupling_config_from_case(c);
    Participant p(a.participant, config);
    report_progress(p);
    nlohmann::json extra = nlohmann::json::object();
    try {
      body(c, p, extra);
    } catch (const std::exception& e) {
      p.abort(e.what());  // tell the peers why, before they notice we are gone
      throw;
    }
    const ParticipantReport& r = p.report();
    double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    nlohmann::json j = {{"participant", a.participant},
                        {"scheme", to_string(config.scheme)},
                        {"windows", r.windows},
                        {"iterations", r.iterations},
                        {"iterations_total", r.iterations_total},
                        {"iterations_max", r.iterations_max},
                        {"iterations_mean", r.windows ? double(r.iterations_total) / r.windows : 0.0},
                        {"wall_s", wall},
                        {"coupling_s", r.coupling_s},
                        {"solver_s", r.solver_s},
                        {"bytes_sent", r.bytes_sent},
                        {"extra", extra}};
    double accel = 0;
    for (const auto& w : r.records) accel += w.acceleration_s;
    j["acceleration_s"] = accel;
    if (!a.report.empty()) std::ofstream(a.report) << j.dump(2) << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << program << " (" << a.participant << "): error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace asperity::coupling::examples
