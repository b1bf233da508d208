// dynamics::readUrdfFile / readUrdfText — a fixed-base robot from a URDF file (issue 19), as a
// validated dynamics::RobotDescription (see RobotDescription.h for the frames and units).
//
// urdfdom parses the document; this reader validates what urdfdom does not and turns its
// name-sorted maps back into the file's order. Its log output (console_bridge) is captured for
// the error message and never reaches stdout or stderr.
//
// What becomes of each URDF element
// - `revolute`, `continuous` → a revolute/continuous RobotJoint about the normalised <axis>
//   (default (1, 0, 0), in the joint frame); `prismatic` → a slider along it. `fixed` → no
//   joint: the child link is welded to its parent's body, its <inertial> merged into that body
//   (mass, centre of mass, and the inertia tensor rotated into the body's axes, R I Rᵀ, with R
//   the <inertial><origin rpy>, then moved to the merged centre by the parallel axis theorem).
//   Links welded to the root link are on the ground (body -1): their masses are ignored.
// - URDF rpy = (r, p, y) is the rotation R = Rz(y)·Ry(p)·Rx(r) (fixed axes x, then y, then z).
// - A link without <inertial>, or with mass 0, is a massless frame (an inertia given with mass
//   0 is ignored).
// - Order: `joints` (and `bodies`) are the movable joints in the order the <joint> elements
//   appear in the file, `frames` every link in the order the <link> elements appear.
// - Limits (<limit>): effort → limits.effort (0: unactuated by default, see RobotDescription.h;
//   no <limit>: no bound, +inf); velocity → limits.velocity, where 0 means "no speed bound" (a
//   joint that may not move is a fixed joint; exporters write velocity="0" for "unknown");
//   lower/upper → position bounds for revolute and prismatic joints, where lower == upper == 0
//   (also urdfdom's value when both attributes are absent) means "no position bound" for the
//   same reason; continuous joints never have position bounds. <dynamics damping> → damping;
//   friction, <safety_controller>, <calibration>, <visual>, <collision>, materials and meshes
//   are ignored (a mesh file need not exist).
//
// Refused with std::invalid_argument, one line "SOURCE: ELEMENT: what was wrong; what was
// expected", SOURCE the file path (readUrdfText: `sourceName`), ELEMENT e.g. "joint 'elbow'
// (line 12)": an unreadable or empty file, text that is not XML (or has NUL bytes, or elements
// nested deeper than 256), no <robot>, what urdfdom rejects (its first messages are quoted), a
// link or joint without a name or defined twice, an unknown joint type, `floating` and `planar`
// joints (fixed-base robots only), `mimic` joints, a joint naming a missing link, several root
// links, a link with two parents, loops, a negative or non-finite mass, a non-finite number
// anywhere (origins, inertias, axes, limits, damping), an inertia (for a positive mass) that is
// not positive semidefinite or breaks the triangle inequality of its principal moments (both
// with a relative tolerance of 1e-9 of the inertia's trace, for rounding in the file's digits),
// a zero axis on a movable joint, lower above upper or lower == upper ≠ 0, a negative effort,
// velocity or damping, a movable joint whose whole subtree is massless (the mass matrix would be
// singular), and a robot without any movable joint.
//
// Thread safety: the readers may be called from several threads (console_bridge's global output
// handler is swapped under a lock); other console_bridge users' messages logged during a parse
// are swallowed.
#pragma once

#include <string>

#include "dynamics/robot/RobotDescription.h"

namespace dynamics {

// The robot of the URDF file at `path` (description.source = path). A folder or a device (which
// never ends: /dev/zero) is refused as the file's other faults are; a pipe is read to its end.
RobotDescription readUrdfFile(const std::string& path);

// The robot of the URDF document `xml`; `sourceName` names it in messages and becomes
// description.source.
RobotDescription readUrdfText(const std::string& xml, const std::string& sourceName);

// Relative tolerance of the inertia checks (see above): a principal moment may be as low as
// −kInertiaRelativeTolerance·trace, and the triangle inequality may fail by as much.
constexpr double kInertiaRelativeTolerance = 1e-9;

}  // namespace dynamics
