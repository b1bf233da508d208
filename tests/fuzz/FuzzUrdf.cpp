// libFuzzer target: the URDF reader (dynamics::readUrdfText: TinyXML outline, urdfdom, validation).
// Contract under test: any text either reads into a RobotDescription that keeps the promises of
// RobotDescription.h (checked below), or is rejected with std::invalid_argument (one line naming
// the input); anything else (another exception, a crash, a sanitizer report, a leak, a hang) is
// a finding. Whatever urdfdom would crash on must be refused before it sees the text.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "dynamics/robot/UrdfReader.h"

namespace {

// A description the reader returns must be one the plant can build.
void checkDescription(const dynamics::RobotDescription& d) {
  const auto require = [](bool ok) {
    if (!ok) std::abort();
  };
  const int n = d.numJoints();
  require(n > 0 && d.bodies.size() == d.joints.size() && !d.frames.empty());
  for (int b = 0; b < n; ++b) {
    const dynamics::RobotJoint& j = d.joints[static_cast<size_t>(b)];
    require(j.parentBody >= -1 && j.parentBody < n && j.parentBody != b);
    require(std::abs(j.axis.norm() - 1) < 1e-12 && j.X_PJ.matrix().allFinite());
    require(!(j.limits.lower > j.limits.upper) && j.limits.effort >= 0 && j.limits.velocity > 0 && j.damping >= 0);
    const dynamics::RobotBody& body = d.bodies[static_cast<size_t>(b)];
    require(std::isfinite(body.mass) && body.mass >= 0 && body.com.allFinite() && body.inertiaAboutCom.allFinite());
  }
  for (const dynamics::RobotFrame& f : d.frames) {
    require(f.body >= -1 && f.body < n && f.X_BF.matrix().allFinite());
    require(f.parentFrame >= -1 && f.parentFrame < static_cast<int>(d.frames.size()));
  }
  require(d.findFrame(d.rootLink) >= 0 && d.frames[static_cast<size_t>(d.findFrame(d.rootLink))].parentFrame == -1);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    checkDescription(dynamics::readUrdfText(text, "fuzz.urdf"));
  } catch (const std::invalid_argument&) {
    // rejected input: the expected answer to bad text
  }
  return 0;
}
