#include "trajectories/TaskCircle.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace trajectories {

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

}  // namespace

TaskCircle::TaskCircle(CircleSpec spec) : spec_(spec) {
  if (!spec.center.allFinite() || !std::isfinite(spec.phase)) {
    std::ostringstream msg;
    msg << "circle: centre and phase must be finite, got centre=(" << spec.center[0] << ", "
        << spec.center[1] << ") m, phase=" << spec.phase << " rad";
    throw std::invalid_argument(msg.str());
  }
  if (!(std::isfinite(spec.radius) && spec.radius > 0.0)) {
    std::ostringstream msg;
    msg << "circle: radius must be finite and > 0 m, got " << spec.radius;
    throw std::invalid_argument(msg.str());
  }
  if (!(std::isfinite(spec.period) && spec.period > 0.0)) {
    std::ostringstream msg;
    msg << "circle: period must be finite and > 0 s, got " << spec.period;
    throw std::invalid_argument(msg.str());
  }
  omega_ = kTwoPi / spec.period;
}

double TaskCircle::angle(double t) const { return omega_ * t + spec_.phase; }

Eigen::Vector2d TaskCircle::position(double t) const {
  const double psi = angle(t);
  return spec_.center + spec_.radius * Eigen::Vector2d(std::cos(psi), std::sin(psi));
}

Eigen::Vector2d TaskCircle::velocity(double t) const {
  const double psi = angle(t);
  return spec_.radius * omega_ * Eigen::Vector2d(-std::sin(psi), std::cos(psi));
}

Eigen::Vector2d TaskCircle::acceleration(double t) const {
  const double psi = angle(t);
  return -spec_.radius * omega_ * omega_ * Eigen::Vector2d(std::cos(psi), std::sin(psi));
}

ArmCircleReference::ArmCircleReference(CircleSpec spec, ArmGeometry geometry, ElbowBranch branch,
                                       double duration)
    : circle_(spec), geometry_(geometry), branch_(branch), duration_(duration) {
  validate(geometry);
  if (!(std::isfinite(duration) && duration >= 0.0)) {
    std::ostringstream msg;
    msg << "arm circle: duration must be finite and >= 0 s, got " << duration;
    throw std::invalid_argument(msg.str());
  }

  // |p(ψ)|² = |c|² + r² + 2 r |c| cos(ψ − γ), γ = arg c: extreme at ψ ≡ γ (max) and ψ ≡ γ + π
  // (min). Over the swept arc [ψ0, ψ1] the extremes are at the ends or at those interior angles,
  // so checking these few candidate times is exact, not a sampling.
  const double omega = circle_.angularRate();
  const double psi0 = circle_.angle(0.0), psi1 = circle_.angle(duration);
  std::vector<double> times{0.0, duration};
  const Eigen::Vector2d& c = spec.center;
  if (c.norm() > 0.0) {
    const double gamma = std::atan2(c[1], c[0]);
    for (double target : {gamma, gamma + kTwoPi / 2.0}) {
      // first ψ ≥ ψ0 with ψ ≡ target (mod 2π)
      const double psi = target + kTwoPi * std::ceil((psi0 - target) / kTwoPi);
      if (psi <= psi1) times.push_back((psi - spec.phase) / omega);
    }
  }
  const double rMin = minReach(geometry), rMax = maxReach(geometry);
  for (double t : times) {
    const Eigen::Vector2d p = circle_.position(t);
    const double d = std::hypot(p[0], p[1]);  // p.norm() squares: inf from |p| ~ 1e155 on
    if (d < rMin || d > rMax) {
      std::ostringstream msg;
      msg.precision(12);
      msg << "arm circle (centre (" << c[0] << ", " << c[1] << ") m, radius " << spec.radius
          << " m) " << (d > rMax ? "leaves the workspace" : "comes too close to the base")
          << ": at t=" << t << " s the point (" << p[0] << ", " << p[1] << ") m is " << d
          << " m from the base, outside the accepted reach [" << rMin << ", " << rMax
          << "] m (|l1-l2| and l1+l2 with links l1=" << geometry.l1 << ", l2=" << geometry.l2
          << " m, singularity margin " << kSingularityMarginRelative << "*(l1+l2))";
      throw std::invalid_argument(msg.str());
    }
  }

  extremeTimes_ = times;
  baseOutside_ = c.norm() > spec.radius;
  centerAngle_ = std::atan2(c[1], c[0]);

  // Choose the 2π offset so that θ1(0) is the principal inverse-kinematics angle
  // (continuousTheta1 reads theta1Offset_, still 0 here).
  const Eigen::Vector2d q0 = inverseKinematics(geometry_, circle_.position(0.0), branch_);
  theta1Offset_ = -kTwoPi * std::round((continuousTheta1(0.0, q0[1]) - q0[0]) / kTwoPi);
}

double ArmCircleReference::continuousTheta1(double t, double theta2) const {
  // p = e^{iθ1} (l1 + l2 e^{iθ2}): θ1 = (continuous arg p) − (elbow offset β), β continuous
  // because sin θ2 keeps its sign on a branch.
  const double beta =
      std::atan2(geometry_.l2 * std::sin(theta2), geometry_.l1 + geometry_.l2 * std::cos(theta2));
  return polarAngle(t) + theta1Offset_ - beta;
}

double ArmCircleReference::polarAngle(double t) const {
  const CircleSpec& s = circle_.spec();
  const Eigen::Vector2d p = circle_.position(t);
  const Eigen::Vector2d& c = s.center;
  if (c.norm() > s.radius) {
    // Base outside the circle: p·c ≥ |c|(|c| − r) > 0, so arg(p c̄) stays in (−π/2, π/2).
    return std::atan2(c[1], c[0]) + std::atan2(c[0] * p[1] - c[1] * p[0], c.dot(p));
  }
  // Base inside (or on) the circle: the polar angle winds with ψ; p e^{−iψ} = r + c e^{−iψ} has a
  // real part ≥ r − |c| ≥ 0, so its argument is continuous wherever p ≠ 0.
  const double psi = circle_.angle(t), cs = std::cos(psi), sn = std::sin(psi);
  return psi + std::atan2(c[1] * cs - c[0] * sn, s.radius + c[0] * cs + c[1] * sn);
}

// Each transcendental once (issue 20: it had cos ψ, sin ψ three times, atan2 five times): p, ṗ
// from one cos ψ, sin ψ, as TaskCircle::position and velocity form them (bitwise), and the
// whole number of turns of θ1 from the inverse kinematics' own two angles. That number is
// round((θ1_cont − θ1_principal) / 2π) with θ1_cont = polar + theta1Offset_ − β (the continuous
// angle: continuousTheta1), a value within rounding of an integer, so any θ1_cont accurate to
// better than π/2 rounds to the same integer: here the continuous polar angle is arg p moved by
// whole turns next to arg c (base outside the circle: polar − arg c ∈ (−π/2, π/2)) or next to ψ
// (base inside: polar − ψ ∈ [−π/2, π/2], polarAngle), and β is the IK's offset (continuousTheta1
// recomputes it from θ2, equal within rounding). q then is bitwise continuousTheta1's
// (TestTaskCircle compares 10⁵ times of several circles and both branches with that formula).
void ArmCircleReference::evaluate(double t, Eigen::VectorXd* xd) const {
  if (xd->size() != 4) xd->resize(4);
  const CircleSpec& s = circle_.spec();
  const double psi = circle_.angle(t), cs = std::cos(psi), sn = std::sin(psi);
  const Eigen::Vector2d p(s.center[0] + s.radius * cs, s.center[1] + s.radius * sn);  // position(t)
  const double speed = s.radius * circle_.angularRate();
  const Eigen::Vector2d pdot(speed * -sn, speed * cs);  // velocity(t)
  double polar, beta;
  Eigen::Vector2d q = inverseKinematics(geometry_, p, branch_, &polar, &beta);
  const double near = baseOutside_ ? centerAngle_ : psi;
  const double continuousPolar = polar + kTwoPi * std::round((near - polar) / kTwoPi);
  // Principal θ1 plus the whole number of turns of the continuous angle (added as an exact
  // multiple of 2π so that q keeps the accuracy of the inverse kinematics).
  q[0] += kTwoPi * std::round((continuousPolar + theta1Offset_ - beta - q[0]) / kTwoPi);
  // det J = l1 l2 sin θ2 is bounded away from zero by the reach check, so J⁻¹ is safe.
  const Eigen::Vector2d qdot = jacobian(geometry_, q).inverse() * pdot;
  *xd << q[0], q[1], qdot[0], qdot[1];
}

Eigen::Vector2d ArmCircleReference::jointAcceleration(double t) const {
  Eigen::VectorXd xd(4);
  evaluate(t, &xd);
  const double l1 = geometry_.l1, l2 = geometry_.l2;
  const double w1 = xd[2], w12 = xd[2] + xd[3];
  // p̈ = J q̈ + J̇ q̇, with J̇ q̇ = −[l1 cos θ1 θ̇1² + l2 cos(θ1+θ2) (θ̇1+θ̇2)², same with sin].
  const double c1 = std::cos(xd[0]), s1 = std::sin(xd[0]);
  const double c12 = std::cos(xd[0] + xd[1]), s12 = std::sin(xd[0] + xd[1]);
  const Eigen::Vector2d jdotQdot(-l1 * c1 * w1 * w1 - l2 * c12 * w12 * w12,
                                 -l1 * s1 * w1 * w1 - l2 * s12 * w12 * w12);
  return jacobian(geometry_, xd.head<2>()).inverse() * (circle_.acceleration(t) - jdotQdot);
}

}  // namespace trajectories
