# lp: the LP model, MPS reader, in-house simplex and the tracking-LP formulation.
# Pure linear algebra: no Simbody, no I/O beyond the MPS reader.
file(GLOB LP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(lpctl_lp ${LP_SOURCES})
add_library(lpctl::lp ALIAS lpctl_lp)
set_target_properties(lpctl_lp PROPERTIES EXPORT_NAME lp OUTPUT_NAME lpctl_lp)
target_include_directories(lpctl_lp PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/lpctl>)
target_link_libraries(lpctl_lp PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:lpctl_warnings>)
install(TARGETS lpctl_lp EXPORT lpctlTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lpctl/lp
  FILES_MATCHING PATTERN "*.h" PATTERN "reference" EXCLUDE)

# GLPK and CLP behind lp::Solver, plus the solver factory (lp::makeSolver). Reference solvers are
# for tests, benchmarks and `lpctl lp --solver`; never the controller's default.
file(GLOB LP_REFERENCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.cpp)
add_library(lpctl_lp_reference STATIC ${LP_REFERENCE_SOURCES})
target_link_libraries(lpctl_lp_reference PUBLIC lpctl_lp PRIVATE lpctl_warnings)
if(LPCTL_WITH_REFERENCE_SOLVERS)
  target_compile_definitions(lpctl_lp_reference PRIVATE LPCTL_WITH_REFERENCE_SOLVERS=1)
  target_include_directories(lpctl_lp_reference SYSTEM PRIVATE ${GLPK_INCLUDE_DIR} ${CLP_INCLUDE_DIR})
  target_link_libraries(lpctl_lp_reference PRIVATE ${GLPK_LIBRARY} ${CLP_LIBRARY} ${COINUTILS_LIBRARY})
endif()
