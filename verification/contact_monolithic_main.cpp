// contact_monolithic CASE --out DIR [--set key=value]...: the in-process monolithic reference of
// a two-body contact case (contact_broker/monolithic.hpp).
#include <iostream>
#include <string>
#include <vector>

#include "base/cli.hpp"
#include "verification/contact_monolithic.hpp"

int main(int argc, char** argv) {
  if (asperity::answered_help_or_version(argc, argv, "contact_monolithic", "usage: contact_monolithic CASE.yaml --out DIR [--set key=value]...\n  the in-process monolithic semi-smooth Newton reference of a two-body contact case\n")) return 0;
  std::string case_path, out;
  std::vector<std::string> sets;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if ((a == "--out" || a == "--set") && i + 1 < argc)
      (a == "--out" ? out : (sets.emplace_back(), sets.back())) = argv[++i];
    else case_path = a;
  }
  if (case_path.empty() || out.empty()) {
    std::cerr << "usage: contact_monolithic CASE.yaml --out DIR [--set key=value]...\n";
    return 2;
  }
  return asperity::contact::run_monolithic(case_path, sets, out);
}
