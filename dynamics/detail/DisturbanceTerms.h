// Internal (not installed): how a plant carries its InputDisturbance inside the Simbody State, and
// the Simbody force that applies it to mobilities.
//
// DisturbanceTerms is one discrete state variable (Stage::Dynamics, so writing it invalidates the
// forces the Simbody way) holding a Vector that is empty without a disturbance, and otherwise
// [held_1..r, A_1..r, OMEGA_1..r] for the current stretch of the current sample. At any state the
// disturbance on channel i is InputDisturbance::combine(held_i, A_i, OMEGA_i, t) with t the
// state's own time, so a sinusoid is evaluated at every integrator stage while the held part
// (const, step, random) changes only where the plant rewrites the terms (sample starts and step
// edges). A zero disturbance leaves the variable empty and untouched: the undisturbed plant's
// arithmetic, and hence its trajectory, is bitwise what it was without this machinery.
#pragma once

#include <Simbody.h>

#include <vector>

#include "dynamics/InputDisturbance.h"

namespace dynamics::detail {

class DisturbanceTerms {
 public:
  explicit DisturbanceTerms(int numChannels) : r_(numChannels) {}
  int numChannels() const { return r_; }

  // From the owning subsystem's realizeTopology (const there, hence the mutable indices).
  void allocate(SimTK::State& s, SimTK::SubsystemIndex owner) const;
  const SimTK::Vector& get(const SimTK::State& s) const;
  // d_i at time t from non-empty terms.
  double value(const SimTK::Vector& terms, int i, double t) const {
    return InputDisturbance::combine(terms[i], terms[r_ + i], terms[2 * r_ + i], t);
  }
  // Writes the terms for the stretch of sample k that starts at time t: resizes only when the
  // disturbance appears or disappears, otherwise writes 3r numbers in place (no allocation).
  // A zero d with empty terms does nothing.
  void write(SimTK::State& s, const InputDisturbance& d, long k, double t) const;

 private:
  int r_;
  mutable SimTK::SubsystemIndex owner_;
  mutable SimTK::DiscreteVariableIndex index_;
};

// True when the terms at s hold a non-zero sinusoid amplitude, i.e. when d depends on the time
// within the stretch (InputDisturbance::combine passes a held value through unchanged otherwise).
inline bool anyAmplitude(const DisturbanceTerms& terms, const SimTK::State& s) {
  const SimTK::Vector& v = terms.get(s);
  const int r = terms.numChannels();
  if (v.size() == 0) return false;
  for (int i = 0; i < r; ++i)
    if (v[r + i] != 0.0) return true;
  return false;
}

// Adds d_i to the first mobility of one mobilized body per channel (the mass's slider force, the
// arm's joint torques), at the state's time, after the held inputs (Force::MobilityDiscreteForce)
// have been summed: the disturbance is a Simbody force like the input, and only the sum u + d
// reaches the equations of motion. Cost per realization without a disturbance: one discrete-
// variable read; with one: r sums (and r sines for `sin`).
class DisturbanceMobilityForces : public SimTK::Force::Custom::Implementation {
 public:
  // `owner` is the GeneralForceSubsystem that holds the force (it owns the terms variable).
  DisturbanceMobilityForces(const SimTK::SimbodyMatterSubsystem& matter,
                            std::vector<SimTK::MobilizedBodyIndex> channels,
                            SimTK::SubsystemIndex owner);
  const DisturbanceTerms& terms() const { return terms_; }

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>& particleForces,
                 SimTK::Vector& mobilityForces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
  void realizeTopology(SimTK::State& s) const override { terms_.allocate(s, owner_); }

 private:
  const SimTK::SimbodyMatterSubsystem& matter_;
  std::vector<SimTK::MobilizedBodyIndex> channels_;
  SimTK::SubsystemIndex owner_;
  DisturbanceTerms terms_;
};

}  // namespace dynamics::detail
