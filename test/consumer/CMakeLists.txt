# SPDX-License-Identifier: GPL-3.0-or-later
# A separate project that uses an installed FlowRep exactly as a user would:
#   cmake -S test/consumer -B <dir> -DCMAKE_PREFIX_PATH=<FlowRep install prefix>
# Driven by test/consumer/run_consumer_test.cmake (ctest: find_package_*).
cmake_minimum_required(VERSION 3.16)
project(FlowRepConsumer LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# FLOWREP_EXPECTED_VERSION: set by the test driver, so the version file is checked too.
find_package(FlowRep ${FLOWREP_EXPECTED_VERSION} EXACT REQUIRED)
message(STATUS "FlowRep ${FlowRep_VERSION} found in ${FlowRep_DIR}")

add_executable(flowrep_consumer consumer.cpp)
target_link_libraries(flowrep_consumer PRIVATE FlowRep::FlowRep)
