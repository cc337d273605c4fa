# contact_broker: 2D dual mortar contact. The physics library (mortar operators, search), the
# broker participant (its coupling adapter) and the in-process monolithic reference, which links
# the physics libraries only (no coupling, no ZeroMQ, DDS or Protobuf).
add_library(asperity_mortar mortar.cpp search.cpp)
target_include_directories(asperity_mortar PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(asperity_mortar PUBLIC asperity_fem asperity::eigen)
add_executable(contact_broker main.cpp broker_adapter.cpp)
target_link_libraries(contact_broker PRIVATE asperity_mortar asperity_app)
add_executable(contact_monolithic monolithic_main.cpp monolithic.cpp)
target_link_libraries(contact_monolithic PRIVATE asperity_mortar asperity_solid asperity::json)
