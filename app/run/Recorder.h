// app::Recorder — in-memory record of one closed-loop run, one column per sample k = 0..K.
//
// All storage is allocated by the constructor, so record() inside the control loop never
// allocates and never does I/O (STYLE.md: "No I/O inside the control loop"). The CSV and JSON
// writers (app/output/Output.h) read the record after the run.
//
// Layout: states and inputs are stored column-major with one column per sample (n × (K+1),
// r × (K+1)), so recording a sample writes contiguous memory even for the 1000-state chain.
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "app/control/Controller.h"
#include "lp/solver/Solver.h"

namespace app {

class Recorder {
 public:
  // numSamples = K + 1 rows (≥ 1); n states, r inputs (≥ 1). endEffector: also record the arm's
  // end-effector position and its reference (4 values per sample, m). lpStats: also record the
  // LP status, iterations and solve time per sample. Throws std::invalid_argument on sizes < 1.
  Recorder(int numSamples, int numStates, int numInputs, bool endEffector, bool lpStats);

  // Records sample k (0 ≤ k < numSamples()). Sizes must match the constructor's (checked with
  // asserts only: this is the inner loop). Never allocates.
  void record(int k, double t, const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
              const Eigen::VectorXd& u, const ControlStats& stats);
  // End-effector position p (m) and its reference p_ref (m) at sample k (arm only).
  void recordEndEffector(int k, const Eigen::Vector2d& p, const Eigen::Vector2d& pRef);

  int numSamples() const { return numSamples_; }
  int numStates() const { return static_cast<int>(x_.rows()); }
  int numInputs() const { return static_cast<int>(u_.rows()); }
  bool hasEndEffector() const { return hasEndEffector_; }
  bool hasLpStats() const { return hasLpStats_; }

  const std::vector<double>& time() const { return t_; }  // s
  const Eigen::MatrixXd& state() const { return x_; }      // n × (K+1)
  const Eigen::MatrixXd& reference() const { return xd_; } // n × (K+1)
  const Eigen::MatrixXd& input() const { return u_; }      // r × (K+1)
  // Rows: ee_x, ee_y, ee_x_ref, ee_y_ref (m); 4 × (K+1), empty unless hasEndEffector().
  const Eigen::MatrixXd& endEffector() const { return ee_; }
  const std::vector<lp::Status>& lpStatus() const { return status_; }
  const std::vector<int>& lpIterations() const { return iterations_; }
  const std::vector<double>& lpMicros() const { return micros_; }  // µs

 private:
  int numSamples_;
  bool hasEndEffector_, hasLpStats_;
  std::vector<double> t_;
  Eigen::MatrixXd x_, xd_, u_, ee_;
  std::vector<lp::Status> status_;
  std::vector<int> iterations_;
  std::vector<double> micros_;
};

}  // namespace app
