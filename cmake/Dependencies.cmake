# Finds the six design dependencies plus the helper libraries. Each failure names the Debian
# package to install; `./asperity` installs them all. Targets link only what they use:
#   asperity::eigen asperity::petsc asperity::hdf5 asperity::zmq asperity::protobuf
#   asperity::dds   asperity::yaml  asperity::json
find_package(PkgConfig REQUIRED)

function(asperity_require_pkg target pcname debpkg)
  pkg_check_modules(${target}_PC QUIET IMPORTED_TARGET ${pcname})
  if(NOT ${target}_PC_FOUND)
    message(FATAL_ERROR
      "asperity: dependency '${pcname}' not found.\n"
      "  Install it with:  sudo apt-get install ${debpkg}\n"
      "  (or run ./asperity, which installs every missing Debian package).")
  endif()
  add_library(asperity::${target} INTERFACE IMPORTED GLOBAL)
  target_link_libraries(asperity::${target} INTERFACE PkgConfig::${target}_PC)
  message(STATUS "asperity: ${pcname} ${${target}_PC_VERSION}")
endfunction()

asperity_require_pkg(eigen eigen3 libeigen3-dev)
# PETSc's pkg-config file omits MPI's include path, which its headers need.
asperity_require_pkg(mpi ompi-cxx libopenmpi-dev)
asperity_require_pkg(petsc_core PETSc petsc-dev)
add_library(asperity::petsc INTERFACE IMPORTED GLOBAL)
target_link_libraries(asperity::petsc INTERFACE asperity::petsc_core asperity::mpi)
# Debian's PETSc links the OpenMPI build of HDF5; linking the serial build into the same process
# would load two libraries that define the same symbols. So we use the OpenMPI build too.
asperity_require_pkg(hdf5_core hdf5-openmpi libhdf5-openmpi-dev)
add_library(asperity::hdf5 INTERFACE IMPORTED GLOBAL)
target_link_libraries(asperity::hdf5 INTERFACE asperity::hdf5_core asperity::mpi)
asperity_require_pkg(zmq_core libzmq libzmq3-dev)
asperity_require_pkg(cppzmq cppzmq cppzmq-dev)
add_library(asperity::zmq INTERFACE IMPORTED GLOBAL)
target_link_libraries(asperity::zmq INTERFACE asperity::zmq_core asperity::cppzmq)
asperity_require_pkg(protobuf protobuf "libprotobuf-dev protobuf-compiler")
find_program(ASPERITY_PROTOC protoc)
if(NOT ASPERITY_PROTOC)
  message(FATAL_ERROR "asperity: 'protoc' not found. Install it with: sudo apt-get install protobuf-compiler")
endif()
asperity_require_pkg(dds CycloneDDS cyclonedds-dev)
find_program(ASPERITY_IDLC idlc)
if(NOT ASPERITY_IDLC)
  message(FATAL_ERROR "asperity: Cyclone DDS 'idlc' not found. Install it with: sudo apt-get install cyclonedds-tools")
endif()
asperity_require_pkg(yaml yaml-cpp libyaml-cpp-dev)
asperity_require_pkg(json nlohmann_json nlohmann-json3-dev)

find_package(GTest QUIET)
if(NOT GTest_FOUND)
  message(FATAL_ERROR "asperity: GoogleTest not found. Install it with: sudo apt-get install libgtest-dev")
endif()
find_package(Boost 1.74 QUIET)
if(NOT Boost_FOUND)
  message(FATAL_ERROR "asperity: Boost headers not found. Install them with: sudo apt-get install libboost-dev")
endif()
# Test scripts use Debian's python3 (numpy, h5py, matplotlib come from Debian packages).
find_program(ASPERITY_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT ASPERITY_PYTHON)
  message(FATAL_ERROR "asperity: /usr/bin/python3 not found. Install it with: sudo apt-get install python3")
endif()
