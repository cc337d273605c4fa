# verification: in-process monolithic references of coupled scenes. They solve the same discrete
# equations as the partitioned runs, from the same physics libraries (no coupling library, no
# ZeroMQ, DDS or Protobuf), so that a partitioned result can be checked against them.
add_executable(contact_monolithic contact_monolithic_main.cpp contact_monolithic.cpp contact_bodies.cpp)
target_link_libraries(contact_monolithic PRIVATE asperity_mortar asperity_solid asperity_poro asperity::json)
add_executable(fpi_monolithic fpi_monolithic_main.cpp fpi_monolithic.cpp)
target_link_libraries(fpi_monolithic PRIVATE asperity_fluid asperity_poro asperity::json)
