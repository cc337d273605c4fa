# coupling_lib: the coupling core (participants over ZeroMQ + Protobuf, discovery over Cyclone DDS,
# coupling schemes and acceleration; it knows no mesh, case file or FE type) and the binding layer
# (the case file's coupling section, field bodies' data on their boundaries, restart files,
# progress lines), then the example participants.
set(gen ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${gen})
add_custom_command(
  OUTPUT ${gen}/coupling.pb.cc ${gen}/coupling.pb.h
  COMMAND ${ASPERITY_PROTOC} --cpp_out=${gen} -I${CMAKE_SOURCE_DIR}/proto
          ${CMAKE_SOURCE_DIR}/proto/coupling.proto
  DEPENDS ${CMAKE_SOURCE_DIR}/proto/coupling.proto
  COMMENT "protoc coupling.proto")
add_custom_command(
  OUTPUT ${gen}/announcement.c ${gen}/announcement.h
  COMMAND ${ASPERITY_IDLC} -l c -o ${gen} ${CMAKE_CURRENT_SOURCE_DIR}/core/announcement.idl
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/announcement.idl
  COMMENT "idlc announcement.idl")
# Generated code is not ours to lint.
set_source_files_properties(${gen}/coupling.pb.cc ${gen}/announcement.c PROPERTIES COMPILE_OPTIONS "-w")

# The core, a shared library others can link (cmake/Install.cmake installs it with a CMake
# package). Its public headers (participant, config, records, errors) include no protobuf,
# ZeroMQ, DDS or Eigen header; those stay private, and it links nothing of fem/ or config/
# (tests/install checks both).
add_library(asperity_coupling SHARED
  core/acceleration.cpp core/channel.cpp core/codec.cpp core/config.cpp core/controller.cpp
  core/curve_keys.cpp core/gatekeeper.cpp core/dds_discovery.cpp core/iqn_imvj.cpp core/inproc_transport.cpp core/participant.cpp core/qr.cpp
  core/zmq_transport.cpp ${gen}/coupling.pb.cc ${gen}/announcement.c)
target_include_directories(asperity_coupling
  PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/asperity>
  PRIVATE ${gen})
target_link_libraries(asperity_coupling PUBLIC asperity_base
                      PRIVATE asperity::eigen asperity::protobuf asperity::zmq asperity::dds)
set_target_properties(asperity_coupling PROPERTIES EXPORT_NAME coupling)
# The wire format for tests and benches that look at messages themselves.
add_library(asperity_coupling_wire INTERFACE)
target_include_directories(asperity_coupling_wire INTERFACE ${gen})
target_link_libraries(asperity_coupling_wire INTERFACE asperity_coupling asperity::protobuf asperity::eigen)

# The binding layer: mesh-aware glue between a field solver and the core.
add_library(asperity_coupling_binding
  binding/body_binding.cpp binding/case_config.cpp binding/progress_observer.cpp binding/quantity.cpp
  binding/restart_files.cpp)
target_link_libraries(asperity_coupling_binding PUBLIC asperity_coupling asperity_config)

# Toy participants with known monolithic solutions (tests, examples).
add_library(asperity_coupling_toys examples/membranes.cpp)
target_link_libraries(asperity_coupling_toys PUBLIC asperity_coupling asperity::eigen)
# Example participants: the membrane chain (linear, monolithic solution known) and the 1D
# elastic tube of Degroote et al. (2009).
add_library(asperity_coupling_examples examples/example_main.cpp)
target_link_libraries(asperity_coupling_examples PUBLIC asperity_coupling_binding asperity::json)
add_executable(membrane_participant examples/membrane_participant.cpp)
target_link_libraries(membrane_participant PRIVATE asperity_coupling_examples asperity_coupling_toys asperity_fem)
add_executable(tube_participant examples/elastic_tube/tube_participant.cpp examples/elastic_tube/tube.cpp)
target_link_libraries(tube_participant PRIVATE asperity_coupling_examples asperity_fem)
add_executable(tube_solid_alt examples/elastic_tube/tube_solid_alt.cpp)
target_link_libraries(tube_solid_alt PRIVATE asperity_coupling_binding)
