# A participant written outside asperity's tree, built against the installed coupling package:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<install prefix> && cmake --build build
cmake_minimum_required(VERSION 3.16)
project(two_springs LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(asperity_coupling REQUIRED)
add_executable(two_springs two_springs.cpp)
target_link_libraries(two_springs PRIVATE asperity::coupling)
