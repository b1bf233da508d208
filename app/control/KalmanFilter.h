// app::KalmanFilter — the discrete Kalman filter that estimates the state (and optionally a
// constant input disturbance) from the measured positions or the noisy full state (issue 11).
//
// Model: the controller's prediction model, the plant's continuous model ẋ ≈ A x + B u + g at the
// estimate, held over one sample dt with zero-order hold (lp::discretize: exact for the LTI
// plants; for the arm the same relinearisation the LP controller uses, taken at x̂):
//   x(k+1) = Φ x(k) + Δ (u(k) + d(k)) + c,   d(k+1) = d(k) + w_d,   y(k) = x_{1..p}(k) + v(k)
// with Φ = e^{A dt}, Δ = Γ B, c = Γ g, Γ = ∫₀^dt e^{Aτ} dτ (A is constant for every plant: Φ and
// Γ are computed once), y the first p states (Measurement.h). Without disturbance estimation the
// state is x alone (d = 0). Covariances: process Q = q I on x (state units² per sample),
// Q_d = q_d I on d (input units² per sample), measurement R = r I (state units²).
//
// Gain: steady state for the LTI plants (one discrete Riccati equation solved at set-up, then
// x̂ costs one n × n product per sample); time-varying for a plant whose B changes with the state
// (the arm: PlantShape::factoredInputs; robots: PlantShape::stateDependentModel), whose covariance
// is propagated every sample with the model at x̂ (P starts at the steady-state P of the model at
// the start); a time-varying filter also follows a changing A (a robot's Taylor model: Φ and Γ
// discretised anew in useModel(), in held storage: lp::Discretizer).
//
// Per sample k (app/run/ClosedLoop.h):
//   correct(y(k))        x̂(k|k) = x̂(k|k−1) + L (y − x̂_{1..p}(k|k−1)), d̂ likewise;
//   useModel(&model)     model = the plant's model at x̂(k|k); kept for predict(), and with
//                        disturbance estimation B d̂ is folded into model.g, so that the LP's
//                        prediction is Φ x̂ + Δ (u + d̂) + c (offset-free, Muske & Badgwell 2002,
//                        Pannocchia & Rawlings 2003);
//   predict(u(k))        x̂(k+1|k) = Φ x̂ + Δ (u + d̂) + c, d̂ kept (and P propagated).
// None of the three allocates (tests/app/TestEstimation.cpp counts).
#pragma once

#include <Eigen/Dense>

#include "dynamics/Plant.h"
#include "lp/tracking/Discretization.h"

namespace app {

struct KalmanSettings {
  int numStates = 0;          // n
  int numInputs = 0;          // r
  int numMeasured = 0;        // p: y = x_1..x_p, 1 <= p <= n
  bool estimateDisturbance = false;  // augment with d (r states)
  double processNoise = 0.0;      // q > 0, state units² per sample
  double disturbanceNoise = 0.0;  // q_d > 0, input units² per sample (estimateDisturbance)
  double measurementNoise = 0.0;  // r > 0, state units²
  bool timeVarying = false;       // propagate P every sample (B changes with the state)
  double dt = 0.0;                // s
};

// The a-priori steady-state covariance P of the filter Riccati equation
//   P = F P Fᵀ − F P Cᵀ (C P Cᵀ + R)⁻¹ C P Fᵀ + Q
// (F m × m, C p × m, Q m × m symmetric >= 0, R p × p symmetric > 0), by the structure-preserving
// doubling algorithm (Chu, Fan, Lin 2005; quadratic convergence, about log2 of the filter's time
// constant in samples iterations of O(m³)). Throws std::invalid_argument when it does not converge
// to a finite symmetric solution with a relative residual below 1e-8 (e.g. a mode that is neither
// observable nor stable in double precision: a long integrator chain measuring x1 only).
Eigen::MatrixXd solveFilterRiccati(const Eigen::MatrixXd& F, const Eigen::MatrixXd& C,
                                   const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

class KalmanFilter {
 public:
  // `start` is the model at the initial estimate x0 (its A is kept; its B, g give the initial
  // and, for LTI plants, the only Δ and c). Throws std::invalid_argument on bad sizes or
  // non-positive covariances, and what solveFilterRiccati throws.
  KalmanFilter(const KalmanSettings& settings, const dynamics::LinearModel& start);

  // Starts from x̂(0|−1) = x0, d̂ = 0, P at its steady state.
  void reset(const Eigen::VectorXd& x0);
  void correct(const Eigen::VectorXd& y);
  void useModel(dynamics::LinearModel* model);
  void predict(const Eigen::VectorXd& u);

  const Eigen::VectorXd& state() const { return x_; }        // x̂(k|k) after correct()
  const Eigen::VectorXd& disturbance() const { return d_; }  // d̂(k|k) (zeros without)
  const KalmanSettings& settings() const { return s_; }
  const Eigen::MatrixXd& steadyGain() const { return steadyGain_; }  // L, m × p

 private:
  void updateGain();  // time-varying: L from the current a-priori P
  KalmanSettings s_;
  int m_ = 0;  // n, or n + r with the disturbance
  Eigen::MatrixXd phi_, gamma_;  // Φ, Γ (n × n)
  Eigen::VectorXd aValues_;      // A's values Φ and Γ were made from
  Eigen::MatrixXd delta_;        // Δ = Γ B of the last model (n × r)
  Eigen::VectorXd c_;            // c = Γ g of the last model (n)
  Eigen::MatrixXd P_, steadyP_, Q_, R_, gain_, steadyGain_;  // P a priori (m × m), L (m × p)
  Eigen::MatrixXd F_, FP_, S_, gainT_;  // time-varying work: F (m × m), F P, C P Cᵀ + R, Lᵀ
  Eigen::LLT<Eigen::MatrixXd> llt_;
  lp::Discretizer discretizer_;  // a changing A (useModel)
  lp::DiscreteModel unit_;       // its Φ and Γ
  Eigen::VectorXd x_, d_, xNext_, innovation_, gu_;
};

}  // namespace app
