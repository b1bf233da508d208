// CubicSpline: exact on cubic data (values and both derivatives, uneven spacing, several
// channels), interpolation and C² continuity at the knots, not-a-knot ends, the 2- and 3-knot
// degenerate cases, rejection of bad input.
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "trajectories/CubicSpline.h"

namespace {

using trajectories::CubicSpline;

// Two cubics, one per channel: y = c0 + c1 t + c2 t² + c3 t³.
struct Cubic {
  double c0, c1, c2, c3;
  double value(double t) const { return c0 + t * (c1 + t * (c2 + t * c3)); }
  double d1(double t) const { return c1 + t * (2 * c2 + 3 * c3 * t); }
  double d2(double t) const { return 2 * c2 + 6 * c3 * t; }
};

std::vector<double> unevenTimes(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> gap(0.05, 0.7);
  std::vector<double> t{-0.4};
  for (int i = 1; i < n; ++i) t.push_back(t.back() + gap(rng));
  return t;
}

TEST(CubicSpline, ExactOnCubicDataWithUnevenSpacing) {
  const Cubic a{0.3, -1.2, 0.7, 2.5}, b{-2.0, 0.4, -3.1, -0.8};
  for (int n : {4, 5, 9, 40}) {
    const std::vector<double> t = unevenTimes(n, 7u + n);
    Eigen::MatrixXd y(n, 2);
    for (int i = 0; i < n; ++i) y(i, 0) = a.value(t[i]), y(i, 1) = b.value(t[i]);
    const CubicSpline s(t, y);
    Eigen::VectorXd v, d1, d2;
    // Inside, at the knots, and extrapolated a little beyond both ends.
    for (double x = t.front() - 0.2; x <= t.back() + 0.2; x += 0.0137) {
      s.evaluate(x, &v, &d1, &d2);
      const double scale = 1.0 + std::abs(x) * std::abs(x) * std::abs(x);
      EXPECT_NEAR(v[0], a.value(x), 1e-12 * 10 * scale) << "n=" << n << " t=" << x;
      EXPECT_NEAR(v[1], b.value(x), 1e-12 * 10 * scale);
      EXPECT_NEAR(d1[0], a.d1(x), 1e-11 * 10 * scale);
      EXPECT_NEAR(d1[1], b.d1(x), 1e-11 * 10 * scale);
      EXPECT_NEAR(d2[0], a.d2(x), 1e-10 * 10 * scale);
      EXPECT_NEAR(d2[1], b.d2(x), 1e-10 * 10 * scale);
    }
  }
}

TEST(CubicSpline, InterpolatesAndIsTwiceContinuouslyDifferentiableAtKnots) {
  const int n = 12;
  const std::vector<double> t = unevenTimes(n, 3u);
  std::mt19937 rng(11u);
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::MatrixXd y(n, 3);
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) y(i, c) = g(rng);
  const CubicSpline s(t, y);
  Eigen::VectorXd v, vl, vr, d1l, d1r, d2l, d2r, d1, d2;
  // Bounds of |y'|, |y''| (y'' is piecewise linear, so its knot values bound it) and |y'''|
  // (constant per segment), for the continuity bounds below.
  double max1 = 0, max2 = 0, max3 = 0;
  for (double x = t.front(); x <= t.back(); x += 1e-4) {
    s.evaluate(x, nullptr, &d1);
    max1 = std::max(max1, d1.cwiseAbs().maxCoeff());
  }
  for (int i = 0; i + 1 < n; ++i) {
    Eigen::VectorXd a, b;
    s.evaluate(t[i], nullptr, nullptr, &a);
    s.evaluate(t[i + 1], nullptr, nullptr, &b);
    max2 = std::max(max2, std::max(a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff()));
    max3 = std::max(max3, ((b - a) / (t[i + 1] - t[i])).cwiseAbs().maxCoeff());
  }
  const double eps = 1e-7;
  for (int i = 0; i < n; ++i) {
    s.evaluate(t[i], &v);
    EXPECT_EQ(v, y.row(i).transpose()) << "knot " << i;  // exact at the knots
    if (i == 0 || i == n - 1) continue;
    s.evaluate(t[i] - eps, &vl, &d1l, &d2l);
    s.evaluate(t[i] + eps, &vr, &d1r, &d2r);
    // Continuous through the knot: the change over 2 eps is at most 2 eps times the next
    // derivative's bound (plus rounding); a jump of the data's scale would not be.
    EXPECT_LE((vr - vl).cwiseAbs().maxCoeff(), 2 * eps * max1 * 1.01 + 1e-14) << i;
    EXPECT_LE((d1r - d1l).cwiseAbs().maxCoeff(), 2 * eps * max2 * 1.01 + 1e-12) << i;
    EXPECT_LE((d2r - d2l).cwiseAbs().maxCoeff(), 2 * eps * max3 * 1.01 + 1e-10) << i;
  }
  // The second derivative is piecewise linear; its slope (the third derivative) is continuous
  // at the second and the second-to-last knots (not-a-knot), and jumps elsewhere in general.
  auto third = [&](int seg) {
    Eigen::VectorXd a, b;
    s.evaluate(t[seg] + 0.25 * (t[seg + 1] - t[seg]), nullptr, nullptr, &a);
    s.evaluate(t[seg] + 0.75 * (t[seg + 1] - t[seg]), nullptr, nullptr, &b);
    return Eigen::VectorXd((b - a) / (0.5 * (t[seg + 1] - t[seg])));
  };
  EXPECT_LT((third(0) - third(1)).norm(), 1e-8 * (1.0 + third(0).norm()));
  EXPECT_LT((third(n - 3) - third(n - 2)).norm(), 1e-8 * (1.0 + third(n - 2).norm()));
  EXPECT_GT((third(3) - third(4)).norm(), 1e-3);  // an interior knot: a real jump
}

TEST(CubicSpline, TwoKnotsGiveTheLineAndThreeTheParabola) {
  const CubicSpline line({1.0, 3.0}, (Eigen::MatrixXd(2, 1) << 2.0, -4.0).finished());
  Eigen::VectorXd v, d1, d2;
  line.evaluate(2.5, &v, &d1, &d2);
  EXPECT_NEAR(v[0], -2.5, 1e-15);
  EXPECT_NEAR(d1[0], -3.0, 1e-15);
  EXPECT_EQ(d2[0], 0.0);
  // y = 1 − 2t + 3t² through t = 0, 0.3, 1.
  const std::vector<double> t{0.0, 0.3, 1.0};
  Eigen::MatrixXd y(3, 1);
  for (int i = 0; i < 3; ++i) y(i, 0) = 1 - 2 * t[i] + 3 * t[i] * t[i];
  const CubicSpline par(t, y);
  for (double x : {-0.5, 0.1, 0.3, 0.77, 1.4}) {
    par.evaluate(x, &v, &d1, &d2);
    EXPECT_NEAR(v[0], 1 - 2 * x + 3 * x * x, 1e-14);
    EXPECT_NEAR(d1[0], -2 + 6 * x, 1e-13);
    EXPECT_NEAR(d2[0], 6.0, 1e-12);
  }
}

TEST(CubicSpline, SegmentLookupAndOrderEvaluationIntoASubvector) {
  const std::vector<double> t{0.0, 0.1, 0.5, 0.6, 2.0};
  const CubicSpline s(t, Eigen::MatrixXd::Random(5, 2));
  EXPECT_EQ(s.segment(-1.0), 0);
  EXPECT_EQ(s.segment(0.1), 1);
  EXPECT_EQ(s.segment(0.0999), 0);
  EXPECT_EQ(s.segment(2.0), 3);
  EXPECT_EQ(s.segment(7.0), 3);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(6), v, d1;
  s.evaluate(0.33, &v, &d1);
  s.evaluate(0.33, 1, x.segment(2, 2));
  EXPECT_EQ(x.segment(2, 2), d1);
  EXPECT_EQ(x[0], 0.0);
  EXPECT_EQ(x[4], 0.0);
  EXPECT_THROW(s.evaluate(0.33, 3, x.segment(2, 2)), std::invalid_argument);
  EXPECT_THROW(s.evaluate(0.33, 0, x.segment(2, 3)), std::invalid_argument);
}

TEST(CubicSpline, RejectsBadKnots) {
  const Eigen::MatrixXd two = Eigen::MatrixXd::Ones(2, 1);
  EXPECT_THROW(CubicSpline({0.0}, Eigen::MatrixXd::Ones(1, 1)), std::invalid_argument);
  EXPECT_THROW(CubicSpline({0.0, 0.0}, two), std::invalid_argument);
  EXPECT_THROW(CubicSpline({1.0, 0.0}, two), std::invalid_argument);
  EXPECT_THROW(CubicSpline({0.0, NAN}, two), std::invalid_argument);
  EXPECT_THROW(CubicSpline({0.0, 1.0}, Eigen::MatrixXd::Ones(3, 1)), std::invalid_argument);
  Eigen::MatrixXd bad = two;
  bad(1, 0) = INFINITY;
  EXPECT_THROW(CubicSpline({0.0, 1.0}, bad), std::invalid_argument);
}

}  // namespace
