// Uses the installed controller as a library with nothing but lpctl::lp and Eigen (no Simbody, no
// lpctl::dynamics): a point mass of its own, x = [position m, velocity m/s], u = force N, sampled
// at dt with its own exact discretisation x(k+1) = Φ x(k) + Δ u(k), follows [5 sin t, 5 cos t]
// under the one-step tracking LP (lp::TrackingLp, compact form, in-house simplex from
// lp::makeSolver). Every sample's u is checked against the closed form of that LP,
//     u = clip(m (x_t,2 − p_2) / dt, −umax, umax),   p = Φ x,
// (only the velocity has weight, so the optimum is unique), to the LP's feasibility tolerance in
// the predicted velocity, and the samples after the first must not touch the heap (counted by a
// malloc hook). Exits 0 when all checks pass.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "Check.h"
#include "lp/solver/Solver.h"
#include "lp/tracking/TrackingLp.h"

// Counting malloc hook (whole process; operator new and Eigen end in malloc).
#include "support/CountingMalloc.h"

using consumer::check;

int main() {
  // The factory of lpctl::lp alone: the in-house simplex, and nothing of the reference library.
  const std::vector<std::string> names = lp::availableSolvers();
  check(names == std::vector<std::string>{"simplex"}, "makeSolver: only 'simplex' available",
        static_cast<double>(names.size()), 1.0);
  bool unknownRejected = false;
  try {
    lp::makeSolver("glpk");
  } catch (const std::invalid_argument& e) {
    unknownRejected = std::string(e.what()).find("unknown solver 'glpk'") != std::string::npos;
  }
  check(unknownRejected, "makeSolver(\"glpk\") throws 'unknown solver'", unknownRejected, 1.0);

  // The reference asks for up to 5 N; 4 N saturates around t = π/2, then the loop catches up.
  const double mass = 1.0, dt = 1e-3, umax = 4.0;
  Eigen::Matrix2d phi;
  phi << 1.0, dt, 0.0, 1.0;
  const Eigen::Vector2d delta(0.5 * dt * dt / mass, dt / mass);  // exact zero-order hold

  lp::TrackingLpSpec spec;
  spec.formulation = lp::TrackingFormulation::kCompact;
  spec.delta.resize(2, 1);
  spec.delta.insert(0, 0) = delta[0];
  spec.delta.insert(1, 0) = delta[1];
  spec.delta.makeCompressed();
  spec.weights = Eigen::Vector2d(0.0, 1.0);  // track the velocity only: a unique optimal u
  spec.uLower = Eigen::VectorXd::Constant(1, -umax);
  spec.uUpper = Eigen::VectorXd::Constant(1, umax);
  spec.xLower = Eigen::Vector2d::Constant(-1e6);
  spec.xUpper = Eigen::Vector2d::Constant(1e6);
  lp::TrackingLp controller(spec, lp::makeSolver("simplex"));

  // All storage of the loop, sized once.
  Eigen::VectorXd x(2), p(2), target(2), u(1);
  x << 0.0, 5.0;
  u.setZero();
  const int samples = 3000;
  int saturated = 0, notOptimal = 0;
  double worst = 0.0;
  long allocationsInLoop = 0;
  for (int k = 0; k < samples; ++k) {
    const double t = k * dt;
    const long before = lpctl_support::allocations();
    p.noalias() = phi * x;
    target << 5.0 * std::sin(t + dt), 5.0 * std::cos(t + dt);
    const lp::TrackingSolution s = controller.solve(p, target, &u);
    x.noalias() = phi * x;  // x(k+1) = Φ x + Δ u, in place
    x += delta * u[0];
    if (k > 0) allocationsInLoop += lpctl_support::allocations() - before;
    if (s.status != lp::Status::kOptimal) ++notOptimal;
    const double closed = std::clamp(mass * (target[1] - p[1]) / dt, -umax, umax);
    saturated += std::fabs(closed) == umax;
    // Compared where the LP's tolerance applies: the predicted velocity x̂_2 = p_2 + Δ_2 u.
    const double velocityError = std::fabs(delta[1] * (u[0] - closed));
    worst = std::max(worst, velocityError / (1.0 + std::fabs(target[1])));
  }
  check(notOptimal == 0, "tracking LP: every sample optimal", notOptimal, 0);
  // Within SolverOptions' default primal feasibility tolerance (1e-9, state units).
  check(worst <= 1e-9, "tracking LP: max |dt/m (u - closed form)| (m/s, rel.)", worst, 0.0);
  check(saturated > 0 && saturated < samples,
        "tracking LP: samples at the input bound (0 < n < want)", saturated, samples);
  check(allocationsInLoop == 0, "tracking LP: heap allocations after the first sample",
        static_cast<double>(allocationsInLoop), 0.0);
  // The last samples are unsaturated: one step reaches the velocity target up to rounding.
  check(std::fabs(x[1] - 5.0 * std::cos(samples * dt)) < 1e-9, "tracking LP: final velocity (m/s)",
        x[1], 5.0 * std::cos(samples * dt));

  return consumer::finish("consumer_lp");
}
