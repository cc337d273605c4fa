#include "fem/progress.hpp"

#include <cstdio>
#include <cstdlib>
#include <mutex>

namespace asperity {

void Progress::write(const std::string& json_object) {
  static std::mutex m;
  static std::FILE* f = [] {
    const char* path = std::getenv("ASPERITY_PROGRESS_FILE");
    return path && *path ? std::fopen(path, "a") : nullptr;
  }();
  if (!f) return;
  std::lock_guard<std::mutex> lock(m);
  std::fprintf(f, "%s\n", json_object.c_str());
  std::fflush(f);
}

}  // namespace asperity
