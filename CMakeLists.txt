# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.16)
project(aug VERSION 0.1.0 DESCRIPTION "Sliding-mode pitch and buoyancy control for underwater gliders"
        LANGUAGES CXX)

option(AUG_BUILD_TESTS "Build the Catch2 test suite" ON)
option(AUG_BUILD_APPS "Build the aug_trim / aug_sim executables" ON)
option(AUG_WITH_SUNDIALS "Build the SUNDIALS CVODE stepper (needed by aug_sim)" ON)
option(AUG_SANITIZE "Build tests and apps with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(AUG_BUILD_C_API "Build the C interface (static library libaug_c)" ON)
option(AUG_BUILD_BENCHMARKS "Build the Google Benchmark programs in bench/" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

# --- the header-only library: Eigen and the standard library only -------------------------------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(aug INTERFACE)
add_library(aug::aug ALIAS aug)
target_include_directories(aug INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(aug INTERFACE Eigen3::Eigen)
target_compile_features(aug INTERFACE cxx_std_17)

# --- warnings (and sanitizers) for the project's own targets, never exported ----------------------
add_library(aug_project_options INTERFACE)
target_compile_options(aug_project_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Werror)
# GCC's SLP vectoriser packs the model's scalar arithmetic (forces, Cramer's rule) into SSE2 pairs
# with more shuffles than it saves: without it a simulated sample takes ~7 % fewer cycles (perf
# stat, docs/benchmarks.md); loops are still vectorised, results are bit-identical.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(aug_project_options INTERFACE -fno-tree-slp-vectorize)
endif()
if(AUG_SANITIZE)
  target_compile_options(aug_project_options INTERFACE -fsanitize=address,undefined
                                                       -fno-sanitize-recover=all -fno-omit-frame-pointer)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12's -fsanitize=address makes -Wmaybe-uninitialized fire inside libstdc++ <regex>
    # (used by Catch2); keep it a warning there.
    target_compile_options(aug_project_options INTERFACE -Wno-error=maybe-uninitialized)
  endif()
  target_link_options(aug_project_options INTERFACE -fsanitize=address,undefined)
endif()

# --- the CVODE stepper (sim layer) -----------------------------------------------------------------
if(AUG_WITH_SUNDIALS)
  find_package(SUNDIALS 6 REQUIRED CONFIG)
  add_library(aug_cvode INTERFACE)
  add_library(aug::cvode ALIAS aug_cvode)
  target_link_libraries(aug_cvode INTERFACE aug SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
                                            SUNDIALS::sunmatrixdense_shared
                                            SUNDIALS::sunlinsoldense_shared)
endif()

if(AUG_BUILD_APPS)
  add_subdirectory(apps)
endif()

if(AUG_BUILD_C_API AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/capi/CMakeLists.txt)
  add_subdirectory(capi)
endif()

if(AUG_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

if(AUG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# --- install and the exported CMake package --------------------------------------------------------
include(CMakePackageConfigHelpers)
install(DIRECTORY include/aug DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY data/scenarios DESTINATION ${CMAKE_INSTALL_DATADIR}/aug)
install(TARGETS aug EXPORT augTargets)
install(EXPORT augTargets NAMESPACE aug:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/aug)
configure_package_config_file(cmake/augConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/augConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/aug)
# Header-only unless the C interface (a static library) is part of the package.
if(TARGET aug_c)
  set(aug_arch_option "")
else()
  set(aug_arch_option ARCH_INDEPENDENT)
endif()
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/augConfigVersion.cmake
                                 COMPATIBILITY SameMajorVersion ${aug_arch_option})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/augConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/augConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/aug)
