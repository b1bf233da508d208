#include "trajectories/CubicSpline.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace trajectories {

CubicSpline::CubicSpline(std::vector<double> times, const Eigen::MatrixXd& values)
    : times_(std::move(times)) {
  const int N = static_cast<int>(times_.size());
  if (N < 2) {
    throw std::invalid_argument("CubicSpline: needs at least 2 knots, got " + std::to_string(N));
  }
  if (values.rows() != N || values.cols() < 1) {
    std::ostringstream msg;
    msg << "CubicSpline: values must be " << N << " x m (m >= 1), got " << values.rows() << " x "
        << values.cols();
    throw std::invalid_argument(msg.str());
  }
  for (int i = 0; i < N; ++i) {
    if (!std::isfinite(times_[i]) || !values.row(i).allFinite()) {
      throw std::invalid_argument("CubicSpline: non-finite time or value at knot " +
                                  std::to_string(i));
    }
    if (i > 0 && !(times_[i] > times_[i - 1])) {
      std::ostringstream msg;
      msg.precision(17);
      msg << "CubicSpline: times must be strictly increasing, knot " << i << " has t=" << times_[i]
          << " after t=" << times_[i - 1];
      throw std::invalid_argument(msg.str());
    }
  }
  const int m = static_cast<int>(values.cols());
  y_ = values.transpose();
  m_ = Eigen::MatrixXd::Zero(m, N);
  if (N == 2) return;  // the line: zero curvature
  std::vector<double> h(N - 1);
  for (int i = 0; i + 1 < N; ++i) h[i] = times_[i + 1] - times_[i];
  // Divided differences s_i = (y_{i+1} − y_i)/h_i.
  Eigen::MatrixXd slope(m, N - 1);
  for (int i = 0; i + 1 < N; ++i) slope.col(i) = (y_.col(i + 1) - y_.col(i)) / h[i];
  if (N == 3) {
    // Not-a-knot at the only interior knot from both ends: the parabola, constant y''.
    const Eigen::VectorXd curvature = 2.0 * (slope.col(1) - slope.col(0)) / (h[0] + h[1]);
    for (int i = 0; i < 3; ++i) m_.col(i) = curvature;
    return;
  }
  // Continuity of y' at the interior knots i = 1..N−2:
  //   h_{i−1} M_{i−1} + 2 (h_{i−1} + h_i) M_i + h_i M_{i+1} = 6 (s_i − s_{i−1}),
  // with M_0 and M_{N−1} eliminated by the not-a-knot conditions
  //   M_0 = ((h_0 + h_1) M_1 − h_0 M_2) / h_1,   M_{N−1} likewise at the other end.
  // The reduced system in M_1..M_{N−2} is tridiagonal and strictly diagonally dominant (the
  // modified first row: diagonal (h0+h1)(h0+2h1)/h1 > |h1² − h0²|/h1), so Thomas' algorithm
  // without pivoting is stable.
  const int K = N - 2;  // unknowns M_1..M_{N−2}, index k = i − 1
  std::vector<double> sub(K, 0.0), diag(K), sup(K, 0.0);
  Eigen::MatrixXd rhs(m, K);
  for (int k = 0; k < K; ++k) {
    const int i = k + 1;
    sub[k] = h[i - 1];
    diag[k] = 2.0 * (h[i - 1] + h[i]);
    sup[k] = h[i];
    rhs.col(k) = 6.0 * (slope.col(i) - slope.col(i - 1));
  }
  // First row: substitute M_0.
  diag[0] += h[0] * (h[0] + h[1]) / h[1];
  sup[0] -= h[0] * h[0] / h[1];
  sub[0] = 0.0;
  // Last row: substitute M_{N−1} = ((h_{N−3} + h_{N−2}) M_{N−2} − h_{N−2} M_{N−3}) / h_{N−3}.
  const double ha = h[N - 3], hb = h[N - 2];
  diag[K - 1] += hb * (ha + hb) / ha;
  sub[K - 1] -= hb * hb / ha;
  sup[K - 1] = 0.0;
  // Thomas forward sweep (for K = 2 the two modified rows are the whole system).
  for (int k = 1; k < K; ++k) {
    const double w = sub[k] / diag[k - 1];
    diag[k] -= w * sup[k - 1];
    rhs.col(k) -= w * rhs.col(k - 1);
  }
  m_.col(K) = rhs.col(K - 1) / diag[K - 1];
  for (int k = K - 2; k >= 0; --k) m_.col(k + 1) = (rhs.col(k) - sup[k] * m_.col(k + 2)) / diag[k];
  m_.col(0) = ((h[0] + h[1]) * m_.col(1) - h[0] * m_.col(2)) / h[1];
  m_.col(N - 1) = ((ha + hb) * m_.col(N - 2) - hb * m_.col(N - 3)) / ha;
}

int CubicSpline::segment(double t) const {
  // First knot strictly after t, minus one, kept inside [0, N − 2].
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  const int i = static_cast<int>(it - times_.begin()) - 1;
  return std::clamp(i, 0, numKnots() - 2);
}

void CubicSpline::evaluate(double t, int order, Eigen::Ref<Eigen::VectorXd> out) const {
  if (out.size() != numChannels() || order < 0 || order > 2) {
    throw std::invalid_argument("CubicSpline::evaluate: order must be 0, 1 or 2 and the output " +
                                std::to_string(numChannels()) + " long");
  }
  const int i = segment(t);
  const double h = times_[i + 1] - times_[i];
  // Local coordinates: a = (t_{i+1} − t)/h, b = (t − t_i)/h (a + b = 1 inside the segment; the
  // same polynomial outside it). Exactly y_i at t = t_i and y_{i+1} at t = t_{i+1}.
  const double b = (t - times_[i]) / h, a = (times_[i + 1] - t) / h;
  if (order == 0) {
    const double ca = (a * a * a - a) * h * h / 6.0, cb = (b * b * b - b) * h * h / 6.0;
    out.noalias() = a * y_.col(i) + b * y_.col(i + 1) + ca * m_.col(i) + cb * m_.col(i + 1);
  } else if (order == 1) {
    const double ca = -(3.0 * a * a - 1.0) * h / 6.0, cb = (3.0 * b * b - 1.0) * h / 6.0;
    out.noalias() = (y_.col(i + 1) - y_.col(i)) / h + ca * m_.col(i) + cb * m_.col(i + 1);
  } else {
    out.noalias() = a * m_.col(i) + b * m_.col(i + 1);
  }
}

void CubicSpline::evaluate(double t, Eigen::VectorXd* value, Eigen::VectorXd* firstDerivative,
                           Eigen::VectorXd* secondDerivative) const {
  Eigen::VectorXd* outs[3] = {value, firstDerivative, secondDerivative};
  for (int order = 0; order < 3; ++order) {
    if (!outs[order]) continue;
    if (outs[order]->size() != numChannels()) outs[order]->resize(numChannels());
    evaluate(t, order, *outs[order]);
  }
}

}  // namespace trajectories
