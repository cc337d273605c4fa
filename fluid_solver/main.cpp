// fluid_solver: CutFEM incompressible Navier-Stokes of the fluid body of a case, standalone or as
// a coupling participant (app/standalone_main.hpp).
#include "fluid_solver/fluid_adapter.hpp"

int main(int argc, char** argv) { return asperity::fluid::fluid_main(argc, argv); }
