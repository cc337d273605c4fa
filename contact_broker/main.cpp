// contact_broker: the contact participant (started by the orchestrator):
//   contact_broker CASE --participant NAME [--report FILE] [--set key=value]...
#include <iostream>
#include <string>
#include <vector>

#include "contact_broker/broker.hpp"

int main(int argc, char** argv) {
  std::string case_path, name = "contact", report;
  std::vector<std::string> sets;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if ((a == "--participant" || a == "--report" || a == "--set") && i + 1 >= argc) {
      std::cerr << "contact_broker: " << a << " needs a value\n";
      return 2;
    }
    if (a == "--participant") name = argv[++i];
    else if (a == "--report") report = argv[++i];
    else if (a == "--set") sets.push_back(argv[++i]);
    else if (!a.empty() && a[0] == '-') {
      std::cerr << "contact_broker: unknown option '" << a << "'\n";
      return 2;
    } else case_path = a;
  }
  if (case_path.empty()) {
    std::cerr << "usage: contact_broker CASE.yaml --participant NAME [--report FILE] [--set key=value]...\n";
    return 2;
  }
  return asperity::contact::run_broker(case_path, sets, name, report);
}
