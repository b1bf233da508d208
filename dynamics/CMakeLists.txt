# dynamics: Simbody plants, sample-and-hold stepping, the continuous model at the current state.
lpctl_add_library(dynamics dynamics SOURCES *.cpp detail/*.cpp robot/*.cpp
  PUBLIC_LINK Eigen3::Eigen PRIVATE_LINK SimTKsimbody HEADER_EXCLUDE detail)
# Debian's Simbody is built WITHOUT NDEBUG, and some of its inline classes change layout with
# NDEBUG (SimTK::CacheEntryInfo has debug-only members in StateImpl.h). A Release TU that includes
# Simbody headers with -DNDEBUG therefore violates the ODR and crashes inside realizeTopology().
# Compile our Simbody-facing sources with NDEBUG undefined (Eigen's asserts stay off).
target_compile_options(lpctl_dynamics PRIVATE -UNDEBUG)
target_compile_definitions(lpctl_dynamics PRIVATE EIGEN_NO_DEBUG)
