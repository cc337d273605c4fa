// contact_monolithic CASE --out DIR [--set key=value]... [--windows RUN/coupling_windows.csv]:
// the in-process monolithic reference of a two-body contact case (contact_monolithic.hpp).
#include <iostream>
#include <string>
#include <vector>

#include "base/cli.hpp"
#include "verification/contact_monolithic.hpp"

int main(int argc, char** argv) {
  if (asperity::answered_help_or_version(argc, argv, "contact_monolithic", "usage: contact_monolithic CASE.yaml --out DIR [--set key=value]... [--windows RUN/coupling_windows.csv]\n  the in-process monolithic semi-smooth Newton reference of a two-body contact case (a solid or a poro layer\n  as the slave); --windows: step to a partitioned run's window ends (its cut-backs alike); --check-jacobian TOL: the\n  Jacobian against central differences after the first step\n")) return 0;
  std::string case_path, out, windows;
  double check_jacobian = 0;
  std::vector<std::string> sets;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--check-jacobian" && i + 1 < argc) check_jacobian = std::stod(argv[++i]);
    else if ((a == "--out" || a == "--set" || a == "--windows") && i + 1 < argc)
      (a == "--out" ? out : a == "--windows" ? windows : (sets.emplace_back(), sets.back())) = argv[++i];
    else case_path = a;
  }
  if (case_path.empty() || out.empty()) {
    std::cerr << "usage: contact_monolithic CASE.yaml --out DIR [--set key=value]... [--windows FILE]\n";
    return 2;
  }
  return asperity::contact::run_monolithic(case_path, sets, out, windows, check_jacobian);
}
