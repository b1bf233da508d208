#include "dynamics/IntegratorChain.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "dynamics/detail/SampleAndHold.h"

namespace dynamics {

using namespace SimTK;

namespace {

// A minimal Simbody System whose only continuous states are the chain's n z-variables and whose
// input u is a discrete variable (so changing it invalidates Stage::Dynamics the Simbody way).
// A System::Guts with no multibody machinery is the cheapest way to have Simbody integrate an ODE
// (shared/simbody-notes.md: faster than a Subsystem in a MultibodySystem or a Force::Custom).
class ChainGuts : public System::Guts {
 public:
  explicit ChainGuts(int n) : n_(n), disturbance_(1) {}
  ChainGuts* cloneImpl() const override { return new ChainGuts(*this); }

  DiscreteVariableIndex inputIndex() const { return inputIndex_; }
  const detail::DisturbanceTerms& disturbance() const { return disturbance_; }

  // Reads z and writes ż through raw pointers: VectorBase element access goes through an
  // out-of-line helper per element, which would dominate the cost at n = 1000.
  static const Real* data(const Vector& v) {
    return v.hasContiguousData() ? v.getContiguousScalarData() : nullptr;
  }

 private:
  int realizeTopologyImpl(State& s) const override {
    s.allocateZ(SubsystemIndex(0), Vector(n_, Real(0)));
    inputIndex_ =
        s.allocateDiscreteVariable(SubsystemIndex(0), Stage::Dynamics, new Value<Real>(0));
    disturbance_.allocate(s, SubsystemIndex(0));
    return 0;
  }

  // ż_i = z_{i+1} (i < n), ż_n = u + d(t): the disturbance enters the derivative at the state's
  // time, like a force in the multibody plants (without one, ż_n = u exactly as before).
  int realizeAccelerationImpl(const State& s) const override {
    const Vector& z = s.getZ();
    Vector& zdot = s.updZDot();
    Real u = Value<Real>::downcast(s.getDiscreteVariable(SubsystemIndex(0), inputIndex_));
    const Vector& terms = disturbance_.get(s);
    if (terms.size() != 0) u += disturbance_.value(terms, 0, s.getTime());
    const Real* zp = data(z);
    Real* zdp = zdot.hasContiguousData() ? zdot.updContiguousScalarData() : nullptr;
    if (zp != nullptr && zdp != nullptr) {
      std::copy(zp + 1, zp + n_, zdp);
      zdp[n_ - 1] = u;
    } else {
      for (int i = 0; i + 1 < n_; ++i) zdot[i] = z[i + 1];
      zdot[n_ - 1] = u;
    }
    return 0;
  }

  int n_;
  mutable DiscreteVariableIndex inputIndex_;  // set once in realizeTopology
  detail::DisturbanceTerms disturbance_;      // its variable is allocated in realizeTopology
};

class ChainSystem : public System {
 public:
  explicit ChainSystem(int n) : guts_(new ChainGuts(n)) {
    adoptSystemGuts(guts_);  // the System owns and deletes the guts
    DefaultSystemSubsystem defaultSubsystem(*this);
  }
  const ChainGuts& guts() const { return *guts_; }

 private:
  ChainGuts* guts_;
};

int checkedOrder(int order) {
  if (order < 1 || order > IntegratorChain::kMaxOrder) {
    std::ostringstream msg;
    msg << "order must be in 1.." << IntegratorChain::kMaxOrder << ", got " << order;
    throw std::invalid_argument(msg.str());
  }
  return order;
}

}  // namespace

struct IntegratorChain::Impl {
  Impl(int order, const IntegratorSettings& s)
      : n(order), system(order), integ(system, s, /*useInfinityNorm=*/true) {
    state = system.realizeTopology();
    input = system.guts().inputIndex();
    A.resize(n, n);
    A.reserve(::Eigen::VectorXi::Constant(n, 1));
    for (int i = 0; i + 1 < n; ++i) A.insert(i, i + 1) = 1.0;
    A.makeCompressed();
    x.setZero(n);
  }

  void setInput(State& s, Real u) const {
    Value<Real>::updDowncast(s.updDiscreteVariable(SubsystemIndex(0), input)) = u;
  }

  void restart(const ::Eigen::VectorXd& x0, double t0) {
    state.setTime(t0);
    Vector& z = state.updZ();
    for (int i = 0; i < n; ++i) z[i] = x0[i];
    setInput(state, 0.0);
    system.realize(state, Stage::Acceleration);
    integ.initialize(state);
    readState();
  }

  void readState() {
    const Vector& z = integ.getState().getZ();
    if (const Real* zp = ChainGuts::data(z)) {
      std::copy(zp, zp + n, x.data());
    } else {
      for (int i = 0; i < n; ++i) x[i] = z[i];
    }
  }

  int n;
  ChainSystem system;
  detail::SampleAndHoldIntegrator integ;
  DiscreteVariableIndex input;
  State state;  // template state for reset()
  ::Eigen::SparseMatrix<double> A;
  ::Eigen::VectorXd x;
};

IntegratorChain::IntegratorChain(int order, IntegratorSettings settings) : Plant(settings) {
  impl_ = std::make_unique<Impl>(checkedOrder(order), settings_);
  impl_->restart(::Eigen::VectorXd::Zero(order), 0.0);
}

IntegratorChain::~IntegratorChain() = default;
IntegratorChain::IntegratorChain(IntegratorChain&&) noexcept = default;
IntegratorChain& IntegratorChain::operator=(IntegratorChain&&) noexcept = default;

int IntegratorChain::numStates() const { return impl_->n; }
int IntegratorChain::order() const { return impl_->n; }

void IntegratorChain::reset(const ::Eigen::VectorXd& x0, double t0) {
  requireFiniteVector(x0, impl_->n, "IntegratorChain initial state x0");
  if (!std::isfinite(t0)) {
    throw std::invalid_argument("IntegratorChain initial time t0 must be finite");
  }
  impl_->restart(x0, t0);
  t0_ = t0;
  k_ = 0;
}

void IntegratorChain::step(const ::Eigen::VectorXd& u) {
  requireFiniteVector(u, 1, "IntegratorChain input u");
  Impl& c = *impl_;
  const double tNext = t0_ + static_cast<double>(k_ + 1) * settings_.sampleTime;
  detail::requireProgress(c.integ, tNext);
  c.setInput(c.integ.updInputState(), u[0]);
  c.integ.advanceSample(*this, k_, tNext, disturbance_, c.system.guts().disturbance());
  ++k_;
  c.readState();
}

const ::Eigen::VectorXd& IntegratorChain::state() const { return impl_->x; }

void IntegratorChain::model(LinearModel* out) const {
  const int n = impl_->n;
  detail::assignSparse(impl_->A, &out->A);
  detail::zeroed(&out->B, n, 1);
  out->B(n - 1, 0) = 1.0;
  detail::zeroed(&out->g, n);
}

IntegratorStats IntegratorChain::integratorStats() const { return impl_->integ.stats(); }

}  // namespace dynamics
