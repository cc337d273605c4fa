#pragma once
// --help and --version for programs without a parser of their own: if either is among the
// arguments, prints the usage (to stdout) or "NAME (asperity X (git Y))" and returns true; the
// caller then exits 0.
#include <iostream>
#include <string>

#include "base/version.hpp"

namespace asperity {

inline bool answered_help_or_version(int argc, char** argv, const std::string& name, const std::string& usage) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") return std::cout << usage, true;
    if (a == "--version") return std::cout << name << " (" << version_string() << ")\n", true;
  }
  return false;
}

}  // namespace asperity
