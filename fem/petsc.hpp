#pragma once
// PETSc session (initialise once per process, on loopback) and error checking.
#include <petscksp.h>

#include <string>

#include "fem/errors.hpp"

namespace asperity {

// Throws SolverError with the PETSc call text when an error code is returned.
void petsc_check(PetscErrorCode code, const char* call, const char* file, int line);
#define ASP_PETSC(call) ::asperity::petsc_check((call), #call, __FILE__, __LINE__)

// Initialises PETSc (and MPI) at first use and finalises at process exit. Sets OpenMPI to
// loopback-only transports first, so no process of ours opens a non-loopback socket.
void ensure_petsc();

}  // namespace asperity
