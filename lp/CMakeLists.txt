# lp: the LP library in layer folders (include paths "lp/<layer>/<File>.h"):
#   model/     Model, MPS reader, KKT check          solver/    the Solver interface, Status, Basis
#   factor/    the basis LU (BasisFactor)            simplex/   the in-house simplex and its parts
#   tracking/  the tracking-LP formulations          reference/ GLPK and CLP adapters (below)
# Pure linear algebra: no Simbody, no I/O beyond the MPS reader.
lpctl_add_library(lp lp
  SOURCES model/*.cpp solver/*.cpp factor/*.cpp simplex/*.cpp tracking/*.cpp
  PUBLIC_LINK Eigen3::Eigen HEADER_EXCLUDE reference)

# GLPK and CLP behind lp::Solver, plus the solver factory (lp::makeSolver). Reference solvers are
# for tests, benchmarks and `lpctl lp --solver`; never the controller's default.
lpctl_add_library(lp_reference lp STATIC INTERNAL SOURCES reference/*.cpp PUBLIC_LINK lpctl_lp)
if(LPCTL_WITH_REFERENCE_SOLVERS)
  target_compile_definitions(lpctl_lp_reference PRIVATE LPCTL_WITH_REFERENCE_SOLVERS=1)
  target_include_directories(lpctl_lp_reference SYSTEM PRIVATE ${GLPK_INCLUDE_DIR} ${CLP_INCLUDE_DIR})
  target_link_libraries(lpctl_lp_reference PRIVATE ${GLPK_LIBRARY} ${CLP_LIBRARY} ${COINUTILS_LIBRARY})
endif()
