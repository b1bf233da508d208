# app: scenarios, controllers (LP, LQR), recording, CSV/JSON/plot output, and the lpctl CLI.
# Everything but main.cpp goes into a library so that tests can drive scenarios directly.
lpctl_add_library(app app STATIC INTERNAL EXCLUDE_SOURCES main.cpp
  PUBLIC_LINK lpctl_lp lpctl_lp_reference lpctl_dynamics lpctl_trajectories
              Boost::program_options Eigen3::Eigen)
add_executable(lpctl main.cpp)
target_link_libraries(lpctl PRIVATE lpctl_app lpctl_warnings)
install(TARGETS lpctl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
