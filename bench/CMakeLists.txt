# Benchmarks: timings live here, never in tests. Google Benchmark (Debian libbenchmark-dev).
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE lpctl_app benchmark::benchmark lpctl_warnings)
  target_compile_definitions(${name} PRIVATE LPCTL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
