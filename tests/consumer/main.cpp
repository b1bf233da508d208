// Uses the installed lpctl libraries: builds an lp::Model and solves it with the in-house
// simplex, steps a Simbody point mass (dynamics), and evaluates a reference (trajectories).
// Exits 0 when every result matches its closed form.
#include <cmath>
#include <cstdio>

#include <Eigen/Dense>

#include "Check.h"
#include "dynamics/PointMass.h"
#include "lp/model/Model.h"
#include "lp/simplex/Simplex.h"
#include "trajectories/Sinusoid.h"

using consumer::check;

int main() {
  // maximise x + 2y  s.t.  x + y <= 4,  x - y >= -2,  0 <= x <= 3,  y >= 0  ->  (1, 3), value 7.
  lp::Model model;
  const int r0 = model.addRow(-lp::kInf, 4.0, "capacity");
  const int r1 = model.addRow(-2.0, lp::kInf, "balance");
  model.addColumn(-1.0, 0.0, 3.0, {r0, r1}, {1.0, 1.0}, "x");
  model.addColumn(-2.0, 0.0, lp::kInf, {r0, r1}, {1.0, -1.0}, "y");
  model.validate();
  lp::Simplex simplex;
  simplex.load(model);
  const lp::Result result = simplex.solve();
  check(result.status == lp::Status::kOptimal, "lp: status optimal", 0, 0);
  check(std::fabs(result.objective + 7.0) < 1e-9, "lp: objective", result.objective, -7.0);
  if (result.x.size() == 2) {
    check(std::fabs(result.x[0] - 1.0) < 1e-9, "lp: x", result.x[0], 1.0);
    check(std::fabs(result.x[1] - 3.0) < 1e-9, "lp: y", result.x[1], 3.0);
  } else {
    check(false, "lp: solution size", static_cast<double>(result.x.size()), 2.0);
  }

  // A 2 kg mass at rest, pushed by 4 N for 100 samples of 1 ms: x = a t²/2, v = a t, a = 2 m/s².
  dynamics::PointMass mass(2.0);
  mass.reset(Eigen::Vector2d(0.0, 0.0), 0.0);
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(1, 4.0);
  for (int k = 0; k < 100; ++k) mass.step(u);
  const double t = mass.time();
  check(t == 100 * 1e-3, "dynamics: time", t, 0.1);
  check(std::fabs(mass.state()[0] - 0.5 * 2.0 * t * t) < 1e-9, "dynamics: position (m)", mass.state()[0], t * t);
  check(std::fabs(mass.state()[1] - 2.0 * t) < 1e-9, "dynamics: velocity (m/s)", mass.state()[1], 2.0 * t);

  // 5 sin t and its derivative at t = 1 s.
  const trajectories::Sinusoid s(5.0, 1.0);
  check(std::fabs(s.value(1.0) - 5.0 * std::sin(1.0)) < 1e-15, "trajectories: 5 sin 1", s.value(1.0), 5.0 * std::sin(1.0));
  check(std::fabs(s.derivative(1, 1.0) - 5.0 * std::cos(1.0)) < 1e-14, "trajectories: 5 cos 1", s.derivative(1, 1.0), 5.0 * std::cos(1.0));

  return consumer::finish("consumer");
}
