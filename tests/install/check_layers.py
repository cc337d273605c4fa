#!/usr/bin/env python3
"""What links what (docs/architecture.md): the layers the CMake targets promise, checked on the
built binaries.

  check_layers.py BUILD_DIR

- libasperity_coupling.so (the coupling core): no PETSc, HDF5, MPI or yaml-cpp, no symbol of
  fem/ or config/;
- contact_monolithic and fpi_monolithic (verification/): link the physics libraries only: no
  coupling library, ZeroMQ, Cyclone DDS or Protobuf;
- the solver executables link the coupling core (they are participants).
"""
import os
import subprocess
import sys


def ldd(path):
    return subprocess.run(["ldd", path], capture_output=True, text=True, check=True).stdout


def main():
    build = sys.argv[1]
    fails = []

    def expect(ok, what):
        print(("ok:   " if ok else "FAIL: ") + what)
        if not ok:
            fails.append(what)

    core = os.path.join(build, "lib", "libasperity_coupling.so")
    needed = ldd(core)
    for banned in ["petsc", "hdf5", "libmpi", "yaml-cpp"]:
        expect(banned not in needed, f"the coupling core does not link {banned}")
    symbols = subprocess.run(["nm", "-DC", "--defined-only", core], capture_output=True, text=True, check=True).stdout
    for banned in ["asperity::cfg::", "asperity::DofMap", "asperity::Mesh<", "asperity::Expression"]:
        expect(banned not in symbols, f"the coupling core defines nothing of {banned}")
    for reference in ["contact_monolithic", "fpi_monolithic"]:
        mono = ldd(os.path.join(build, "bin", reference))
        for banned in ["asperity_coupling", "libzmq", "libddsc", "libprotobuf"]:
            expect(banned not in mono, f"{reference} does not link {banned}")
    for solver in ["solid_solver", "poro_solver", "fluid_solver", "contact_broker"]:
        expect("asperity_coupling" in ldd(os.path.join(build, "bin", solver)), f"{solver} links the coupling core")
    sys.exit(1 if fails else 0)


if __name__ == "__main__":
    main()
