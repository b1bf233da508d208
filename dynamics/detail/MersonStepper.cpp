#include "dynamics/detail/MersonStepper.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace dynamics::detail {

using namespace SimTK;

namespace {

// Simbody 3.7 AbstractIntegratorRep::adjustStepSize constants.
constexpr double kSafety = 0.9, kMinShrink = 0.1, kMaxGrow = 5.0;
constexpr double kHysteresisLow = 0.9, kHysteresisHigh = 1.2;
constexpr int kErrorOrder = 4;  // the error estimate behaves as h^4

void requireSupported(bool ok, const char* what) {
  if (!ok) throw std::logic_error(std::string("MersonStepper: unsupported System: ") + what);
}

// Simbody's relative scaling: min(w_i, 1/|v_i|), i.e. relative error above |v| = 1/w.
// Raw pointers: SimTK element access is an out-of-line call per element (half the chain's
// step cost at n = 1000 when written with v[i]).
void relativeScaling(const double* v, const double* w, int n, double* scale) {
  for (int i = 0; i < n; ++i) {
    const double vi = std::abs(v[i]), wi = w[i];
    scale[i] = vi * wi > 1 ? 1 / vi : wi;
  }
}

// The stage combinations, y = y0 + c·(linear combination of stage derivatives), each in the
// operation order of Simbody's Vector expressions. __restrict: the outputs (often the State's
// own y) never alias the inputs, which lets the compiler vectorize (elementwise, so the results
// are unchanged).
using CP = const double* __restrict;
using P = double* __restrict;
void stage1(CP y0, double c, CP f0, P y, int n) {  // y0 + c f0
  for (int i = 0; i < n; ++i) y[i] = y0[i] + c * f0[i];
}
void stage2(CP y0, double c, CP f0, CP f1, P y, int n) {  // y0 + c (f0 + f1)
  for (int i = 0; i < n; ++i) y[i] = y0[i] + c * (f0[i] + f1[i]);
}
void stage3(CP y0, double c, CP f0, CP f2, P y, int n) {  // y0 + c (f0 + 3 f2)
  for (int i = 0; i < n; ++i) y[i] = y0[i] + c * (f0[i] + 3 * f2[i]);
}
void stage4(CP y0, double c, CP f0, CP f2, CP f3, P y, int n) {  // y0 + c (f0 − 3 f2 + 4 f3)
  for (int i = 0; i < n; ++i) y[i] = y0[i] + c * (f0[i] - 3 * f2[i] + 4 * f3[i]);
}
void solution(CP y0, double c, CP f0, CP f3, CP f4, P y, int n) {  // y0 + c (f0 + 4 f3 + f4)
  for (int i = 0; i < n; ++i) y[i] = y0[i] + c * (f0[i] + 4 * f3[i] + f4[i]);
}
void errorEstimate(CP y1, CP ys, P e, int n) {  // |y1 − ys| / 5
  for (int i = 0; i < n; ++i) e[i] = std::abs(y1[i] - ys[i]) / 5;
}

void copyTo(const Vector& v, std::vector<double>* out) {
  out->resize(v.size());
  for (int i = 0; i < v.size(); ++i) (*out)[i] = v[i];
}

}  // namespace

MersonStepper::MersonStepper(const System& system, double accuracy, bool useInfinityNorm,
                             long maxAttemptsPerSample)
    : system_(system),
      accuracy_(accuracy),
      useInfinityNorm_(useInfinityNorm),
      maxAttempts_(maxAttemptsPerSample) {
  if (!(std::isfinite(accuracy) && accuracy > 0)) {
    std::ostringstream msg;
    msg << "MersonStepper accuracy must be finite and > 0, got " << accuracy;
    throw std::invalid_argument(msg.str());
  }
  if (maxAttemptsPerSample < 1) {
    std::ostringstream msg;
    msg << "MersonStepper attempts per sample must be >= 1, got " << maxAttemptsPerSample;
    throw std::invalid_argument(msg.str());
  }
}

void MersonStepper::initialize(const State& s) {
  state_ = s;
  system_.realize(state_, Stage::Acceleration);
  nq_ = state_.getNQ();
  nu_ = state_.getNU();
  nz_ = state_.getNZ();
  ny_ = state_.getNY();
  requireSupported(state_.getNQErr() == 0 && state_.getNUErr() == 0 && state_.getNUDotErr() == 0,
                   "it has constraint equations (would need projection)");
  requireSupported(state_.getNEventTriggers() == 0, "it has event triggers");
  requireSupported(nq_ == nu_, "nq != nu (qdot = N(q) u with N != I)");
  requireSupported(state_.getY().hasContiguousData() && state_.getYDot().hasContiguousData(),
                   "y or ydot is not contiguous");
  {
    // prescribeQ() reports whether any q is prescribed; run it on a scratch copy.
    State probe = state_;
    system_.realize(probe, Stage::Time);
    requireSupported(!system_.prescribeQ(probe), "it has prescribed motion");
    // N(q) = I at the initial state (for Pin, Slider and z-only systems it holds everywhere).
    Vector e(nu_, Real(0)), qdot(nq_);
    for (int i = 0; i < nu_; ++i) {
      e[i] = 1;
      system_.multiplyByN(state_, e, qdot);
      for (int j = 0; j < nq_; ++j) requireSupported(qdot[j] == e[j], "N(q) is not the identity");
      e[i] = 0;
    }
  }
  for (auto* v : {&y0_, &f0_, &fa_, &fb_, &ysave_, &werr_, &ystart_}) v->assign(ny_, 0.0);
  scale_.assign(nu_ + nz_, 0.0);
  // The unit weights are Instance-stage data: fixed while the stepper runs.
  copyTo(state_.getUWeights(), &uWeights_);
  copyTo(state_.getZWeights(), &zWeights_);
  h_ = system_.getDefaultTimeScale() / 10;  // Simbody's initial step
  t0_ = state_.getTime();
  stats_ = {};
  beginSample();
}

void MersonStepper::beginSample() {
  const Real* y = state_.getY().getContiguousScalarData();
  std::copy(y, y + ny_, ystart_.data());
  tStart_ = state_.getTime();
  attemptsAtSampleStart_ = stats_.stepsAttempted;
}

void MersonStepper::restoreSampleStart() {
  state_.setTime(tStart_);
  std::copy(ystart_.begin(), ystart_.end(), state_.updY().updContiguousScalarData());
  system_.realize(state_, Stage::Velocity);
  h_ = system_.getDefaultTimeScale() / 10;
}

void MersonStepper::fail(const std::string& what) {
  restoreSampleStart();
  throw std::runtime_error(what);
}

const Real* MersonStepper::derivatives() {
  if (state_.getSystemStage() >= Stage::Acceleration)
    return state_.getYDot().getContiguousScalarData();
  ++stats_.realizations;
  if (source_) return source_->calcYDot(state_);
  system_.realize(state_, Stage::Acceleration);
  return state_.getYDot().getContiguousScalarData();
}

double MersonStepper::groupNorm(const double* weights, const double* err, int n) const {
  if (n == 0) return 0.0;
  double acc = 0.0;
  if (useInfinityNorm_) {
    for (int i = 0; i < n; ++i) {
      const double v = std::abs(weights[i] * err[i]);
      if (std::isnan(v)) return v;  // std::max would drop it and accept a NaN state
      acc = std::max(acc, v);
    }
    return acc;
  }
  for (int i = 0; i < n; ++i) acc += (weights[i] * err[i]) * (weights[i] * err[i]);
  return std::sqrt(acc / n);
}

double MersonStepper::attempt(double t1) {
  ++stats_.stepsAttempted;
  const int ny = ny_;
  const double t0 = t0_, h = t1 - t0;
  const double* y0 = y0_.data();
  const double* f0 = f0_.data();
  double* fa = fa_.data();
  double* fb = fb_.data();
  double* ys = ysave_.data();
  // setY(t) sets the state's time and returns its y for writing in place.
  // setTime() always invalidates Stage::Time; stages 1 and 2 (and the final y1 after f4)
  // share their time, so their Time-stage results stay valid. A source whose derivatives do
  // not depend on time keeps the inner stages at whatever time the state has (measured on the
  // arm: 2 of its 3 matter Time realizations per step, 226.8 k -> 220.5 k instructions per
  // sample; the results are bitwise the same).
  const bool timed = !source_ || source_->dependsOnTime(state_);
  auto setY = [&](double t) {
    if (state_.getTime() != t) state_.setTime(t);
    return state_.updY().updContiguousScalarData();
  };
  auto setInnerY = [&](double t) {
    if (timed) return setY(t);
    return state_.updY().updContiguousScalarData();
  };
  auto copyF = [&](double* dst) {
    const Real* f = derivatives();
    std::copy(f, f + ny, dst);
  };

  double* y = setInnerY(t0 + h / 3);
  stage1(y0, h / 3, f0, y, ny);
  copyF(fa);  // f1

  y = setInnerY(t0 + h / 3);
  stage2(y0, h / 6, f0, fa, y, ny);
  copyF(fa);  // f2

  y = setInnerY(t0 + h / 2);
  stage3(y0, h / 8, f0, fa, y, ny);
  copyF(fb);  // f3

  stage4(y0, h / 2, f0, fa, fb, ys, ny);
  y = setY(t1);
  std::copy(ys, ys + ny, y);
  copyF(fa);  // f4

  // Propagated 4th-order solution; only kinematics are realized, the next step's derivatives
  // will see the next sample's input.
  y = setY(t1);
  solution(y0, h / 6, f0, fb, fa, y, ny);
  if (source_) {
    source_->realizeVelocity(state_);
  } else {
    system_.realize(state_, Stage::Velocity);
  }

  // Weighted error estimate |y1 − ys| / 5: q by the u weights (qdot = u), u and z by the
  // relative scaling frozen at the start of the step.
  double* e = werr_.data();
  errorEstimate(y, ys, e, ny);
  const double qNorm = groupNorm(uWeights_.data(), e, nq_);
  const double uNorm = groupNorm(scale_.data(), e + nq_, nu_);
  const double zNorm = groupNorm(scale_.data() + nu_, e + nq_ + nu_, nz_);
  if (std::isnan(qNorm) || std::isnan(uNorm) || std::isnan(zNorm)) return NaN;  // reject
  return std::max(qNorm, std::max(uNorm, zNorm));
}

bool MersonStepper::adjustStepSize(double err, bool hWasArtificiallyLimited) {
  double hNew;
  if (!std::isfinite(err)) {
    hNew = kMinShrink * h_;
  } else if (err == 0) {
    hNew = kMaxGrow * h_;
  } else {
    hNew = kSafety * h_ * std::pow(accuracy_ / err, 1.0 / kErrorOrder);
  }
  if (hNew > h_ && (hWasArtificiallyLimited || hNew < kHysteresisHigh * h_)) hNew = h_;
  if (hNew < h_) hNew = err <= accuracy_ ? h_ : std::min(hNew, kHysteresisLow * h_);
  hNew = std::min(hNew, kMaxGrow * h_);
  hNew = std::max(hNew, kMinShrink * h_);
  const bool accepted = hNew >= h_;
  h_ = hNew;
  return accepted;
}

void MersonStepper::stepTo(double tNext) {
  if (!(tNext > state_.getTime())) {
    std::ostringstream msg;
    msg << "MersonStepper target time " << tNext << " s must lie after the current time "
        << state_.getTime() << " s";
    throw std::invalid_argument(msg.str());
  }
  while (state_.getTime() < tNext) {
    // Start of an internal step: save (t0, y0, f0) and the error scaling for restarts.
    t0_ = state_.getTime();
    const Real* f = derivatives();
    std::copy(f, f + ny_, f0_.data());
    const Real* y = state_.getY().getContiguousScalarData();
    std::copy(y, y + ny_, y0_.data());
    relativeScaling(y + nq_, uWeights_.data(), nu_, scale_.data());  // y = [q u z]
    relativeScaling(y + nq_ + nu_, zWeights_.data(), nz_, scale_.data() + nu_);

    bool accepted = false;
    double t1 = tNext;
    while (!accepted) {
      // As in Simbody: stop at tNext when the step would reach 95% of it anyway.
      bool limited = false;
      if (tNext < t0_ + 0.95 * h_) {
        limited = true;
        t1 = tNext;
      } else if (tNext > t0_ + 1.001 * h_) {
        t1 = t0_ + h_;
      } else {
        t1 = tNext;
      }
      if (!(t1 > t0_)) {
        std::ostringstream msg;
        msg << "integrator step size underflow at t = " << t0_ << " s (h = " << h_
            << " s); the derivatives are probably not finite";
        fail(msg.str());
      }
      if (stats_.stepsAttempted - attemptsAtSampleStart_ >= maxAttempts_) {
        std::ostringstream msg;
        msg << "integrator work limit exceeded: " << maxAttempts_
            << " attempted steps in this sample reached only t = " << t0_ << " s (step size "
            << h_ << " s; limit: IntegratorSettings::maxStepAttemptsPerSample)";
        fail(msg.str());
      }
      accepted = adjustStepSize(attempt(t1), limited);
    }
    ++stats_.stepsTaken;
  }
}

}  // namespace dynamics::detail
