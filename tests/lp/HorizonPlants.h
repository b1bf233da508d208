// Plants and references for the lp::HorizonLp tests, without Simbody (lp/ knows nothing of it):
// the unit mass and the integrator chain (exact discrete models through lp::discretize) and an
// arm-like plant whose Δ and c change every sample the way the two-link arm's relinearisation does
// (Δ = [0; M(q) dt], c = [0; −M(q) h(q, q̇) dt] with M = H(q)⁻¹ of a planar two-link arm's mass
// matrix), stepped with its own Euler model so that the closed loop is exactly the one the
// controller predicts.
#pragma once

#include <cmath>
#include <initializer_list>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "lp/tracking/Discretization.h"
#include "lp/tracking/HorizonLp.h"

namespace horizon_test {

constexpr double kDt = 1e-3;  // s, sample time of every closed loop here

// n-th order integrator chain ẋ_i = x_{i+1}, ẋ_n = u (n = 2: the unit mass [position, velocity]).
inline Eigen::SparseMatrix<double> chainA(int n) {
  Eigen::SparseMatrix<double> A(n, n);
  for (int i = 0; i + 1 < n; ++i) A.insert(i, i + 1) = 1.0;
  A.makeCompressed();
  return A;
}
inline Eigen::MatrixXd chainB(int n) {
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, 1);
  B(n - 1, 0) = 1.0;
  return B;
}
inline lp::DiscreteModel chainModel(int n, double dt, lp::Discretization d) {
  lp::DiscreteModel m;
  lp::discretize(d, chainA(n), chainB(n), Eigen::VectorXd(), dt, &m);
  return m;
}

// The stack [s, s', …, s^(n−1)] of s(t) = 5 sin t (the report's mass and chain reference).
inline Eigen::VectorXd sineStack(int n, double t) {
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x[i] = 5.0 * std::sin(t + i * M_PI / 2);
  return x;
}

// Dense → sparse keeping exact zeros out (the patterns of the discrete models are structural).
inline Eigen::SparseMatrix<double> sparse(const Eigen::MatrixXd& m) {
  Eigen::SparseMatrix<double> s = m.sparseView(0.0, 0.0);
  s.makeCompressed();
  return s;
}

// Arm-like plant: x = [q1, q2, q̇1, q̇2]; mass matrix of two uniform 1 kg, 1 m rods.
struct ArmLike {
  static Eigen::Matrix2d massMatrix(double q2) {
    const double c = std::cos(q2);
    Eigen::Matrix2d H;
    H << 5.0 / 3.0 + c, 1.0 / 3.0 + 0.5 * c, 1.0 / 3.0 + 0.5 * c, 1.0 / 3.0;
    return H;
  }
  static Eigen::Vector2d coriolis(const Eigen::VectorXd& x) {
    const double s = std::sin(x[1]);
    return Eigen::Vector2d(-s * (x[3] * x[3] + 2 * x[2] * x[3]) * 0.5, 0.5 * s * x[2] * x[2]);
  }
  // Euler model at x: Φ = I + A dt (A = [0 I; 0 0]), Δ = [0; M dt], c = [0; −M h dt].
  static void model(const Eigen::VectorXd& x, double dt, Eigen::MatrixXd* phi,
                    Eigen::MatrixXd* delta, Eigen::VectorXd* c) {
    const Eigen::Matrix2d M = massMatrix(x[1]).inverse();
    *phi = Eigen::MatrixXd::Identity(4, 4);
    phi->topRightCorner(2, 2) = Eigen::Matrix2d::Identity() * dt;
    *delta = Eigen::MatrixXd::Zero(4, 2);
    delta->bottomRows(2) = M * dt;
    *c = Eigen::VectorXd::Zero(4);
    c->tail(2) = -M * coriolis(x) * dt;
  }
  // End-effector height y(q) = sin q1 + sin(q1 + q2) of the unit links and its gradient in q.
  static double endEffectorY(const Eigen::VectorXd& x) { return std::sin(x[0]) + std::sin(x[0] + x[1]); }
  static Eigen::RowVector2d endEffectorYGradient(const Eigen::VectorXd& x) {
    const double c12 = std::cos(x[0] + x[1]);
    return Eigen::RowVector2d(std::cos(x[0]) + c12, c12);
  }
  static Eigen::VectorXd reference(double t) {
    Eigen::VectorXd x(4);
    x << 0.6 + 0.3 * std::sin(t), 1.2 + 0.4 * std::cos(t), 0.3 * std::cos(t), -0.4 * std::sin(t);
    return x;
  }
};

// The arm-like plant's horizon LP as the in-place update tests build it: H steps of dtPred from Φ
// = phi, weights [10, 10, 1, 1], |u_l| <= 50, |x_i| <= 1e3, one wall row *G = [∂y/∂q at x, 0, 0]
// (y the end effector's height); factored: the inputs through K = M(q2) on the input basis
// [0; dtPred·I] (HorizonLpSpec::inputBasis, inputMap), else Δ = delta.
inline lp::HorizonLpSpec armLikeWallSpec(int H, double dtPred, const Eigen::VectorXd& x,
                                         const Eigen::MatrixXd& phi, const Eigen::MatrixXd& delta,
                                         bool factored, Eigen::MatrixXd* G) {
  *G = Eigen::MatrixXd::Zero(1, 4);
  G->leftCols(2) = ArmLike::endEffectorYGradient(x);
  lp::HorizonLpSpec spec;
  spec.horizon = H;
  spec.phi = sparse(phi);
  spec.weights = Eigen::Vector4d(10, 10, 1, 1);
  spec.uLower = Eigen::Vector2d(-50, -50);
  spec.uUpper = Eigen::Vector2d(50, 50);
  spec.xLower = Eigen::Vector4d::Constant(-1e3);
  spec.xUpper = Eigen::Vector4d::Constant(1e3);
  spec.constraints = sparse(*G);
  if (factored) {
    Eigen::MatrixXd basis = Eigen::MatrixXd::Zero(4, 2);
    basis.bottomRows(2) = Eigen::Matrix2d::Identity() * dtPred;
    spec.inputBasis = sparse(basis);
    spec.inputMap = ArmLike::massMatrix(x[1]);
  } else {
    spec.delta = sparse(delta);
  }
  return spec;
}

// One sample of armLikeWallSpec's LP at x and time t (s): *h = the wall y <= 1.385 m linearised
// at x through G's row (the reference rises from 1.373 to 1.412 m over the tests' runs, so it
// binds), targets->col(j) = the reference at t + (j + 1)·dtPred for its H columns. The sample
// points into x, c, *targets and *h.
inline lp::HorizonSample armLikeWallSample(const Eigen::VectorXd& x, const Eigen::MatrixXd& G,
                                           double t, double dtPred, const Eigen::VectorXd& c,
                                           Eigen::MatrixXd* targets, Eigen::VectorXd* h) {
  (*h)[0] = 1.385 - ArmLike::endEffectorY(x) + (G.leftCols(2) * x.head(2))(0);
  for (int j = 0; j < targets->cols(); ++j) targets->col(j) = ArmLike::reference(t + (j + 1) * dtPred);
  lp::HorizonSample sample;
  sample.x = &x;
  sample.targets = targets;
  sample.c = &c;
  sample.h = h;
  return sample;
}

// One closed-loop sample of armLikeWallSpec's LP on every one of lps, in this order: the model
// at x (*delta and *c take ArmLike::model's Δ and c over dtPred), then K = M(q2) (factored) or
// Δ sent to each LP, the wall row *G re-linearised at x and sent to each, and the sample
// (armLikeWallSample's, at time t, s).
inline lp::HorizonSample updateArmLikeWall(std::initializer_list<lp::HorizonLp*> lps,
                                           const Eigen::VectorXd& x, double t, double dtPred,
                                           bool factored, Eigen::MatrixXd* delta,
                                           Eigen::VectorXd* c, Eigen::MatrixXd* G,
                                           Eigen::MatrixXd* targets, Eigen::VectorXd* h) {
  Eigen::MatrixXd phi;
  ArmLike::model(x, dtPred, &phi, delta, c);
  for (lp::HorizonLp* lpm : lps) {
    if (factored) lpm->setInputMap(ArmLike::massMatrix(x[1]));
    else lpm->setDelta(*delta);
  }
  G->leftCols(2) = ArmLike::endEffectorYGradient(x);
  for (lp::HorizonLp* lpm : lps) lpm->setConstraintMatrix(*G);
  return armLikeWallSample(x, *G, t, dtPred, *c, targets, h);
}

}  // namespace horizon_test
