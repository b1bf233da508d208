cmake_minimum_required(VERSION 3.22)
project(lpctl VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the controller's solve times are part of what we report.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(LPCTL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(LPCTL_BUILD_BENCH "Build the benchmarks (Google Benchmark)" ON)
option(LPCTL_WITH_REFERENCE_SOLVERS "Build the GLPK and CLP adapters (tests, benchmarks)" ON)
option(LPCTL_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer (CI's second test run)" OFF)
option(LPCTL_BUILD_PYTHON "Build the Python module lpctl (pybind11) when Python 3's development files and pybind11 are found" ON)
option(LPCTL_FUZZ "libFuzzer targets fuzz_mps, fuzz_config, fuzz_plot_csv, fuzz_urdf (clang; implies LPCTL_SANITIZE)" OFF)

# Sanitizers for every target of ours (Simbody, GLPK, CLP stay as installed): any report ends the
# program (-fno-sanitize-recover=all), so a test or a fuzz input with undefined behaviour fails.
if(LPCTL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "LPCTL_FUZZ needs clang (libFuzzer), e.g. CXX=clang++-14")
  endif()
  set(LPCTL_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(LPCTL_SANITIZE)
  # -O1 (after the build type's -O3): the sanitizers' advice, and half the compile time.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g1 -O1)
  add_link_options(-fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # gcc 12 at -O1 with ASan warns maybe-uninitialized inside libstdc++'s <regex> (a false
    # positive in std::function's storage); the Release build keeps the warning.
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

include(GNUInstallDirs)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(Simbody 3.7 REQUIRED CONFIG)
find_package(nlohmann_json 3.2 REQUIRED)  # the run's JSON summary (app/ only)
# librsvg + cairo: the PNG of every figure, rendered from its SVG (app/output/Png.cpp only).
find_package(PkgConfig REQUIRED)
pkg_check_modules(RSVG REQUIRED IMPORTED_TARGET librsvg-2.0>=2.52 cairo)

# Warnings for our own targets only (Simbody/Eigen come in as system includes).
add_library(lpctl_warnings INTERFACE)
target_compile_options(lpctl_warnings INTERFACE -Wall -Wextra)

if(LPCTL_WITH_REFERENCE_SOLVERS)
  find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
  find_library(GLPK_LIBRARY glpk REQUIRED)
  find_path(CLP_INCLUDE_DIR ClpSimplex.hpp PATH_SUFFIXES coin REQUIRED)
  find_library(CLP_LIBRARY Clp REQUIRED)
  find_library(COINUTILS_LIBRARY CoinUtils REQUIRED)
endif()

# lpctl_add_library(): the library boilerplate shared by the source folders.
include(cmake/LpctlLibrary.cmake)

add_subdirectory(lp)
add_subdirectory(trajectories)
add_subdirectory(dynamics)
add_subdirectory(app)

if(LPCTL_BUILD_TESTS)
  enable_testing()
endif()
# The Python module (python/CMakeLists.txt): skipped with a message when Python 3's development
# files, NumPy or pybind11 are missing, so the C++ build never depends on them. Before tests/:
# the consumer test also checks the installed module.
if(LPCTL_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(LPCTL_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(LPCTL_BUILD_TESTS OR LPCTL_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(LPCTL_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Exported CMake package: find_package(lpctl) -> lpctl::lp, lpctl::dynamics, lpctl::trajectories
include(CMakePackageConfigHelpers)
install(EXPORT lpctlTargets NAMESPACE lpctl:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lpctl)
configure_package_config_file(cmake/lpctlConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/lpctlConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lpctl)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/lpctlConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lpctlConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/lpctlConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lpctl)
