// app::SampleColumns — extra CSV columns that a scenario (or an option group) records at every
// sample, beside t, x, x_d and u: e.g. the arm's end-effector position and its reference.
//
// The closed loop (app/run/ClosedLoop.h) calls record() once per sample, after the controller has
// chosen u(k) and before the plant steps, so x, the plant's state and u belong to the same sample.
// record() runs inside the control loop: no heap allocation, no I/O. The values go into the
// in-memory record (app/run/Recorder.h) and from there into the CSV, in the order of names().
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

namespace app {

// What record() may read about sample k.
struct SampleContext {
  int k = 0;                              // sample index
  double t = 0.0;                         // s, k·dt
  const Eigen::VectorXd* x = nullptr;     // measured state x(k)
  const Eigen::VectorXd* xd = nullptr;    // reference x_d(k)
  const Eigen::VectorXd* u = nullptr;     // input u(k) chosen for this sample
  const Eigen::VectorXd* y = nullptr;     // measurement y(k) (app/run/Measurement.h), or null
};

class SampleColumns {
 public:
  virtual ~SampleColumns() = default;
  // Column names, in CSV order (the names are part of the CSV interface: see
  // app/output/CsvColumns.h). Called once, before the loop.
  virtual std::vector<std::string> names() const = 0;
  // Writes names().size() values of sample `s` to `values`.
  virtual void record(const SampleContext& s, double* values) = 0;
};

}  // namespace app
