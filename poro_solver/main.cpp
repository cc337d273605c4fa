// poro_solver: standalone finite-deformation poroelasticity of the poro layers of a case.
#include <exception>
#include <iostream>

#include "poro_solver/run_case.hpp"

int main(int argc, char** argv) {
  try {
    return asperity::poro::poro_main(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "poro_solver: internal error: " << e.what() << "\n";
    return 3;
  }
}
