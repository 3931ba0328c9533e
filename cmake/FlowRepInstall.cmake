# SPDX-License-Identifier: GPL-3.0-or-later
# Install the headers and an exported package so that another project can
#   find_package(FlowRep) and target_link_libraries(app FlowRep::FlowRep).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/FlowRep/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS FlowRep EXPORT FlowRepTargets)

set(FLOWREP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/FlowRep)
install(EXPORT FlowRepTargets NAMESPACE FlowRep:: DESTINATION ${FLOWREP_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/FlowRepConfig.cmake.in
  ${PROJECT_BINARY_DIR}/FlowRepConfig.cmake INSTALL_DESTINATION ${FLOWREP_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/FlowRepConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/FlowRepConfig.cmake
              ${PROJECT_BINARY_DIR}/FlowRepConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/FlowRepDependencies.cmake
        DESTINATION ${FLOWREP_CMAKE_DIR})
