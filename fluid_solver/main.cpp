// fluid_solver: CutFEM incompressible Navier-Stokes of the fluid body of a case.
#include <exception>
#include <iostream>

#include "fluid_solver/run_case.hpp"

int main(int argc, char** argv) {
  try {
    return asperity::fluid::fluid_main(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "fluid_solver: internal error: " << e.what() << "\n";
    return 3;
  }
}
