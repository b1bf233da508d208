# app: the lpctl command line and what it runs, one subfolder per part:
#   cli/        command line, option parsing, config files
#   scenarios/  the simulation scenarios (one descriptor per scenario) and their registry
#   control/    controllers (LP, LQR) and the Riccati solver
#   run/        the closed loop and its in-memory record
#   output/     CSV, JSON, run summary, SVG, the plot and its PNG (librsvg, pkg-config librsvg-2.0)
#   studies/    studies built on many runs (the runtime study)
# Everything but main.cpp goes into a library so that tests can drive scenarios directly.
lpctl_add_library(app app STATIC INTERNAL
  SOURCES cli/*.cpp scenarios/*.cpp control/*.cpp run/*.cpp output/*.cpp studies/*.cpp
  PUBLIC_LINK lpctl_lp lpctl_lp_reference lpctl_dynamics lpctl_trajectories
              Boost::program_options Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE_LINK PkgConfig::RSVG)
add_executable(lpctl main.cpp)
target_link_libraries(lpctl PRIVATE lpctl_app lpctl_warnings)
install(TARGETS lpctl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The shipped robot models (issue 19): `--urdf models/ur5.urdf` also works away from the source
# tree's root, and the installed lpctl finds them under share/lpctl/models.
target_compile_definitions(lpctl_app PRIVATE
  LPCTL_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
  LPCTL_INSTALLED_MODELS_DIR="${CMAKE_INSTALL_FULL_DATADIR}/lpctl/models")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/lpctl/models
        FILES_MATCHING PATTERN "*.urdf")
