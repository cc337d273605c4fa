// A second, independent implementation of the elastic tube's solid participant, to show that a
// participant can be swapped for another program speaking the same protocol
// (participants.solid.executable: tube_solid_alt). It shares no code with tube_participant:
// its own argument handling, and the tube law written for the radius,
//   r = r0 (2 c^2 - p0) / (2 c^2 - p),  A = pi r^2.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <vector>

#include "base/cli.hpp"
#include "config/case_schema.hpp"
#include "coupling_lib/binding/case_config.hpp"
#include "coupling_lib/binding/progress_observer.hpp"
#include "coupling_lib/core/participant.hpp"

using namespace asperity;

int main(int argc, char** argv) {
  if (asperity::answered_help_or_version(argc, argv, "tube_solid_alt", "usage: tube_solid_alt CASE.yaml --participant NAME [--set key=value]...\n  an alternative solid of the elastic tube example (started by the orchestrator)\n")) return 0;
  std::string case_path, name = "solid";
  std::vector<std::string> sets;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--participant" && i + 1 < argc) name = argv[++i];
    else if (a == "--set" && i + 1 < argc) sets.push_back(argv[++i]);
    else if (a == "--report" && i + 1 < argc) ++i;  // this implementation keeps no report
    else case_path = a;
  }
  try {
    cfg::CaseFile c = cfg::CaseFile::load(case_path, sets, cfg::case_schema());
    auto param = [&](const char* k, double d) {
      auto it = c.parameters().find(k);
      return it == c.parameters().end() ? d : it->second;
    };
    const int n = int(param("cells", 100));
    const double L = param("length", 10), E = param("E", 10000), r0 = 1 / std::sqrt(M_PI);
    const double c2 = E / (2 * r0), p0 = 0;
    coupling::Participant p(name, coupling::coupling_config_from_case(c));
    coupling::report_progress(p);  // the orchestrator counts windows from these lines
    std::vector<double> x(static_cast<size_t>(n)), area(static_cast<size_t>(n), M_PI * r0 * r0),
        pressure(static_cast<size_t>(n), 0.0);
    for (int i = 0; i < n; ++i) x[size_t(i)] = (i + 0.5) * L / n;
    p.set_mesh("tube", x);
    p.write_data("tube", "area", area);
    p.initialize();
    while (p.is_coupling_ongoing()) {
      p.read_data("tube", "pressure", pressure);
      for (int i = 0; i < n; ++i) {
        double r = r0 * (2 * c2 - p0) / (2 * c2 - pressure[size_t(i)]);
        area[size_t(i)] = M_PI * r * r;
      }
      p.write_data("tube", "area", area);
      p.advance(p.max_time_step_size());
    }
    p.finalize();
    std::printf("tube_solid_alt: %d windows, %d coupling iterations\n", p.report().windows,
                p.report().iterations_total);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "tube_solid_alt (" << name << "): error: " << e.what() << "\n";
    return 1;
  }
}
