# A tiny project that uses an installed lpctl through find_package(lpctl), as a user would.
# Built and run by the CTest entry `consumer` (tests/cmake/consumer.cmake, tests/consumer/run.cmake).
cmake_minimum_required(VERSION 3.22)
project(lpctl_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(lpctl 0.1 REQUIRED CONFIG)
message(STATUS "consumer: lpctl package from ${lpctl_DIR}")

foreach(t lpctl::lp lpctl::dynamics lpctl::trajectories)
  if(NOT TARGET ${t})
    message(FATAL_ERROR "consumer: find_package(lpctl) did not define ${t}")
  endif()
endforeach()

# Simbody stays a private dependency of lpctl::dynamics: the static library still needs it on the
# link line (LINK_ONLY), but its headers must not reach us.
get_target_property(dyn_type lpctl::dynamics TYPE)
get_target_property(dyn_links lpctl::dynamics INTERFACE_LINK_LIBRARIES)
get_target_property(dyn_includes lpctl::dynamics INTERFACE_INCLUDE_DIRECTORIES)
string(REPLACE ";" " " dyn_links_text "${dyn_links}")
message(STATUS "consumer: lpctl::dynamics is a ${dyn_type}, interface links: ${dyn_links_text}")
if(dyn_type STREQUAL "STATIC_LIBRARY" AND NOT dyn_links MATCHES "\\$<LINK_ONLY:SimTKsimbody>")
  message(FATAL_ERROR "consumer: static lpctl::dynamics must carry Simbody as LINK_ONLY, has: ${dyn_links}")
endif()
if(dyn_type STREQUAL "SHARED_LIBRARY" AND dyn_links MATCHES "SimTK")
  message(FATAL_ERROR "consumer: shared lpctl::dynamics must not expose Simbody, has: ${dyn_links}")
endif()
if(dyn_includes MATCHES "[Ss]imbody")
  message(FATAL_ERROR "consumer: Simbody include folders leak through lpctl::dynamics: ${dyn_includes}")
endif()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE lpctl::lp lpctl::dynamics lpctl::trajectories)

# The controller as a library without Simbody: lpctl::lp (and the Eigen it brings) only.
# tests/support/CountingMalloc.h counts its heap allocations.
add_executable(consumer_lp tracking_lp_only.cpp)
target_link_libraries(consumer_lp PRIVATE lpctl::lp)
target_include_directories(consumer_lp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
