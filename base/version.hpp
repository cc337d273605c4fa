#pragma once
// The version every executable reports with --version: the project's version and the git commit
// the build was configured from.
#include <string>

namespace asperity {

std::string version_string();  // e.g. "asperity 0.1.0 (git 1a2b3c4)"

}  // namespace asperity
