// trajectories::InverseKinematics — position-only inverse kinematics of a robot's tip
// (TipKinematics): the joint positions q with p(q) = target (3 coordinates, m, ground frame),
// within the joint limits, moving least from a previous posture.
//
// Method (all steps over the free joints F, see "joint limits"):
//   1. Reach: damped least-squares (Levenberg–Marquardt) Newton steps from the previous posture
//        δ = J⁺_μ r,  r = target − p(q),  J⁺_μ = V diag(σ/(σ² + μ)) Uᵀ  (SVD of J),
//      μ = ν |r|² (m²; the Yamashita–Fukushima choice: quadratic convergence where J has full row
//      rank, damping near singular postures), ν raised ×8 when a step does not reduce |r| and
//      lowered ×1/4 when it does. Singular values below rankTolerance·σ_max count as zero, so
//      J⁺ is the minimum-norm pseudo-inverse also where J is rank deficient (a planar arm's J has
//      a zero row). Each step is the minimum-norm step of the linearisation.
//   2. Least motion: once |r| ≤ tolerance, steps along
//        δ = J⁺ r − (I − J⁺J)(q − q_prev)   (= J⁺ (r + J d) − d, d = q − q_prev),
//      the minimum-|q + δ − q_prev| solution of the linearised constraint, slide q towards q_prev
//      along the solution set. δ leaves that set at second order, so each trial q + αδ is
//      brought back by phase-1 steps (joints the trial put on a bound held there) and accepted
//      if it is again within the tolerance and either no farther from q_prev or with a smaller
//      next δ; α = 1, ½, ¼, … otherwise. It stops when |δ|∞ ≤ stepTolerance (leastMotion =
//      true). Linear convergence, a few steps for small displacements. Without redundancy
//      (rank J = number of free joints) J⁺J = I and δ is one more Newton correction. If it
//      stalls, the best posture so far is returned with leastMotion = false.
// Guarantees when status == kConverged:
//   - |target − p(q)| ≤ tolerance (m) and lower ≤ q ≤ upper.
//   - If leastMotion is true: (I − J⁺J)(q − q_prev) = 0 over the free joints to stepTolerance
//     (rad or m),
//     i.e. q is a stationary point (KKT) of  min |q − q_prev|  s.t.  p(q) = target  (and the
//     active limits) — a local nearest solution. For a target close to p(q_prev) at a
//     non-singular q_prev it is the nearest solution; far away it is the nearest solution in the
//     basin the reach phase ended in, not necessarily the global one.
//   - Without redundancy the solution is the one Newton's method reaches from q_prev: for a
//     small displacement, the branch of q_prev (e.g. the elbow stays on its side).
// Joint limits: q is clamped to [lower, upper] after every step; a joint at a bound that a step
//   would push outwards is frozen (removed from F) for that step (an active set, re-decided at
//   every iteration, so a joint leaves its bound when the step pulls it inwards).
// Failure (status != kConverged, q is the best posture found):
//   - kJointLimit: the limited solve stalls above the tolerance, and the same solve without
//     limits reaches the target with a joint beyond its limit (limitingJoint, limitingValue).
//   - kUnreachable: neither solve reaches the target within maxIterations (residual > tolerance):
//     the point is out of reach (or in a region Newton's method cannot reach from q_prev).
// Accuracy: 1e-12 m is reachable for arms of metre size; the residual ends at rounding,
// ~1e-16·|p| m, after 4–6 Newton steps from a nearby posture. The least-motion condition
// settles at ~1e-13 rad (rounding in J⁺J d), hence the default stepTolerance of 1e-12.
// Cost: one p and J evaluation per iteration plus a 3 × n SVD. Measured along a UR5 circle at
// 1 ms steps (closed-form test kinematics): 7.6 evaluations and ~50 µs per solve, least motion
// settled at every point; with Simbody's kinematics the evaluations dominate.
#pragma once

#include <Eigen/Dense>

#include "trajectories/TipKinematics.h"

namespace trajectories {

struct IkOptions {
  double tolerance = 1e-12;       // m, on |target − p(q)|
  int maxIterations = 200;        // evaluations of p and J, per phase
  double rankTolerance = 1e-10;   // singular values below this × σ_max are treated as 0
  double stepTolerance = 1e-12;   // rad or m (∞-norm) of a step that counts as no step
};

enum class IkStatus { kConverged, kUnreachable, kJointLimit };
const char* toString(IkStatus s);  // "converged", "unreachable", "joint limit"

struct IkResult {
  IkStatus status = IkStatus::kUnreachable;
  Eigen::VectorXd q;        // the solution (or the best posture found)
  double residual = 0.0;    // |target − p(q)| (m)
  int iterations = 0;       // evaluations of p and J, both phases
  bool leastMotion = false; // the least-motion phase converged (see above)
  int limitingJoint = -1;   // kJointLimit: the joint furthest beyond its limit (0-based)
  double limitingValue = 0.0;  // its value in the solution without limits
  bool converged() const { return status == IkStatus::kConverged; }
};

class InverseKinematics {
 public:
  // Keeps a reference: kinematics must outlive this object. Throws std::invalid_argument for
  // options that are not positive / finite, or limits with lower > upper.
  explicit InverseKinematics(const TipKinematics& kinematics, IkOptions options = {});

  // target (m) finite; previous: numJoints() finite joint positions (clamped to the limits
  // first). Throws std::invalid_argument for wrong sizes or non-finite input; an unreachable
  // point is not an exception but a status.
  IkResult solve(const Eigen::Vector3d& target, const Eigen::VectorXd& previous) const;

  const IkOptions& options() const { return options_; }
  const TipKinematics& kinematics() const { return kinematics_; }

 private:
  IkResult solveWithin(const Eigen::Vector3d& target, const Eigen::VectorXd& previous,
                       const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) const;

  const TipKinematics& kinematics_;
  IkOptions options_;
  Eigen::VectorXd lower_, upper_;
};

// The minimum-norm least-squares solution J⁺ v (J any 3 × n), singular values below
// rankTolerance·σ_max dropped.
Eigen::VectorXd pseudoInverseSolve(const Eigen::MatrixXd& J, const Eigen::Vector3d& v,
                                   double rankTolerance = 1e-10);

}  // namespace trajectories
