#include "base/progress.hpp"
#include "base/run_context.hpp"

#include <cstdio>
#include <cstdlib>
#include <mutex>

namespace asperity {

void Progress::write(const std::string& json_object) {
  static std::mutex m;
  static std::FILE* f = [] {
    const std::string& path = RunContext::get().progress_file;
    return path.empty() ? nullptr : std::fopen(path.c_str(), "a");
  }();
  if (!f) return;
  std::lock_guard<std::mutex> lock(m);
  std::fprintf(f, "%s\n", json_object.c_str());
  std::fflush(f);
}

}  // namespace asperity
