# One GoogleTest executable per area (tests/<area>/Test*.cpp), each test registered with CTest.
find_package(GTest REQUIRED)
include(GoogleTest)
set(LPCTL_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# lpctl_add_test_area(<area> [REFERENCE_SOLVERS] <libraries>...): REFERENCE_SOLVERS areas get
# tests/TestMain.cpp as main (it registers GLPK and CLP with lp::makeSolver), the others gtest_main.
function(lpctl_add_test_area area)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "REFERENCE_SOLVERS" "" "")
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
  if(NOT sources)
    return()
  endif()
  if(ARG_REFERENCE_SOLVERS)
    list(APPEND sources ${CMAKE_CURRENT_SOURCE_DIR}/TestMain.cpp)
    set(main lpctl_lp_reference)
  else()
    set(main GTest::gtest_main)
  endif()
  add_executable(${area}_tests ${sources})
  target_link_libraries(${area}_tests PRIVATE ${ARG_UNPARSED_ARGUMENTS} GTest::gtest ${main}
                        lpctl_warnings)
  target_compile_definitions(${area}_tests PRIVATE
    LPCTL_TEST_DATA_DIR="${LPCTL_TEST_DATA_DIR}"
    LPCTL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LPCTL_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${area}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${area})
endfunction()

lpctl_add_test_area(lp REFERENCE_SOLVERS lpctl_lp lpctl_lp_reference)
lpctl_add_test_area(dynamics lpctl_dynamics SimTKsimbody)
# Test files that include Simbody's headers: NDEBUG undefined, as lpctl_dynamics (Debian's
# Simbody is built with asserts, and some inline classes change layout with NDEBUG).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/dynamics/TestMatterStages.cpp
                            PROPERTIES COMPILE_OPTIONS -UNDEBUG)
lpctl_add_test_area(trajectories lpctl_trajectories)
lpctl_add_test_area(app REFERENCE_SOLVERS lpctl_app PkgConfig::RSVG)  # glib: GMarkup reads the SVGs

# Extra CTest entries (CLI runs, the installed-package consumer) live in tests/cmake/*.cmake.
file(GLOB extra_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/*.cmake)
foreach(f ${extra_tests})
  include(${f})
endforeach()

# The CLI tests also run the real lpctl executable (LPCTL_BINARY_DIR/app/lpctl).
if(TARGET app_tests AND TARGET lpctl)
  add_dependencies(app_tests lpctl)
endif()
