// poro_solver: finite-deformation poroelasticity of the poro layers of a case, standalone or as a
// coupling participant (app/standalone_main.hpp).
#include "poro_solver/poro_adapter.hpp"

int main(int argc, char** argv) { return asperity::poro::poro_main(argc, argv); }
