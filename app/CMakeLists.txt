# app: scenarios, controllers (LP, LQR), recording, CSV/JSON/plot output, and the lpctl CLI.
# Everything but main.cpp goes into a library so that tests can drive scenarios directly.
file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(lpctl_app STATIC ${APP_SOURCES})
target_include_directories(lpctl_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lpctl_app PUBLIC lpctl_lp lpctl_lp_reference lpctl_dynamics lpctl_trajectories
  Boost::program_options Eigen3::Eigen PRIVATE lpctl_warnings)
add_executable(lpctl main.cpp)
target_link_libraries(lpctl PRIVATE lpctl_app lpctl_warnings)
install(TARGETS lpctl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
