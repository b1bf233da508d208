#include "trajectories/TwoLinkKinematics.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace trajectories {

namespace {
constexpr double kPi = 3.141592653589793238462643383279502884;
}  // namespace

void validate(const ArmGeometry& g) {
  if (!(std::isfinite(g.l1) && g.l1 > 0.0 && std::isfinite(g.l2) && g.l2 > 0.0)) {
    std::ostringstream msg;
    msg << "ArmGeometry: link lengths must be finite and > 0 m, got l1=" << g.l1
        << ", l2=" << g.l2;
    throw std::invalid_argument(msg.str());
  }
}

double minReach(const ArmGeometry& g) {
  return std::abs(g.l1 - g.l2) + kSingularityMarginRelative * (g.l1 + g.l2);
}

double maxReach(const ArmGeometry& g) {
  return g.l1 + g.l2 - kSingularityMarginRelative * (g.l1 + g.l2);
}

Eigen::Vector2d forwardKinematics(const ArmGeometry& g, const Eigen::Vector2d& q) {
  const double q12 = q[0] + q[1];
  return {g.l1 * std::cos(q[0]) + g.l2 * std::cos(q12), g.l1 * std::sin(q[0]) + g.l2 * std::sin(q12)};
}

Eigen::Matrix2d jacobian(const ArmGeometry& g, const Eigen::Vector2d& q) {
  const double s1 = std::sin(q[0]), c1 = std::cos(q[0]);
  const double s12 = std::sin(q[0] + q[1]), c12 = std::cos(q[0] + q[1]);
  Eigen::Matrix2d J;
  J << -g.l1 * s1 - g.l2 * s12, -g.l2 * s12,
        g.l1 * c1 + g.l2 * c12,  g.l2 * c12;
  return J;
}

Eigen::Vector2d inverseKinematics(const ArmGeometry& g, const Eigen::Vector2d& p,
                                  ElbowBranch branch) {
  double polar, elbowOffset;
  return inverseKinematics(g, p, branch, &polar, &elbowOffset);
}

Eigen::Vector2d inverseKinematics(const ArmGeometry& g, const Eigen::Vector2d& p, ElbowBranch branch,
                                  double* polar, double* elbowOffset) {
  validate(g);
  const double d = p.norm();
  if (!p.allFinite() || !(d >= minReach(g) && d <= maxReach(g))) {
    std::ostringstream msg;
    msg.precision(17);
    msg << "inverseKinematics: point p=(" << p[0] << ", " << p[1] << ") m at distance " << d
        << " m from the base is outside the reachable non-singular range [" << minReach(g) << ", "
        << maxReach(g) << "] m (links l1=" << g.l1 << ", l2=" << g.l2
        << " m, singularity margin " << kSingularityMarginRelative << "·(l1+l2))";
    throw std::invalid_argument(msg.str());
  }
  const double l1 = g.l1, l2 = g.l2, d2 = d * d;
  // cos θ2 from the law of cosines; sin θ2 from the factored form (1 − c)(1 + c), which keeps
  // full relative accuracy near the stretched/folded configurations where 1 − c² cancels.
  const double c2 = (d2 - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
  const double outer = (l1 + l2) * (l1 + l2) - d2, inner = d2 - (l1 - l2) * (l1 - l2);
  double s2 = std::sqrt(outer * inner) / (2.0 * l1 * l2);
  if (branch == ElbowBranch::kNegative) s2 = -s2;
  const double theta2 = std::atan2(s2, c2);
  // p = e^{iθ1} (l1 + l2 e^{iθ2}): θ1 is arg p minus the elbow's angular offset; wrapped to the
  // principal range so callers get the same θ1 whatever the branch's offset sign.
  *polar = std::atan2(p[1], p[0]);
  *elbowOffset = std::atan2(l2 * s2, l1 + l2 * c2);
  const double theta1 = std::remainder(*polar - *elbowOffset, 2.0 * kPi);
  return {theta1, theta2};
}

ElbowBranch parseElbowBranch(const std::string& text) {
  if (text == "positive") return ElbowBranch::kPositive;
  if (text == "negative") return ElbowBranch::kNegative;
  throw std::invalid_argument("elbow branch: expected \"positive\" or \"negative\", got \"" + text +
                              "\"");
}

const char* toString(ElbowBranch b) {
  return b == ElbowBranch::kPositive ? "positive" : "negative";
}

}  // namespace trajectories
