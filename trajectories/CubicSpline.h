// trajectories::CubicSpline — a C² interpolating cubic spline through (t_i, y_i) for several
// channels at once (one shared time grid, e.g. the joints of a reference file).
//
// End conditions: not-a-knot (the third derivative is continuous at the second and the
// second-to-last knots), so the spline is exact — in exact arithmetic — on data from one cubic
// polynomial when there are ≥ 4 knots. With fewer knots the not-a-knot spline degenerates to the
// unique interpolating polynomial of lower degree: 3 knots give the parabola through them, 2 knots
// the straight line. Any knot spacing is allowed (strictly increasing times).
//
// Cost: construction O(N·m) (one tridiagonal solve, N knots, m channels); evaluate() O(log N + m)
// by binary search of the segment, no heap allocation once the output vectors have size m, no
// mutable state (safe to evaluate from several threads).
#pragma once

#include <vector>

#include <Eigen/Dense>

namespace trajectories {

class CubicSpline {
 public:
  // times: N ≥ 2 finite, strictly increasing (s). values: N × m, row i the channels at times[i]
  // (any unit), finite, m ≥ 1. Throws std::invalid_argument otherwise (the message names the
  // offending index); callers that read files check first and report file and line.
  CubicSpline(std::vector<double> times, const Eigen::MatrixXd& values);

  int numKnots() const { return static_cast<int>(times_.size()); }
  int numChannels() const { return static_cast<int>(y_.rows()); }
  const std::vector<double>& times() const { return times_; }
  double startTime() const { return times_.front(); }
  double endTime() const { return times_.back(); }

  // Value, first and second time derivative at t (units per s, per s²); any pointer may be null.
  // Non-null outputs are resized to numChannels() if needed (no allocation if already that size).
  // Outside [startTime, endTime] the end segments' cubics are extended (extrapolation): callers
  // that want to hold the ends do so themselves.
  void evaluate(double t, Eigen::VectorXd* value, Eigen::VectorXd* firstDerivative = nullptr,
                Eigen::VectorXd* secondDerivative = nullptr) const;

  // The same for one derivative order (0: value, 1: first, 2: second) written into out, which
  // must have numChannels() entries (e.g. a segment of a larger vector: xd->head(n)).
  void evaluate(double t, int order, Eigen::Ref<Eigen::VectorXd> out) const;

  // The segment [times[i], times[i+1]] used for t (0 ≤ i ≤ N − 2; the end segments outside).
  int segment(double t) const;

 private:
  std::vector<double> times_;
  Eigen::MatrixXd y_;  // m × N: column i = values at knot i (columns are contiguous)
  Eigen::MatrixXd m_;  // m × N: second derivatives at the knots
};

}  // namespace trajectories
