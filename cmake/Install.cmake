# `cmake --install build [--prefix DIR]` installs the coupling core for other people's codes: the
# shared libraries libasperity_coupling and libasperity_base, their public headers under
# include/asperity/, and a CMake package:
#   find_package(asperity_coupling REQUIRED)
#   target_link_libraries(my_solver PRIVATE asperity::coupling)
# (docs/coupling.md, "Couple your own solver"; tests/install builds a participant against it).
include(CMakePackageConfigHelpers)
set(asperity_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/asperity_coupling)
install(TARGETS asperity_base asperity_coupling EXPORT asperity_coupling_targets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/asperity)
# The public headers: what participant.hpp includes, and nothing that shows a transport.
install(FILES base/errors.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/asperity/base)
install(FILES coupling_lib/core/participant.hpp coupling_lib/core/config.hpp coupling_lib/core/records.hpp
              coupling_lib/core/errors.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/asperity/coupling_lib/core)
install(EXPORT asperity_coupling_targets NAMESPACE asperity:: DESTINATION ${asperity_cmake_dir})
file(WRITE ${CMAKE_BINARY_DIR}/asperity_couplingConfig.cmake.in [=[
@PACKAGE_INIT@
# asperity's coupling core: the participant API (ZeroMQ + Protobuf transport and Cyclone DDS
# discovery are inside the shared library; nothing else is needed to link it).
include("${CMAKE_CURRENT_LIST_DIR}/asperity_coupling_targets.cmake")
check_required_components(asperity_coupling)
]=])
configure_package_config_file(${CMAKE_BINARY_DIR}/asperity_couplingConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/asperity_couplingConfig.cmake
                              INSTALL_DESTINATION ${asperity_cmake_dir})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/asperity_couplingConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/asperity_couplingConfig.cmake ${CMAKE_BINARY_DIR}/asperity_couplingConfigVersion.cmake
        DESTINATION ${asperity_cmake_dir})
