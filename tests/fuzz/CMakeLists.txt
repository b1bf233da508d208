# Fuzz targets (issue 14: "CI finds the next ones"), one source each, run two ways:
#   - LPCTL_FUZZ=ON (clang only): fuzz_mps, fuzz_config, fuzz_plot_csv, fuzz_urdf are libFuzzer programs, the
#     whole build then carries ASan + UBSan (top-level CMakeLists.txt); scripts/fuzz.sh runs them
#     for a bounded time from corpus/<target> (CI: .ci/run).
#   - LPCTL_BUILD_TESTS=ON (any compiler): <target>_replay runs the target once on every seed in
#     corpus/<target> and every kept finding in regressions/<target>, as the CTest entry
#     <target>_inputs (label fuzz).
# An input that fuzzing finds goes into regressions/<target>/ (with the fix), so ctest keeps it.
set(LPCTL_FUZZ_TARGETS fuzz_mps fuzz_config fuzz_plot_csv fuzz_urdf)
set(fuzz_mps_source FuzzMps.cpp)
set(fuzz_mps_libraries lpctl_lp)
set(fuzz_config_source FuzzConfig.cpp)
set(fuzz_config_libraries lpctl_app)
set(fuzz_plot_csv_source FuzzPlotCsv.cpp)
set(fuzz_plot_csv_libraries lpctl_app)
set(fuzz_urdf_source FuzzUrdf.cpp)
set(fuzz_urdf_libraries lpctl_dynamics)

foreach(target IN LISTS LPCTL_FUZZ_TARGETS)
  if(LPCTL_FUZZ)
    add_executable(${target} ${${target}_source})
    target_link_libraries(${target} PRIVATE ${${target}_libraries} lpctl_warnings)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endif()
  if(LPCTL_BUILD_TESTS)
    add_executable(${target}_replay ${${target}_source} ReplayMain.cpp)
    target_link_libraries(${target}_replay PRIVATE ${${target}_libraries} lpctl_warnings)
    add_test(NAME ${target}_inputs
             COMMAND ${target}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}
                     ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
    set_tests_properties(${target}_inputs PROPERTIES LABELS fuzz)
  endif()
endforeach()
