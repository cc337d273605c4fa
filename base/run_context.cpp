#include "base/run_context.hpp"

#include <cstdlib>

namespace asperity {

const RunContext& RunContext::get() {
  static const RunContext context = from([](const char* name) { return std::getenv(name); });
  return context;
}

}  // namespace asperity
