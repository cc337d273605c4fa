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
