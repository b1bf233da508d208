# CTest entry `consumer`: the exported CMake package works for a project outside this tree
# (install into a temporary prefix, find_package(lpctl), build and run tests/consumer).
# Included from tests/CMakeLists.txt; the work happens in tests/consumer/run.cmake.
# Not in the sanitizer build (its libraries need the sanitizer runtime the consumer does not link).
if(TARGET lpctl_lp AND TARGET lpctl_dynamics AND TARGET lpctl_trajectories AND TARGET lpctl AND NOT LPCTL_SANITIZE)
  add_test(NAME consumer
    COMMAND ${CMAKE_COMMAND}
      -DBUILD_DIR=${PROJECT_BINARY_DIR}
      -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/tests/consumer
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-work
      # The Python module, when built: installed under the prefix, importable from there.
      "-DPYTHON_EXECUTABLE=$<$<TARGET_EXISTS:lpctl_python>:${Python3_EXECUTABLE}>"
      "-DPYTHON_INSTALL_DIR=$<$<TARGET_EXISTS:lpctl_python>:${LPCTL_PYTHON_INSTALL_DIR}>"
      -P ${PROJECT_SOURCE_DIR}/tests/consumer/run.cmake)
  # Installing needs every installed target built; the nested build uses both cores.
  set_tests_properties(consumer PROPERTIES LABELS "install" TIMEOUT 600 RUN_SERIAL TRUE)
endif()
