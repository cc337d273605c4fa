// fpi_monolithic CASE --out DIR [--set key=value]...: the in-process monolithic reference of a
// fluid-poro case (verification/fpi_monolithic.hpp).
#include <iostream>
#include <string>
#include <vector>

#include "base/cli.hpp"
#include "verification/fpi_monolithic.hpp"

int main(int argc, char** argv) {
  const char* usage =
      "usage: fpi_monolithic CASE.yaml --out DIR [--set key=value]... [--check-jacobian]\n"
      "  the in-process monolithic Newton over the fluid and the poro layer of a fluid-poro case;\n"
      "  --check-jacobian: its Jacobian against finite differences of both residuals (slow)\n";
  if (asperity::answered_help_or_version(argc, argv, "fpi_monolithic", usage)) return 0;
  std::string case_path, out;
  std::vector<std::string> sets;
  bool check = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--check-jacobian") check = true;
    else if ((a == "--out" || a == "--set") && i + 1 < argc)
      (a == "--out" ? out : (sets.emplace_back(), sets.back())) = argv[++i];
    else case_path = a;
  }
  if (case_path.empty() || out.empty()) {
    std::cerr << usage;
    return 2;
  }
  return asperity::fpi::run_monolithic(case_path, sets, out, check);
}
