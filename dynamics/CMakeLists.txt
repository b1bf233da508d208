# dynamics: Simbody plants, sample-and-hold stepping, the continuous model at the current state.
file(GLOB DYN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/detail/*.cpp)
add_library(lpctl_dynamics ${DYN_SOURCES})
add_library(lpctl::dynamics ALIAS lpctl_dynamics)
set_target_properties(lpctl_dynamics PROPERTIES EXPORT_NAME dynamics OUTPUT_NAME lpctl_dynamics)
target_include_directories(lpctl_dynamics PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/lpctl>)
# Debian's Simbody is built WITHOUT NDEBUG, and some of its inline classes change layout with
# NDEBUG (SimTK::CacheEntryInfo has debug-only members in StateImpl.h). A Release TU that includes
# Simbody headers with -DNDEBUG therefore violates the ODR and crashes inside realizeTopology().
# Compile our Simbody-facing sources with NDEBUG undefined (Eigen's asserts stay off).
target_compile_options(lpctl_dynamics PRIVATE -UNDEBUG)
target_compile_definitions(lpctl_dynamics PRIVATE EIGEN_NO_DEBUG)
target_link_libraries(lpctl_dynamics PUBLIC Eigen3::Eigen PRIVATE SimTKsimbody $<BUILD_INTERFACE:lpctl_warnings>)
install(TARGETS lpctl_dynamics EXPORT lpctlTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lpctl/dynamics
  FILES_MATCHING PATTERN "*.h" PATTERN "detail" EXCLUDE)
