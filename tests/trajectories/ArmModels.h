// Test robots as trajectories::TipKinematics, each in closed form and independent of the code
// under test: the planar two-link arm (trajectories/TwoLinkKinematics), a UR5-like 6-joint arm
// from its standard Denavit–Hartenberg table (geometric Jacobian), a redundant planar 4-link arm.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Dense>

#include "trajectories/TipKinematics.h"
#include "trajectories/TwoLinkKinematics.h"

namespace arms {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The report's arm in the x–y plane (z = 0), q = [θ1, θ2].
class TwoLinkTip : public trajectories::TipKinematics {
 public:
  explicit TwoLinkTip(trajectories::ArmGeometry g = {},
                      Eigen::Vector2d lower = Eigen::Vector2d::Constant(-kInf),
                      Eigen::Vector2d upper = Eigen::Vector2d::Constant(kInf))
      : g_(g), lower_(lower), upper_(upper) {}
  int numJoints() const override { return 2; }
  void evaluate(const Eigen::VectorXd& q, Eigen::Vector3d* p, Eigen::MatrixXd* J) const override {
    const Eigen::Vector2d q2 = q.head<2>();
    const Eigen::Vector2d pp = trajectories::forwardKinematics(g_, q2);
    *p << pp[0], pp[1], 0.0;
    if (J) {
      J->setZero(3, 2);
      J->topRows<2>() = trajectories::jacobian(g_, q2);
    }
  }
  Eigen::VectorXd lowerLimits() const override { return lower_; }
  Eigen::VectorXd upperLimits() const override { return upper_; }

 private:
  trajectories::ArmGeometry g_;
  Eigen::Vector2d lower_, upper_;
};

// Planar chain of revolute joints about z with the given link lengths (m); q_i relative angles.
class PlanarChainTip : public trajectories::TipKinematics {
 public:
  explicit PlanarChainTip(std::vector<double> lengths) : l_(std::move(lengths)) {}
  int numJoints() const override { return static_cast<int>(l_.size()); }
  void evaluate(const Eigen::VectorXd& q, Eigen::Vector3d* p, Eigen::MatrixXd* J) const override {
    const int n = numJoints();
    std::vector<double> c(n), s(n);
    double phi = 0.0;
    for (int i = 0; i < n; ++i) {
      phi += q[i];
      c[i] = std::cos(phi), s[i] = std::sin(phi);
    }
    p->setZero();
    for (int i = 0; i < n; ++i) (*p)[0] += l_[i] * c[i], (*p)[1] += l_[i] * s[i];
    if (J) {
      J->setZero(3, n);
      // ∂p/∂q_j: every link from j on turns with q_j.
      for (int j = 0; j < n; ++j) {
        for (int i = j; i < n; ++i) (*J)(0, j) -= l_[i] * s[i], (*J)(1, j) += l_[i] * c[i];
      }
    }
  }
  Eigen::VectorXd lowerLimits() const override { return Eigen::VectorXd::Constant(numJoints(), -kInf); }
  Eigen::VectorXd upperLimits() const override { return Eigen::VectorXd::Constant(numJoints(), kInf); }

 private:
  std::vector<double> l_;
};

// UR5-like arm: standard DH (Universal Robots' published UR5 table), base at the origin, tip at
// the flange origin (frame 6). Geometric Jacobian J_i = z_{i−1} × (p − o_{i−1}).
class Ur5Tip : public trajectories::TipKinematics {
 public:
  explicit Ur5Tip(Eigen::VectorXd lower = Eigen::VectorXd::Constant(6, -2 * M_PI),
                  Eigen::VectorXd upper = Eigen::VectorXd::Constant(6, 2 * M_PI))
      : lower_(std::move(lower)), upper_(std::move(upper)) {}
  int numJoints() const override { return 6; }
  void evaluate(const Eigen::VectorXd& q, Eigen::Vector3d* p, Eigen::MatrixXd* J) const override {
    static constexpr std::array<double, 6> d{0.089159, 0.0, 0.0, 0.10915, 0.09465, 0.0823};
    static constexpr std::array<double, 6> a{0.0, -0.425, -0.39225, 0.0, 0.0, 0.0};
    static constexpr std::array<double, 6> alpha{M_PI / 2, 0.0, 0.0, M_PI / 2, -M_PI / 2, 0.0};
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    std::array<Eigen::Vector3d, 6> z, o;
    for (int i = 0; i < 6; ++i) {
      z[i] = T.block<3, 1>(0, 2);
      o[i] = T.block<3, 1>(0, 3);
      const double ct = std::cos(q[i]), st = std::sin(q[i]);
      const double ca = std::cos(alpha[i]), sa = std::sin(alpha[i]);
      Eigen::Matrix4d A;
      A << ct, -st * ca, st * sa, a[i] * ct,
           st, ct * ca, -ct * sa, a[i] * st,
           0.0, sa, ca, d[i],
           0.0, 0.0, 0.0, 1.0;
      T = T * A;
    }
    *p = T.block<3, 1>(0, 3);
    if (J) {
      J->resize(3, 6);
      for (int i = 0; i < 6; ++i) J->col(i) = z[i].cross(*p - o[i]);
    }
  }
  Eigen::VectorXd lowerLimits() const override { return lower_; }
  Eigen::VectorXd upperLimits() const override { return upper_; }

 private:
  Eigen::VectorXd lower_, upper_;
};

// Finite-difference Jacobian, to check an analytic one.
inline Eigen::MatrixXd numericJacobian(const trajectories::TipKinematics& k, const Eigen::VectorXd& q) {
  const double h = 1e-6;
  Eigen::MatrixXd J(3, k.numJoints());
  Eigen::Vector3d pp, pm;
  for (int j = 0; j < k.numJoints(); ++j) {
    Eigen::VectorXd qp = q, qm = q;
    qp[j] += h, qm[j] -= h;
    k.evaluate(qp, &pp, nullptr);
    k.evaluate(qm, &pm, nullptr);
    J.col(j) = (pp - pm) / (2 * h);
  }
  return J;
}

inline Eigen::Vector3d tip(const trajectories::TipKinematics& k, const Eigen::VectorXd& q) {
  Eigen::Vector3d p;
  k.evaluate(q, &p, nullptr);
  return p;
}

}  // namespace arms
