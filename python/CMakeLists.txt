# python/: the Python module `lpctl` (issue 21), pybind11 bindings of lpctl's own code only:
#   src/      the extension module lpctl._lpctl (runs, the LP interface, the tracking LPs)
#   lpctl/    the pure-Python layer (lpctl.run's option conversion, the run result, read_run)
#   tests/    pytest suites, registered with CTest (label python)
#   bench/    benchmarks (binding overhead, HorizonLp against SciPy's HiGHS); not run by CTest
# The module is built into build/python/lpctl (usable with PYTHONPATH=build/python) and installed
# by `cmake --install` into LPCTL_PYTHON_INSTALL_DIR (default: the site-packages of the
# interpreter it was built for under the install prefix; see below).
#
# Debian's interpreter (/usr/bin/python3, with python3-dev, python3-numpy, pybind11-dev) is the
# default even when another python3 comes first on PATH (pyenv): its NumPy and pytest are the
# ones scripts/setup.sh installs.
if(LPCTL_SANITIZE)
  # An extension built with ASan only loads into a Python started with LD_PRELOAD=libasan; the
  # sanitizer suite covers the same C++ through its GoogleTest areas.
  message(STATUS "lpctl Python module: skipped (LPCTL_SANITIZE builds do not build it)")
  return()
endif()
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python 3 interpreter the module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development NumPy)
if(Python3_FOUND AND Python3_NumPy_FOUND)
  find_package(pybind11 CONFIG)
endif()
if(NOT Python3_FOUND OR NOT Python3_NumPy_FOUND OR NOT pybind11_FOUND)
  message(STATUS "lpctl Python module: skipped (needs Python 3 development files, NumPy and pybind11: "
                 "scripts/setup.sh installs python3-dev python3-numpy pybind11-dev)")
  return()
endif()
message(STATUS "lpctl Python module: for ${Python3_EXECUTABLE} (${Python3_VERSION}), pybind11 ${pybind11_VERSION}")

set(LPCTL_PYTHON_DIR ${CMAKE_CURRENT_BINARY_DIR}/lpctl)
file(GLOB module_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no LTO link (minutes on the shared 2-core machine, for no measured gain).
pybind11_add_module(lpctl_python MODULE NO_EXTRAS ${module_sources})
set_target_properties(lpctl_python PROPERTIES OUTPUT_NAME _lpctl LIBRARY_OUTPUT_DIRECTORY ${LPCTL_PYTHON_DIR})
target_link_libraries(lpctl_python PRIVATE lpctl_app lpctl_warnings)
target_compile_definitions(lpctl_python PRIVATE LPCTL_VERSION="${PROJECT_VERSION}")

# The pure-Python files beside the extension, copied at build time (edits need no reconfigure).
file(GLOB python_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lpctl/*.py)
add_custom_target(lpctl_python_files ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${LPCTL_PYTHON_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${python_files} ${LPCTL_PYTHON_DIR}
  DEPENDS ${python_files}
  COMMENT "Copying the lpctl Python files into ${LPCTL_PYTHON_DIR}")
add_dependencies(lpctl_python lpctl_python_files)

# Install destination: the interpreter's own site-packages for the install prefix, as a path
# relative to it, so that `cmake --install` honours --prefix (the consumer test installs into a
# temporary prefix: an absolute Python3_SITEARCH, /usr/lib/python3/dist-packages, would write into
# the system's packages). With the default prefix /usr/local that is Debian's
# /usr/local/lib/python3.11/dist-packages, on the interpreter's sys.path; another prefix needs
# PYTHONPATH. -DLPCTL_PYTHON_INSTALL_DIR=<absolute path> (e.g. ${Python3_SITEARCH}) overrides it.
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
  OUTPUT_VARIABLE python_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
if(python_platlib MATCHES "^${CMAKE_INSTALL_PREFIX}/(.+)$")
  set(python_install_default ${CMAKE_MATCH_1})
else()
  set(python_install_default lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
endif()
set(LPCTL_PYTHON_INSTALL_DIR ${python_install_default} CACHE PATH
    "Where `cmake --install` puts the lpctl Python package (relative: under the install prefix)")
install(TARGETS lpctl_python LIBRARY DESTINATION ${LPCTL_PYTHON_INSTALL_DIR}/lpctl)
install(FILES ${python_files} DESTINATION ${LPCTL_PYTHON_INSTALL_DIR}/lpctl)

# One CTest entry per pytest file, run from the build tree. pytest exits 5 when it collects no
# test, which CTest counts as a failure like any non-zero exit: a suite cannot vanish silently.
if(LPCTL_BUILD_TESTS)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file IN LISTS python_tests)
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME python_${test_name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(python_${test_name} PROPERTIES LABELS python
      ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};LPCTL_EXECUTABLE=$<TARGET_FILE:lpctl>;LPCTL_TEST_DATA_DIR=${PROJECT_SOURCE_DIR}/tests/data;MPLBACKEND=Agg")
  endforeach()
  # The examples, quickly (CI runs both).
  file(GLOB python_examples CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/python/*.py)
  foreach(example IN LISTS python_examples)
    get_filename_component(example_name ${example} NAME_WE)
    add_test(NAME python_example_${example_name}
             COMMAND ${Python3_EXECUTABLE} ${example} --quick --out ${CMAKE_CURRENT_BINARY_DIR}/example-output)
    set_tests_properties(python_example_${example_name} PROPERTIES LABELS python
      ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};MPLBACKEND=Agg")
  endforeach()
endif()
