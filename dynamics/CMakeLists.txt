# dynamics: Simbody plants, sample-and-hold stepping, the continuous model at the current state.
# URDF input (robot/UrdfReader.cpp): urdfdom parses the file (Debian liburdfdom-dev, its CMake
# package); TinyXML, urdfdom's own XML parser, reads the file's element order and tree outline,
# which urdfdom's name-sorted maps lose. Both are private: no lpctl header includes them.
find_package(urdfdom REQUIRED CONFIG)
find_path(TINYXML_INCLUDE_DIR tinyxml.h REQUIRED)
find_library(TINYXML_LIBRARY tinyxml REQUIRED)
lpctl_add_library(dynamics dynamics SOURCES *.cpp detail/*.cpp robot/*.cpp
  PUBLIC_LINK Eigen3::Eigen PRIVATE_LINK SimTKsimbody urdfdom::urdfdom_model ${TINYXML_LIBRARY}
  HEADER_EXCLUDE detail)
target_include_directories(lpctl_dynamics SYSTEM PRIVATE ${TINYXML_INCLUDE_DIR})
# Debian's Simbody is built WITHOUT NDEBUG, and some of its inline classes change layout with
# NDEBUG (SimTK::CacheEntryInfo has debug-only members in StateImpl.h). A Release TU that includes
# Simbody headers with -DNDEBUG therefore violates the ODR and crashes inside realizeTopology().
# Compile our Simbody-facing sources with NDEBUG undefined (Eigen's asserts stay off).
target_compile_options(lpctl_dynamics PRIVATE -UNDEBUG)
target_compile_definitions(lpctl_dynamics PRIVATE EIGEN_NO_DEBUG)
