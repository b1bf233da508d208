# trajectories: reference signals, the task-space circle, two-link inverse kinematics.
file(GLOB TRAJ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(lpctl_trajectories ${TRAJ_SOURCES})
add_library(lpctl::trajectories ALIAS lpctl_trajectories)
set_target_properties(lpctl_trajectories PROPERTIES EXPORT_NAME trajectories OUTPUT_NAME lpctl_trajectories)
target_include_directories(lpctl_trajectories PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/lpctl>)
target_link_libraries(lpctl_trajectories PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:lpctl_warnings>)
install(TARGETS lpctl_trajectories EXPORT lpctlTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lpctl/trajectories
  FILES_MATCHING PATTERN "*.h")
