#include "app/control/HorizonController.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "app/control/SampleIterationLimit.h"
#include "app/control/SmallInverse.h"
#include "trajectories/ReferenceMemo.h"

namespace app {

struct HorizonController::Impl {
  HorizonControllerSettings s;
  int n = 0, r = 0;
  const trajectories::Reference* reference = nullptr;
  // The horizon's targets through a memo keyed by the exact time: most of a sample's H times
  // were evaluated, bit for bit, at an earlier sample (trajectories/ReferenceMemo.h has the
  // numbers). Made at the first control() call, sized for H and Δt_pred / dt.
  std::unique_ptr<trajectories::ReferenceMemo> memo;
  StateConstraints* constraints = nullptr;
  std::unique_ptr<lp::Solver> pendingSolver;
  std::unique_ptr<lp::HorizonLp> lp;
  const volatile std::sig_atomic_t* interrupt = nullptr;  // interruptSolvesWith
  double dtPred = 0.0;               // s
  Eigen::VectorXd aValues;           // A's values the discretisation was made from
  lp::DiscreteModel unit;            // Φ and Γ (as delta, the discretisation of B = I)
  lp::Discretizer discretizer;       // re-discretises a changed A without allocating
  Eigen::MatrixXd delta, inputMap, G, targets;
  Eigen::VectorXd c, h;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  lp::HorizonSolution last;
  HorizonTrace* trace = nullptr;
  bool phiChanged = false;

  void discretizeUnit(const dynamics::LinearModel& m) {
    discretizer.discretizeUnit(s.discretization, m.A, dtPred, &unit);  // held storage
    aValues = Eigen::Map<const Eigen::VectorXd>(m.A.valuePtr(), m.A.nonZeros());
  }
  bool aChanged(const dynamics::LinearModel& m) const {
    return m.A.nonZeros() != aValues.size() ||
           Eigen::Map<const Eigen::VectorXd>(m.A.valuePtr(), m.A.nonZeros()) != aValues;
  }
  // K = (lower r × r block of B)⁻¹; B's other rows must be zero (factored inputs).
  void updateInputMap(const Eigen::MatrixXd& B) {
    if (B.topRows(n - r).cwiseAbs().maxCoeff() != 0.0)
      throw std::invalid_argument(
          "HorizonController: factored inputs need B = [0; K^-1] (zero rows above the last r)");
    if (r == 2) {
      // The arm: Eigen's operations for this size without its dynamic-size LU and triangular
      // solves (bitwise the same K: app/control/SmallInverse.h, tests/app/TestSmallInverse.cpp).
      if (inputMap.rows() != 2 || inputMap.cols() != 2) inputMap.resize(2, 2);  // first call only
      const double block[4] = {B(n - 2, 0), B(n - 1, 0), B(n - 2, 1), B(n - 1, 1)};
      inverse2x2AsPartialPivLu(block, inputMap.data());
      return;
    }
    lu.compute(B.bottomRows(r));
    // Solved into the held matrix: lu.inverse() evaluates through a temporary (a heap allocation
    // per sample, issue 20).
    inputMap.noalias() = lu.solve(Eigen::MatrixXd::Identity(r, r));
  }
  // The targets of the last `period` samples (period = Δt_pred / dt, 0: none kept), slot
  // (sample count mod period), with their times' bit patterns: column j of this sample is
  // column j + 1 of the slot's sample when its time is bitwise that one (the receding horizon
  // one stage on), copied instead of looked up in the memo (the memo's value for that time:
  // Reference::evaluate depends on t alone). In place in ascending j (column j + 1 is read
  // before it is written). `current` is the matrix the last fillTargets filled.
  int period = 0;
  long long targetSamples = 0;
  std::vector<Eigen::MatrixXd> targetRing;
  std::vector<std::uint64_t> targetTimes;  // period · H
  std::vector<char> targetFilled;          // period
  const Eigen::MatrixXd* current = nullptr;
  static std::uint64_t bitsOf(double v) {
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
  }
  void fillTargets(double t, double dt) {
    const double delay = s.base.referenceAtNextSample ? 1.0 : 0.0;
    const double k = std::round(t / dt);
    const int H = s.horizon;
    Eigen::MatrixXd* out = &targets;
    std::uint64_t* times = nullptr;
    bool filled = false;
    if (period > 0) {
      const int slot = static_cast<int>(targetSamples % period);
      ++targetSamples;
      out = &targetRing[static_cast<std::size_t>(slot)];
      times = targetTimes.data() + static_cast<std::ptrdiff_t>(slot) * H;
      filled = targetFilled[static_cast<std::size_t>(slot)] != 0;
      targetFilled[static_cast<std::size_t>(slot)] = 1;
    }
    double* __restrict col = out->data();
    for (int j = 0; j < H; ++j) {
      // At Δt_pred = dt the times are (k + j − 1 + δ)·dt exactly as the closed loop's x_d(k+1).
      const double tj = dtPred == dt ? (k + j + delay) * dt : t + (j + delay) * dtPred;
      double* __restrict cj = col + static_cast<std::ptrdiff_t>(j) * n;
      if (times != nullptr) {
        const std::uint64_t bits = bitsOf(tj);
        const bool shifted = filled && j + 1 < H && times[j + 1] == bits;
        times[j] = bits;  // times[j + 1] was read above
        if (shifted) {
          const double* __restrict next = cj + n;
          for (int i = 0; i < n; ++i) cj[i] = next[i];
          continue;
        }
      }
      const double* v = memo->value(tj);
      for (int i = 0; i < n; ++i) cj[i] = v[i];
    }
    current = out;
  }
  void build(const ControlInput& in);
};

void HorizonController::Impl::build(const ControlInput& in) {
  const dynamics::LinearModel& m = *in.model;
  dtPred = s.predictionDt > 0.0 ? s.predictionDt : in.dt;
  if (reference->size() != n) {
    std::ostringstream os;
    os << "HorizonController: the reference has " << reference->size() << " values, expected "
       << n << " (the states)";
    throw std::invalid_argument(os.str());
  }
  // Sample grids per prediction step (the memo's size only; clamped, the ratio may be anything).
  const int stepsPerPrediction = static_cast<int>(std::clamp(std::round(dtPred / in.dt), 1.0, 1e6));
  memo = std::make_unique<trajectories::ReferenceMemo>(
      *reference, trajectories::ReferenceMemo::setsForHorizon(s.horizon, stepsPerPrediction, n));
  discretizeUnit(m);
  lp::HorizonLpSpec spec;
  spec.horizon = s.horizon;
  if (s.structuralPhiPattern) {
    // Reachability closure of I + pattern(A) by repeated squaring (n is a robot's 2 × joints).
    Eigen::MatrixXd reach = Eigen::MatrixXd::Identity(n, n);
    for (int k = 0; k < m.A.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(m.A, k); it; ++it) reach(it.row(), it.col()) = 1.0;
    for (Eigen::Index before = -1, now = (reach.array() != 0.0).count(); now != before;) {
      reach = ((reach * reach).array() != 0.0).cast<double>().matrix();
      before = now;
      now = (reach.array() != 0.0).count();
    }
    std::vector<Eigen::Triplet<double>> entries;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        if (reach(i, j) != 0.0 || unit.phi(i, j) != 0.0) entries.emplace_back(i, j, unit.phi(i, j));
    spec.phi.resize(n, n);
    spec.phi.setFromTriplets(entries.begin(), entries.end());
  } else {
    spec.phi = unit.phi.sparseView(0.0, 0.0);
  }
  delta.noalias() = unit.delta * m.B;
  const bool factored = s.factoredInputs && s.inputWeight == 0.0 && s.rateWeight == 0.0;
  if (factored) {
    updateInputMap(m.B);
    spec.inputBasis = unit.delta.rightCols(r).sparseView(0.0, 0.0);
    spec.inputMap = inputMap;
  } else {
    // Whole rows of Δ in the pattern: an entry exactly zero now may not be at the next sample.
    std::vector<Eigen::Triplet<double>> entries;
    for (int i = 0; i < n; ++i)
      if (delta.row(i).cwiseAbs().maxCoeff() != 0.0)
        for (int j = 0; j < r; ++j) entries.emplace_back(i, j, delta(i, j));
    spec.delta.resize(n, r);
    spec.delta.setFromTriplets(entries.begin(), entries.end());
  }
  spec.weights = s.base.weights;
  spec.terminalWeights = s.terminalWeights;
  spec.inputWeight = s.inputWeight;
  spec.rateWeight = s.rateWeight;
  spec.uLower = s.base.uLower;
  spec.uUpper = s.base.uUpper;
  spec.xLower = s.base.xLower;
  spec.xUpper = s.base.xUpper;
  spec.softStateBoundWeight = s.softStateBoundWeight;
  if (constraints) {
    Eigen::SparseMatrix<double> pattern = constraints->pattern();
    constraints->evaluate(in.t, *in.x, &G, &h);
    for (int k = 0; k < pattern.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(pattern, k); it; ++it)
        it.valueRef() = G(it.row(), it.col());
    spec.constraints = pattern;
  }
  std::unique_ptr<lp::Solver> solver =
      pendingSolver ? std::move(pendingSolver) : lp::makeSolver(s.base.solver);
  if (trace) {
    trace->spec = spec;
    trace->factored = factored;
    trace->constrained = constraints != nullptr;
  }
  lp = std::make_unique<lp::HorizonLp>(spec, std::move(solver));
  lp->setWarmStart(s.base.warmStart);
  lp->setIterationLimit(sampleIterationLimit(lp->numRows(), lp->numCols()));
  lp->setTimeLimit(s.base.lpTimeLimitSeconds);
  lp->setInterrupt(interrupt);
  // The targets recur one column down every Δt_pred / dt samples (fillTargets' times): the LP
  // keeps that many samples' products Φ t(j) (bitwise the same rows; lp::HorizonLp::setTargetPeriod).
  if (stepsPerPrediction <= lp::kMaxTargetPeriod) {
    lp->setTargetPeriod(stepsPerPrediction);
    period = stepsPerPrediction;  // fillTargets' ring, the same period
    targetRing.assign(static_cast<std::size_t>(period), Eigen::MatrixXd::Zero(n, s.horizon));
    targetTimes.assign(static_cast<std::size_t>(period) * static_cast<std::size_t>(s.horizon), 0);
    targetFilled.assign(static_cast<std::size_t>(period), 0);
    targetSamples = 0;
  }
  targets.resize(n, s.horizon);
}

HorizonController::HorizonController(const HorizonControllerSettings& settings, int numStates,
                                     int numInputs, const trajectories::Reference& reference,
                                     StateConstraints* constraints)
    : impl_(std::make_unique<Impl>()) {
  if (numStates < 1 || numInputs < 1 || numInputs > numStates) {
    std::ostringstream os;
    os << "HorizonController: expected 1 <= numInputs <= numStates, got " << numStates
       << " states and " << numInputs << " inputs";
    throw std::invalid_argument(os.str());
  }
  if (settings.horizon < 1 || settings.horizon > lp::kMaxHorizon)
    throw std::invalid_argument("HorizonController: horizon must be in 1.." +
                                std::to_string(lp::kMaxHorizon) + ", got " +
                                std::to_string(settings.horizon));
  if (!(std::isfinite(settings.predictionDt) && settings.predictionDt >= 0.0))
    throw std::invalid_argument("HorizonController: predictionDt must be finite and >= 0 (0 = dt)");
  Impl& d = *impl_;
  d.s = settings;
  d.n = numStates;
  d.r = numInputs;
  d.reference = &reference;
  d.constraints = constraints;
  d.pendingSolver = lp::makeSolver(settings.base.solver);
  d.c = Eigen::VectorXd::Zero(numStates);
}

HorizonController::~HorizonController() = default;

void HorizonController::interruptSolvesWith(const volatile std::sig_atomic_t* flag) {
  impl_->interrupt = flag;
  if (impl_->lp) impl_->lp->setInterrupt(flag);
}

ControlStats HorizonController::control(const ControlInput& in, Eigen::VectorXd* u) {
  Impl& d = *impl_;
  if (!in.x || !in.model || !u)
    throw std::invalid_argument("HorizonController::control: x, model and u must be given");
  if (!(std::isfinite(in.dt) && in.dt > 0.0))
    throw std::invalid_argument("HorizonController::control: dt must be finite and > 0");
  const dynamics::LinearModel& m = *in.model;
  if (in.x->size() != d.n || m.A.rows() != d.n || m.A.cols() != d.n || m.B.rows() != d.n ||
      m.B.cols() != d.r || (m.g.size() != 0 && m.g.size() != d.n)) {
    std::ostringstream os;
    os << "HorizonController::control: expected x of " << d.n << ", A " << d.n << "x" << d.n
       << ", B " << d.n << "x" << d.r << ", g of 0 or " << d.n << " entries";
    throw std::invalid_argument(os.str());
  }
  const bool factored = d.s.factoredInputs && d.s.inputWeight == 0.0 && d.s.rateWeight == 0.0;
  if (!d.lp) {
    d.build(in);
  } else {
    d.phiChanged = d.aChanged(m);
    if (d.phiChanged) {
      d.discretizeUnit(m);
      d.lp->setPhi(d.unit.phi);
    }
    if (factored) {
      d.updateInputMap(m.B);
      d.lp->setInputMap(d.inputMap);
    } else {
      d.delta.noalias() = d.unit.delta * m.B;
      d.lp->setDelta(d.delta);
    }
    if (d.constraints) {
      d.constraints->evaluate(in.t, *in.x, &d.G, &d.h);
      d.lp->setConstraintMatrix(d.G);
    }
  }
  if (m.g.size() == d.n) d.c.noalias() = d.unit.delta * m.g;
  d.fillTargets(in.t, in.dt);
  lp::HorizonSample sample;
  sample.x = in.x;
  sample.targets = d.current;
  sample.c = &d.c;
  if (d.constraints) sample.h = &d.h;
  if (d.trace) {
    HorizonTrace& tr = *d.trace;
    tr.phi.push_back(d.phiChanged ? d.unit.phi : Eigen::MatrixXd());
    tr.model.push_back(factored ? d.inputMap : d.delta);
    tr.G.push_back(d.constraints ? d.G : Eigen::MatrixXd());
    tr.h.push_back(d.constraints ? d.h : Eigen::VectorXd());
    tr.targets.push_back(*d.current);
    tr.x.push_back(*in.x);
    tr.c.push_back(d.c);
  }
  d.phiChanged = false;
  d.last = d.lp->solve(sample, u);

  return lpControlStats(d.last.status, d.last.iterations, d.last.solveMicros + d.last.loadMicros);
}

void HorizonController::recordTrace(HorizonTrace* trace) { impl_->trace = trace; }

const lp::HorizonLp* HorizonController::horizonLp() const { return impl_->lp.get(); }
const lp::HorizonSolution& HorizonController::lastSolution() const { return impl_->last; }

}  // namespace app
