# contact_broker: 2D dual mortar contact. The physics library (mortar operators, search) and the
# broker participant (its coupling adapter); the monolithic reference is in verification/.
add_library(asperity_mortar mortar.cpp search.cpp interface_newton.cpp)
target_include_directories(asperity_mortar PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(asperity_mortar PUBLIC asperity_fem asperity::eigen)
add_executable(contact_broker main.cpp broker_adapter.cpp)
target_link_libraries(contact_broker PRIVATE asperity_mortar asperity_app)
