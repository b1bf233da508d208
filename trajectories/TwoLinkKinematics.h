// Planar two-link arm kinematics (forward, Jacobian, inverse with a chosen elbow branch).
//
// Conventions (match dynamics::TwoLinkArm: two Simbody Pin joints about z, arm in the x–y plane):
// - q = [θ1, θ2] in rad; θ1 is the absolute angle of link 1 from the +x axis, θ2 the angle of
//   link 2 relative to link 1; both counter-clockwise positive.
// - End effector p = [l1 cos θ1 + l2 cos(θ1+θ2), l1 sin θ1 + l2 sin(θ1+θ2)] in m, base at origin.
// - Reachable, non-singular set: the open annulus |l1 − l2| < |p| < l1 + l2. The Jacobian is
//   singular exactly at sin θ2 = 0, i.e. on the two boundary circles. Inverse kinematics (and the
//   circle reference) rejects points within a margin of those circles:
//       |l1 − l2| + m < |p| < l1 + l2 − m,   m = kSingularityMarginRelative · (l1 + l2).
//   With m = 1e-6 (l1+l2), at the margin |sin θ2| is about 3e-3 for l1 = l2 = 1 m, so J⁻¹ has a
//   condition number near 1e3: still accurate in double precision, while closer points would ask
//   for joint rates no arm could follow. No useful workspace is lost.
#pragma once

#include <string>

#include <Eigen/Dense>

namespace trajectories {

// Link lengths in m; both must be positive and finite (functions below throw otherwise).
struct ArmGeometry {
  double l1 = 1.0;
  double l2 = 1.0;
};

// Which of the two inverse-kinematics solutions to take.
enum class ElbowBranch {
  kPositive,  // elbow angle θ2 in (0, π) — the default
  kNegative,  // θ2 in (−π, 0)
};

// Relative singularity margin (see the header comment).
constexpr double kSingularityMarginRelative = 1e-6;

// Throws std::invalid_argument unless l1, l2 are finite and > 0.
void validate(const ArmGeometry& g);

// Reach limits [rMin, rMax] actually accepted, margin included (m).
double minReach(const ArmGeometry& g);  // |l1 − l2| + m
double maxReach(const ArmGeometry& g);  // l1 + l2 − m

// End-effector position (m) at joint angles q (rad).
Eigen::Vector2d forwardKinematics(const ArmGeometry& g, const Eigen::Vector2d& q);

// J(q) = ∂p/∂q (m/rad), so ṗ = J(q) q̇. det J = l1 l2 sin θ2.
Eigen::Matrix2d jacobian(const ArmGeometry& g, const Eigen::Vector2d& q);

// Joint angles q with forwardKinematics(g, q) = p on the given branch; θ1 in [−π, π] (principal
// value), θ2 in (0, π) or (−π, 0). Throws std::invalid_argument
// naming p and the accepted reach interval if |p| is outside [minReach, maxReach] (out of reach or
// within the singularity margin), or if p is not finite.
Eigen::Vector2d inverseKinematics(const ArmGeometry& g, const Eigen::Vector2d& p,
                                  ElbowBranch branch = ElbowBranch::kPositive);
// The same q (bitwise), and the two angles θ1 is made of: *polar = atan2(p_y, p_x) and
// *elbowOffset = the elbow's angular offset atan2(l2 sin θ2, l1 + l2 cos θ2) from the law of
// cosines' sin θ2 and cos θ2, θ1 = remainder(*polar − *elbowOffset, 2π) (rad).
Eigen::Vector2d inverseKinematics(const ArmGeometry& g, const Eigen::Vector2d& p, ElbowBranch branch,
                                  double* polar, double* elbowOffset);

// "positive" -> kPositive, "negative" -> kNegative; anything else throws std::invalid_argument
// naming the input and the accepted values.
ElbowBranch parseElbowBranch(const std::string& text);
const char* toString(ElbowBranch b);  // "positive" / "negative"

}  // namespace trajectories
