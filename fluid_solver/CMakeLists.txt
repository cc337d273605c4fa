# fluid_solver: CutFEM incompressible Navier-Stokes on a cut background grid. The physics library
# (geometry engine, kernels, field, the case's fluid) and the app library (monitors, the coupling
# adapter, the standalone run); the executable links the app library.
find_package(Boost REQUIRED)
add_library(asperity_fluid body_motion.cpp contact_closure.cpp cut_geometry.cpp cut_topology.cpp fluid_case.cpp fluid_field.cpp fluid_field_results.cpp fluid_restart.cpp
            manufactured.cpp)
target_include_directories(asperity_fluid PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(asperity_fluid PUBLIC asperity_fem asperity_config Boost::headers)
# Boost 1.74 rescales coordinates to integers inside Booleans by default, which loses ~1e-9 of
# the bounding box: cut fractions below that vanish (tested). Exact floating-point overlay instead.
target_compile_definitions(asperity_fluid PUBLIC BOOST_GEOMETRY_NO_ROBUSTNESS)
add_library(asperity_fluid_app fluid_adapter.cpp monitors.cpp run_case.cpp)
target_link_libraries(asperity_fluid_app PUBLIC asperity_fluid asperity_app)
add_executable(fluid_solver main.cpp)
target_link_libraries(fluid_solver PRIVATE asperity_fluid_app)
