// lpctl._lpctl — the extension module behind `import lpctl` (python/lpctl/__init__.py is the
// public face). Registers the GLPK and CLP reference solvers once, as the lpctl executable does.
#include "Bindings.h"
#include "lp/reference/ReferenceSolvers.h"

PYBIND11_MODULE(_lpctl, m) {
  m.doc() = "lpctl's C++ core: scenario runs, the LP interface (lpctl.lp) and the tracking LPs.";
  m.attr("__version__") = LPCTL_VERSION;  // the CMake project's version
  lp::registerReferenceSolvers();
  lpctl_python::bindRun(m);
  pybind11::module_ lp = m.def_submodule("lp", "lpctl.lp: Model, read_mps, Solver");
  lpctl_python::bindLp(lp);
  lpctl_python::bindTracking(m);
}
