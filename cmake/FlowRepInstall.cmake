# SPDX-License-Identifier: GPL-3.0-or-later
# Install the headers and an exported package so that another project can
#   find_package(FlowRep) and target_link_libraries(app FlowRep::FlowRep).
# Everything here is in the install component FlowRep_Development, so
#   cmake --install <build> --component FlowRep_Development --prefix <dir>
# installs the package without needing any program of the build tree to be built
# (test/consumer/ does exactly that).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(FLOWREP_INSTALL_COMPONENT FlowRep_Development)
# IO/viewer/ holds the JavaScript that cmake/FlowRepViewerAssets.cmake embeds: not installed.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/FlowRep/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        COMPONENT ${FLOWREP_INSTALL_COMPONENT} FILES_MATCHING PATTERN "*.h" PATTERN "viewer" EXCLUDE)
# The generated header of cmake/FlowRepViewerAssets.cmake (the JavaScript of network.html).
install(DIRECTORY ${FLOWREP_GENERATED_INCLUDE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        COMPONENT ${FLOWREP_INSTALL_COMPONENT} FILES_MATCHING PATTERN "*.h")
install(TARGETS FlowRep EXPORT FlowRepTargets COMPONENT ${FLOWREP_INSTALL_COMPONENT})

set(FLOWREP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/FlowRep)
install(EXPORT FlowRepTargets NAMESPACE FlowRep:: DESTINATION ${FLOWREP_CMAKE_DIR}
        COMPONENT ${FLOWREP_INSTALL_COMPONENT})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/FlowRepConfig.cmake.in
  ${PROJECT_BINARY_DIR}/FlowRepConfig.cmake INSTALL_DESTINATION ${FLOWREP_CMAKE_DIR})
# Header-only, so ARCH_INDEPENDENT. Before 1.0 the API may break between minor
# versions: a request for 0.1 must not accept 0.2 (SameMajorVersion would).
write_basic_package_version_file(${PROJECT_BINARY_DIR}/FlowRepConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/FlowRepConfig.cmake
              ${PROJECT_BINARY_DIR}/FlowRepConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/FlowRepDependencies.cmake
        DESTINATION ${FLOWREP_CMAKE_DIR} COMPONENT ${FLOWREP_INSTALL_COMPONENT})
