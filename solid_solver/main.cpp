// solid_solver: standalone nonlinear elastodynamics of the solid bodies of a case.
#include <exception>
#include <iostream>

#include "solid_solver/run_case.hpp"

int main(int argc, char** argv) {
  try {
    return asperity::solid::solid_main(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "solid_solver: internal error: " << e.what() << "\n";
    return 3;
  }
}
