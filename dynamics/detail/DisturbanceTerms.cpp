#include "dynamics/detail/DisturbanceTerms.h"

#include <utility>

namespace dynamics::detail {

using namespace SimTK;

void DisturbanceTerms::allocate(State& s, SubsystemIndex owner) const {
  owner_ = owner;
  index_ = s.allocateDiscreteVariable(owner, Stage::Dynamics, new Value<Vector>(Vector()));
}

const Vector& DisturbanceTerms::get(const State& s) const {
  // allocate() made this variable a Value<Vector>: a static cast skips Value::downcast's
  // dynamic_cast, which read on every realization is most of this class's cost.
  return static_cast<const Value<Vector>&>(s.getDiscreteVariable(owner_, index_)).get();
}

void DisturbanceTerms::write(State& s, const InputDisturbance& d, long k, double t) const {
  if (d.isZero()) {
    if (get(s).size() != 0) Value<Vector>::updDowncast(s.updDiscreteVariable(owner_, index_)).upd()
                                .resize(0);
    return;
  }
  Vector& v = Value<Vector>::updDowncast(s.updDiscreteVariable(owner_, index_)).upd();
  if (v.size() != 3 * r_) v.resize(3 * r_);
  for (int i = 0; i < r_; ++i) {
    v[i] = d.heldValue(i, k, t);
    v[r_ + i] = d.amplitude(i);
    v[2 * r_ + i] = d.omega(i);
  }
}

DisturbanceMobilityForces::DisturbanceMobilityForces(const SimbodyMatterSubsystem& matter,
                                                     std::vector<MobilizedBodyIndex> channels,
                                                     SubsystemIndex owner)
    : matter_(matter),
      channels_(std::move(channels)),
      owner_(owner),
      terms_(static_cast<int>(channels_.size())) {}

void DisturbanceMobilityForces::calcForce(const State& s, Vector_<SpatialVec>&, Vector_<Vec3>&,
                                          Vector& mobilityForces) const {
  const Vector& terms = terms_.get(s);
  if (terms.size() == 0) return;
  const double t = s.getTime();
  for (int i = 0; i < terms_.numChannels(); ++i) {
    matter_.getMobilizedBody(channels_[i])
        .applyOneMobilityForce(s, MobilizerUIndex(0), terms_.value(terms, i, t), mobilityForces);
  }
}

}  // namespace dynamics::detail
