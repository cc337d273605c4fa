# contact_broker: 2D dual mortar contact (library; the broker participant builds on it).
add_library(asperity_mortar mortar.cpp search.cpp)
target_include_directories(asperity_mortar PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(asperity_mortar PUBLIC asperity_fem asperity::eigen)
