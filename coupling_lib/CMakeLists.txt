# coupling_lib: participants over ZeroMQ + Protobuf, discovery over Cyclone DDS, coupling schemes
# and acceleration.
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
  COMMAND ${ASPERITY_IDLC} -l c -o ${gen} ${CMAKE_CURRENT_SOURCE_DIR}/announcement.idl
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/announcement.idl
  COMMENT "idlc announcement.idl")

add_library(asperity_wire ${gen}/coupling.pb.cc codec.cpp)
target_include_directories(asperity_wire PUBLIC ${gen} ${CMAKE_SOURCE_DIR})
target_link_libraries(asperity_wire PUBLIC asperity::protobuf asperity_fem_text)
# Generated code is not ours to lint.
set_source_files_properties(${gen}/coupling.pb.cc ${gen}/announcement.c PROPERTIES COMPILE_OPTIONS "-w")

add_library(asperity_coupling
  acceleration.cpp channel.cpp config.cpp controller.cpp dds_discovery.cpp inproc_transport.cpp
  participant.cpp qr.cpp zmq_transport.cpp ${gen}/announcement.c)
target_include_directories(asperity_coupling PUBLIC ${CMAKE_SOURCE_DIR} ${gen})
target_link_libraries(asperity_coupling PUBLIC asperity_wire asperity::eigen
                      PRIVATE asperity::zmq asperity::dds)

# Toy participants with known monolithic solutions (tests, examples).
add_library(asperity_coupling_toys examples/membranes.cpp)
target_link_libraries(asperity_coupling_toys PUBLIC asperity_coupling)

# The coupling section of case files (depends on the case schema).
add_library(asperity_coupling_case body_binding.cpp case_config.cpp restart_files.cpp)
target_link_libraries(asperity_coupling_case PUBLIC asperity_coupling asperity_config)

# Example participants: the membrane chain (linear, monolithic solution known) and the 1D
# elastic tube of Degroote et al. (2009).
add_library(asperity_coupling_examples examples/example_main.cpp)
target_link_libraries(asperity_coupling_examples PUBLIC asperity_coupling_case asperity::json)
add_executable(membrane_participant examples/membrane_participant.cpp)
target_link_libraries(membrane_participant PRIVATE asperity_coupling_examples asperity_coupling_toys asperity_fem)
add_executable(tube_participant examples/elastic_tube/tube_participant.cpp examples/elastic_tube/tube.cpp)
target_link_libraries(tube_participant PRIVATE asperity_coupling_examples asperity_fem)
add_executable(tube_solid_alt examples/elastic_tube/tube_solid_alt.cpp)
target_link_libraries(tube_solid_alt PRIVATE asperity_coupling_case)
