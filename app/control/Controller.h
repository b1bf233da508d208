// Controller — maps (t, x(k), reference, plant model) to the input u(k) held over the next sample.
// The LP tracking controller and the LQR baseline implement it, so scenarios can swap them.
#pragma once

#include <csignal>
#include <string>

#include <Eigen/Dense>

#include "dynamics/Plant.h"
#include "lp/solver/Solver.h"

namespace app {

class SampleColumns;

// What one control computation reports (for CSV columns lp_status, lp_iterations, lp_time_us).
struct ControlStats {
  bool hasLp = false;  // false for controllers that solve no LP (LQR)
  lp::Status status = lp::Status::kNotSolved;
  int iterations = 0;
  double solveMicros = 0.0;  // wall-clock time of the LP solve, µs
  // --on-infeasible soft (app/control/SoftFallbackController.h): the hard LP ended with
  // hardStatus and the input is the soft-bounded LP's (whose status is `status`).
  bool softFallback = false;
  lp::Status hardStatus = lp::Status::kOptimal;
};

// The stats of an LP controller's sample.
inline ControlStats lpControlStats(lp::Status status, int iterations, double solveMicros) {
  ControlStats s;
  s.hasLp = true;
  s.status = status;
  s.iterations = iterations;
  s.solveMicros = solveMicros;
  return s;
}

struct ControlInput {
  double t = 0.0;                        // s, time of sample k
  const Eigen::VectorXd* x = nullptr;    // state x(k) as the controller sees it (measured or estimated)
  const Eigen::VectorXd* xd = nullptr;   // reference x_d(k)
  const Eigen::VectorXd* xdNext = nullptr;  // reference x_d(k+1)
  const dynamics::LinearModel* model = nullptr;  // continuous model at x(k)
  double dt = 0.0;                       // s
  // Issue 11: the estimated input disturbance d̂(k) (size r) the controller compensates, or null.
  // It is already folded into model->g (g + B d̂), so the LP controllers' predictions are
  // Φ x + Δ (u + d̂) + c without more; a controller that ignores the model (LQR) subtracts it.
  const Eigen::VectorXd* disturbance = nullptr;
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string name() const = 0;
  // Computes u(k) into *u (size r). Returns the stats; a failed LP is reported in the stats
  // (status != kOptimal), never hidden.
  virtual ControlStats control(const ControlInput& in, Eigen::VectorXd* u) = 0;
  // Extra CSV columns this controller records every sample (null: none).
  virtual SampleColumns* sampleColumns() { return nullptr; }
  // A flag (e.g. app::Interruption's) whose non-zero value ends an LP solve in progress with
  // lp::Status::kInterrupted (in-house simplex; GLPK and CLP finish their solve). Controllers
  // without an LP ignore it. Set before the run; null: none.
  virtual void interruptSolvesWith(const volatile std::sig_atomic_t* flag) { (void)flag; }
};

}  // namespace app
