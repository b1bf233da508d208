// dynamics::InputDisturbance — an additive disturbance d(t) on every input channel of a plant,
// applied by Simbody during integration (the plant integrates its dynamics with u + d(t)) and
// unknown to the controller: Plant::model() does not contain it.
//
// Kinds, per input channel i (every parameter one value for all channels or one per channel):
//   none          d_i = 0 (the default)
//   const:V       d_i = V_i
//   step:T:V      d_i = V_i from time T_i (s) on, 0 before (right-continuous). An edge inside a
//                 sample splits that sample's integration at T_i, so the jump is exact (no error-
//                 control chatter around it).
//   sin:A:OMEGA   d_i = A_i sin(OMEGA_i t), OMEGA in rad/s, t the plant's time (s): evaluated at the
//                 integrator's time at every stage of every step, not held per sample.
//   random:STD    d_i = STD_i · counterGaussian(seed, kDisturbanceStream, k, i): Gaussian, constant
//                 over sample k (k counts samples since the plant's reset()), a pure function of
//                 (seed, k, i): the same seed gives the same sequence, different seeds different
//                 ones, and no state or allocation is needed to evaluate it.
// Units are the input's: N for PointMass, N·m for TwoLinkArm's joints, the chain's x^(n) units.
//
// The value "over sample k" that a plant reports (Plant::currentDisturbance(), the CSV's d1..dr)
// is valueAt(i, k, t_k): the right-continuous value at the start of the sample. For const and
// random it is the value held over the whole sample; for step it is the value at t_k (an edge
// later in the sample applies from T on); for sin it is A sin(OMEGA t_k), the value at t_k.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

#include <Eigen/Dense>

namespace dynamics {

enum class DisturbanceKind { kNone, kConstant, kStep, kSine, kRandom };

class InputDisturbance {
 public:
  InputDisturbance() = default;  // none

  // Each factory throws std::invalid_argument unless every parameter vector has the same size
  // >= 1 and finite entries (STD also >= 0).
  static InputDisturbance constant(const Eigen::VectorXd& value);
  static InputDisturbance step(const Eigen::VectorXd& time, const Eigen::VectorXd& value);
  static InputDisturbance sine(const Eigen::VectorXd& amplitude, const Eigen::VectorXd& omega);
  static InputDisturbance random(const Eigen::VectorXd& stddev, std::uint64_t seed);

  DisturbanceKind kind() const { return kind_; }
  int numChannels() const { return static_cast<int>(magnitude_.size()); }  // 0 for none
  // True for none and for every kind whose magnitudes (V, A or STD) are all 0: a plant then
  // applies nothing, so its trajectory is bitwise the undisturbed one.
  bool isZero() const;
  std::uint64_t seed() const { return seed_; }

  // The part of d_i held constant over the stretch of sample k that starts at time t (const: V;
  // step: V if t >= T else 0; random: STD·N(seed, k, i); sin: 0).
  double heldValue(int channel, std::int64_t sample, double t) const;
  // The sinusoid's A_i and OMEGA_i (0 for every other kind).
  double amplitude(int channel) const;
  double omega(int channel) const;
  // d_i at time t within sample k: combine(heldValue, A_i, OMEGA_i, t).
  double valueAt(int channel, std::int64_t sample, double t) const;
  // The one formula the plants integrate and report: held + A sin(OMEGA t), the sinusoid only
  // when A != 0 (so a held value passes through unchanged, bit for bit).
  static double combine(double held, double amplitude, double omega, double t) {
    return amplitude != 0.0 ? held + amplitude * std::sin(omega * t) : held;
  }
  // All channels into *d (resized only when its size differs; zeros of size `numInputs` for none).
  void valuesAt(std::int64_t sample, double t, int numInputs, Eigen::VectorXd* d) const;
  // The earliest step edge T_i with t0 < T_i < t1, or t1 when there is none (every other kind).
  double nextEdge(double t0, double t1) const;

  // Canonical SPEC text (parseInputDisturbance reads it back), e.g. "sin:0.5:3" or "const:1,-2".
  std::string toString() const;

 private:
  static InputDisturbance make(DisturbanceKind kind, const Eigen::VectorXd& magnitude,
                               const Eigen::VectorXd& second, std::uint64_t seed);
  DisturbanceKind kind_ = DisturbanceKind::kNone;
  Eigen::VectorXd magnitude_;  // V (const, step), A (sin), STD (random)
  Eigen::VectorXd second_;     // T (step), OMEGA (sin); empty otherwise
  std::uint64_t seed_ = 1;     // random only
};

// Parses a disturbance SPEC for a plant with `numInputs` inputs:
//   none | const:V | step:T:V | sin:A:OMEGA | random:STD
// where each of V, T, A, OMEGA, STD is one decimal number (for every input) or a comma list of
// exactly numInputs numbers (one per input, in input order), e.g. "const:1,-0.5" on the arm.
// Numbers are plain decimals (no hex, inf or nan). `seed` keys `random` (the run's --seed).
// Throws std::invalid_argument("<input> '<spec>': <what is wrong>; expected none, const:V, ...")
// naming `input` (the app passes "--disturbance") and the accepted forms.
InputDisturbance parseInputDisturbance(const std::string& spec, int numInputs,
                                       std::uint64_t seed = 1,
                                       const std::string& input = "disturbance");

}  // namespace dynamics
