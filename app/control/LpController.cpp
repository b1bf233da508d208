#include "app/control/LpController.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "app/control/SampleIterationLimit.h"

namespace app {

namespace {

void requireSize(const Eigen::VectorXd& v, int size, const char* what) {
  if (v.size() != size) {
    std::ostringstream os;
    os << "LpController: " << what << " must have " << size << " entries, got " << v.size();
    throw std::invalid_argument(os.str());
  }
}

}  // namespace

struct LpController::Impl {
  LpControllerSettings settings;
  int n = 0, r = 0;
  std::unique_ptr<lp::Solver> pendingSolver;  // made at construction (checks the name early)
  std::unique_ptr<lp::TrackingLp> lp;
  Eigen::MatrixXd lastB;              // B the LP's Δ was built from (n × r)
  double lastDt = 0.0;                // s, dt of that Δ
  std::vector<char> patternRow;       // rows of B that are in Δ's pattern
  std::vector<double> deltaValues;    // Δ values in the pattern's storage order
  Eigen::VectorXd p, target;
  lp::TrackingSolution last;
  int rebuilds = 0;
  const volatile std::sig_atomic_t* interrupt = nullptr;  // interruptSolvesWith

  void buildLp(const Eigen::MatrixXd& B, double dt);
  bool bOutsidePattern(const Eigen::MatrixXd& B) const;
};

void LpController::Impl::buildLp(const Eigen::MatrixXd& B, double dt) {
  patternRow.assign(n, 0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < r; ++j)
      if (B(i, j) != 0.0) patternRow[i] = 1;
  // Whole rows: the arm's H⁻¹ may have an exactly zero entry at one state and not at the next.
  std::vector<Eigen::Triplet<double>> entries;
  for (int j = 0; j < r; ++j)
    for (int i = 0; i < n; ++i)
      if (patternRow[i]) entries.emplace_back(i, j, B(i, j) * dt);
  lp::TrackingLpSpec spec;
  spec.formulation = settings.formulation;
  spec.delta.resize(n, r);
  spec.delta.setFromTriplets(entries.begin(), entries.end());
  spec.delta.makeCompressed();
  spec.weights = settings.weights;
  spec.uLower = settings.uLower;
  spec.uUpper = settings.uUpper;
  spec.xLower = settings.xLower;
  spec.xUpper = settings.xUpper;
  spec.reportObjective = false;  // the loop reads u only (TrackingLpSpec::reportObjective)
  std::unique_ptr<lp::Solver> solver =
      pendingSolver ? std::move(pendingSolver) : lp::makeSolver(settings.solver);
  lp = std::make_unique<lp::TrackingLp>(spec, std::move(solver));
  lp->setWarmStart(settings.warmStart);
  lp->setIterationLimit(sampleIterationLimit(lp->numRows(), lp->numCols()));
  lp->setTimeLimit(settings.lpTimeLimitSeconds);
  lp->setInterrupt(interrupt);
  deltaValues.assign(spec.delta.nonZeros(), 0.0);
  lastB = B;
  lastDt = dt;
}

bool LpController::Impl::bOutsidePattern(const Eigen::MatrixXd& B) const {
  for (int i = 0; i < n; ++i)
    if (!patternRow[i])
      for (int j = 0; j < r; ++j)
        if (B(i, j) != 0.0) return true;
  return false;
}

LpController::LpController(const LpControllerSettings& settings, int numStates, int numInputs)
    : impl_(std::make_unique<Impl>()) {
  if (numStates < 1 || numInputs < 1) {
    std::ostringstream os;
    os << "LpController: numStates and numInputs must be >= 1, got " << numStates << " and "
       << numInputs;
    throw std::invalid_argument(os.str());
  }
  impl_->settings = settings;
  impl_->n = numStates;
  impl_->r = numInputs;
  impl_->pendingSolver = lp::makeSolver(settings.solver);  // throws on an unknown name
  impl_->p = Eigen::VectorXd::Zero(numStates);
  impl_->target = Eigen::VectorXd::Zero(numStates);
}

LpController::~LpController() = default;

void LpController::interruptSolvesWith(const volatile std::sig_atomic_t* flag) {
  impl_->interrupt = flag;
  if (impl_->lp) impl_->lp->setInterrupt(flag);
}

ControlStats LpController::control(const ControlInput& in, Eigen::VectorXd* u) {
  Impl& d = *impl_;
  if (!in.x || !in.model || !u)
    throw std::invalid_argument("LpController::control: x, model and u must be given");
  const Eigen::VectorXd* xt = d.settings.referenceAtNextSample ? in.xdNext : in.xd;
  if (!xt)
    throw std::invalid_argument(d.settings.referenceAtNextSample
                                    ? "LpController::control: xdNext (x_d(k+1)) must be given"
                                    : "LpController::control: xd (x_d(k)) must be given");
  if (!(std::isfinite(in.dt) && in.dt > 0.0)) {
    std::ostringstream os;
    os << "LpController::control: dt must be finite and > 0, got " << in.dt;
    throw std::invalid_argument(os.str());
  }
  const dynamics::LinearModel& m = *in.model;
  requireSize(*in.x, d.n, "x");
  if (m.A.rows() != d.n || m.A.cols() != d.n || m.B.rows() != d.n || m.B.cols() != d.r ||
      (m.g.size() != 0 && m.g.size() != d.n)) {
    std::ostringstream os;
    os << "LpController::control: model must have A " << d.n << "x" << d.n << ", B " << d.n
       << "x" << d.r << ", g " << d.n << "; got A " << m.A.rows() << "x" << m.A.cols() << ", B "
       << m.B.rows() << "x" << m.B.cols() << ", g " << m.g.size();
    throw std::invalid_argument(os.str());
  }

  // Free response p = Φ x + g dt = x + dt (A x + g), with the sparse A (O(nnz(A) + n)).
  d.p.noalias() = m.A * (*in.x);
  if (m.g.size() == d.n) d.p += m.g;
  d.p = *in.x + in.dt * d.p;
  d.target = *xt;

  if (!d.lp) {
    d.buildLp(m.B, in.dt);
  } else if (d.bOutsidePattern(m.B)) {
    ++d.rebuilds;
    d.buildLp(m.B, in.dt);
  } else if (d.lastB != m.B || d.lastDt != in.dt) {
    int k = 0;
    for (int j = 0; j < d.r; ++j)
      for (int i = 0; i < d.n; ++i)
        if (d.patternRow[i]) d.deltaValues[k++] = m.B(i, j) * in.dt;
    d.lp->setDeltaValues(d.deltaValues.data());
    d.lastB = m.B;
    d.lastDt = in.dt;
  }
  d.last = d.lp->solve(d.p, d.target, u);

  return lpControlStats(d.last.status, d.last.iterations, d.last.solveMicros + d.last.loadMicros);
}

const lp::TrackingLp* LpController::trackingLp() const { return impl_->lp.get(); }
const lp::TrackingSolution& LpController::lastSolution() const { return impl_->last; }
const Eigen::VectorXd& LpController::lastFreeResponse() const { return impl_->p; }
const Eigen::VectorXd& LpController::lastTarget() const { return impl_->target; }
int LpController::structureRebuilds() const { return impl_->rebuilds; }

}  // namespace app
