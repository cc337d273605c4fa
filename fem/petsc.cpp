#include "fem/petsc.hpp"

#include <cstdlib>
#include <mutex>

namespace asperity {

void petsc_check(PetscErrorCode code, const char* call, const char* file, int line) {
  if (code == 0) return;
  const char* text = nullptr;
  PetscErrorMessage(code, &text, nullptr);
  throw SolverError(std::string("PETSc call failed: ") + call + " (" + (text ? text : "?") + ") at " + file + ":" +
                    std::to_string(line));
}

namespace {
struct Session {
  Session() {
    setenv("OMPI_MCA_btl", "self", 0);
    setenv("OMPI_MCA_btl_tcp_if_include", "lo", 0);
    setenv("OMPI_MCA_oob_tcp_if_include", "lo", 0);
    PetscOptionsSetValue(nullptr, "-no_signal_handler", nullptr);
    if (PetscInitializeNoArguments() != 0) throw SolverError("PETSc failed to initialise");
    // PETSc's own error printing is replaced by our exceptions.
    PetscPushErrorHandler(PetscIgnoreErrorHandler, nullptr);
  }
  ~Session() { PetscFinalize(); }
};
}  // namespace

void ensure_petsc() { static Session session; }

}  // namespace asperity
