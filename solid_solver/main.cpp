// solid_solver: nonlinear elastodynamics of the solid bodies of a case, standalone or as a
// coupling participant (app/standalone_main.hpp).
#include "solid_solver/solid_adapter.hpp"

int main(int argc, char** argv) { return asperity::solid::solid_main(argc, argv); }
