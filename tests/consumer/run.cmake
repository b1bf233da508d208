# cmake -P script behind the CTest entry `consumer`: installs the lpctl build tree BUILD_DIR into a
# fresh prefix under WORK_DIR, configures and builds tests/consumer against it with
# find_package(lpctl), runs the consumer, and checks the installed lpctl executable.
foreach(v BUILD_DIR SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "consumer: -D${v}=... is required")
  endif()
endforeach()
set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "consumer: ${what} failed (${rc})\n${out}\n${err}")
  endif()
  message(STATUS "consumer: ${what}: ok")
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

run_step("install into ${prefix}" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(f bin/lpctl include/lpctl/lp/model/Model.h include/lpctl/lp/solver/Solver.h
          include/lpctl/lp/simplex/Simplex.h include/lpctl/lp/tracking/TrackingLp.h
          include/lpctl/dynamics/Plant.h include/lpctl/trajectories/Reference.h)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "consumer: the install lacks ${f}")
  endif()
endforeach()
if(EXISTS ${prefix}/include/lpctl/lp/reference)
  message(FATAL_ERROR "consumer: the internal adapters lp/reference/ were installed")
endif()
file(GLOB_RECURSE configs ${prefix}/*/lpctlConfig.cmake)
if(NOT configs)
  message(FATAL_ERROR "consumer: the install has no lpctlConfig.cmake")
endif()

# The Python module (when built, PYTHON_EXECUTABLE set): inside the prefix (never the system's
# site-packages) and importable from there, running a scenario.
if(PYTHON_EXECUTABLE)
  if(IS_ABSOLUTE "${PYTHON_INSTALL_DIR}")
    message(STATUS "consumer: the Python module installs to the absolute ${PYTHON_INSTALL_DIR}: not checked")
  elseif(NOT EXISTS ${prefix}/${PYTHON_INSTALL_DIR}/lpctl/__init__.py)
    message(FATAL_ERROR "consumer: the install lacks ${PYTHON_INSTALL_DIR}/lpctl/__init__.py")
  else()
    run_step("installed Python module" ${CMAKE_COMMAND} -E env PYTHONPATH=${prefix}/${PYTHON_INSTALL_DIR}
      ${PYTHON_EXECUTABLE} -c "import lpctl; assert lpctl.__file__.startswith('${prefix}'), lpctl.__file__; print(lpctl.run('mass', duration=0.01))")
  endif()
endif()

# Only the fresh prefix may provide lpctl: no package registry, no build tree.
run_step("configure" ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build -DCMAKE_BUILD_TYPE=Release
  -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
string(REGEX MATCHALL "consumer: [^\n]*" notes "${step_output}")
foreach(n ${notes})
  message(STATUS "${n}")
endforeach()
if(NOT step_output MATCHES "lpctl package from ${prefix}")
  message(FATAL_ERROR "consumer: lpctl was not found in ${prefix}:\n${step_output}")
endif()
run_step("build" ${CMAKE_COMMAND} --build ${WORK_DIR}/build -j2)
run_step("run" ${WORK_DIR}/build/consumer)
message(STATUS "${step_output}")
run_step("run consumer_lp (lpctl::lp and Eigen only)" ${WORK_DIR}/build/consumer_lp)
message(STATUS "${step_output}")
run_step("installed lpctl --help" ${prefix}/bin/lpctl --help)
if(NOT step_output MATCHES "arm-circle")
  message(FATAL_ERROR "consumer: installed lpctl --help does not list the scenarios")
endif()
file(REMOVE_RECURSE ${WORK_DIR})
