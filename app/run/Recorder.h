// app::Recorder — in-memory record of one closed-loop run, one column per sample k = 0..K.
//
// All storage is allocated by the constructor, so record() inside the control loop never
// allocates and never does I/O (STYLE.md: "No I/O inside the control loop"). The CSV and JSON
// writers (app/output/) read the record after the run.
//
// Layout: states, inputs and the extra columns are stored column-major with one column per
// sample (n × (K+1), r × (K+1), e × (K+1)), so recording a sample writes contiguous memory even
// for the 1000-state chain.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "app/control/Controller.h"
#include "lp/solver/Solver.h"

namespace app {

// The largest run a record may hold: at most kMaxRecordedSteps steps K and at most
// kMaxRecordedValues values (K + 1) · n per state matrix (x and x_d each; ~3 GB together at the
// limit). Runs above either are rejected as bad input before anything is allocated.
inline constexpr double kMaxRecordedSteps = 1e8;
inline constexpr double kMaxRecordedValues = 2e8;

class Recorder {
 public:
  // numSamples = K + 1 rows (≥ 1); n states, r inputs (≥ 1). extraColumns: names of the extra
  // per-sample values (app/run/SampleColumns.h), in CSV order. lpStats: also record the LP
  // status, iterations and solve time per sample. Throws std::invalid_argument on sizes < 1.
  Recorder(int numSamples, int numStates, int numInputs, std::vector<std::string> extraColumns,
           bool lpStats);

  // Records sample k (0 ≤ k < numSamples()). Sizes must match the constructor's (checked with
  // asserts only: this is the inner loop). Never allocates.
  void record(int k, double t, const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
              const Eigen::VectorXd& u, const ControlStats& stats);
  // The numExtraColumns() values of sample k, to be written by the loop (zero until then).
  double* extraValues(int k);
  // Keeps samples 0..numSamples−1 only (a run that ended early; 1 ≤ numSamples ≤ numSamples()).
  // Reallocates: call after the loop has stopped.
  void truncate(int numSamples);

  int numSamples() const { return numSamples_; }
  int numStates() const { return static_cast<int>(x_.rows()); }
  int numInputs() const { return static_cast<int>(u_.rows()); }
  int numExtraColumns() const { return static_cast<int>(extraNames_.size()); }
  bool hasLpStats() const { return hasLpStats_; }

  const std::vector<double>& time() const { return t_; }  // s
  const Eigen::MatrixXd& state() const { return x_; }      // n × (K+1)
  const Eigen::MatrixXd& reference() const { return xd_; } // n × (K+1)
  const Eigen::MatrixXd& input() const { return u_; }      // r × (K+1)
  const std::vector<std::string>& extraColumns() const { return extraNames_; }
  const Eigen::MatrixXd& extras() const { return extras_; }  // e × (K+1), rows as extraColumns()
  // Row of `name` in extras(), or −1.
  int extraIndex(const std::string& name) const;
  const std::vector<lp::Status>& lpStatus() const { return status_; }
  const std::vector<int>& lpIterations() const { return iterations_; }
  const std::vector<double>& lpMicros() const { return micros_; }  // µs

 private:
  int numSamples_;
  bool hasLpStats_;
  std::vector<std::string> extraNames_;
  std::vector<double> t_;
  Eigen::MatrixXd x_, xd_, u_, extras_;
  std::vector<lp::Status> status_;
  std::vector<int> iterations_;
  std::vector<double> micros_;
};

}  // namespace app
