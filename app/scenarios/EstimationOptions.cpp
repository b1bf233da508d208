#include "app/scenarios/EstimationOptions.h"

#include <stdexcept>

#include "app/output/CsvColumns.h"

namespace app {

namespace {

// The filter's variances (--kalman-q, --kalman-qd, --kalman-r, and --noise-std squared) stay in
// [1e-100, 1e100]: products and quotients of two of them (the Riccati equation forms Q R⁻¹ and
// their squares) then stay far inside double's range (1e-308 .. 1e308), where 1e-300 or
// (1e150)² = 1e300 overflowed or underflowed before anything named an option.
constexpr double kMinVariance = 1e-100, kMaxVariance = 1e100;
// --noise-std: 0 (no noise) or a standard deviation whose square is such a variance.
constexpr double kMinNoiseStd = 1e-50, kMaxNoiseStd = 1e50;

// "full" | "positions"; throws naming --measure.
bool parseMeasure(const std::string& word) {
  if (word == "full") return false;
  if (word == "positions") return true;
  throw std::invalid_argument("--measure '" + word + "': expected full or positions");
}

// d1..dr (the plant's disturbance over the sample), y1..yp, xhat1..xhatn, dhat1..dhatr.
class EstimationColumns final : public SampleColumns {
 public:
  EstimationColumns(const EstimationSettings& s, const dynamics::Plant& plant, const KalmanFilter* estimator)
      : plant_(plant), estimator_(estimator), disturbance_(s.disturbance.kind() != dynamics::DisturbanceKind::kNone),
        p_(s.measures() ? s.numMeasured : 0), n_(plant.numStates()), r_(plant.numInputs()),
        dhat_(estimator != nullptr && s.estimateDisturbance) {
    plant_.currentDisturbance();  // sizes its storage before the loop
  }
  std::vector<std::string> names() const override {
    std::vector<std::string> c;
    if (disturbance_)
      for (int i = 1; i <= r_; ++i) c.push_back(csv::disturbance(i));
    for (int i = 1; i <= p_; ++i) c.push_back(csv::measurement(i));
    if (estimator_ != nullptr)
      for (int i = 1; i <= n_; ++i) c.push_back(csv::stateEstimate(i));
    if (dhat_)
      for (int i = 1; i <= r_; ++i) c.push_back(csv::disturbanceEstimate(i));
    return c;
  }
  void record(const SampleContext& s, double* values) override {
    if (disturbance_) {
      const Eigen::VectorXd& d = plant_.currentDisturbance();
      for (int i = 0; i < r_; ++i) *values++ = d[i];
    }
    for (int i = 0; i < p_; ++i) *values++ = (*s.y)[i];
    if (estimator_ != nullptr)
      for (int i = 0; i < n_; ++i) *values++ = estimator_->state()[i];
    if (dhat_)
      for (int i = 0; i < r_; ++i) *values++ = estimator_->disturbance()[i];
  }

 private:
  const dynamics::Plant& plant_;
  const KalmanFilter* estimator_;
  bool disturbance_;
  int p_, n_, r_;
  bool dhat_;
};

}  // namespace

std::vector<OptionSpec> estimationOptions() {
  OptionSpec disturbance{"disturbance", OptionKind::kText, "none", "input units",
                         "input disturbance on every input, applied by Simbody, unknown to the "
                         "controller: none, const:V, step:T:V (from T s on), sin:A:OMEGA (A sin(OMEGA t), "
                         "rad/s) or random:STD (Gaussian, constant per sample, seeded by --seed)"};
  disturbance.note = "each number one value for every input or a comma list, one per input";
  disturbance.valueName = "SPEC";
  OptionSpec measure{"measure", OptionKind::kText, "full", "",
                     "what the controller side measures: full (the state) or positions (x1 for the "
                     "mass and the chain, the joint angles for the arm)"};
  measure.valueName = "WHAT";
  OptionSpec noise{"noise-std", OptionKind::kNumber, "0", "state units",
                   "Gaussian measurement noise, standard deviation per measured channel"};
  noise.rule = NumberRule::kNonNegative;
  noise.minNumber = 0.0;
  noise.maxNumber = kMaxNoiseStd;
  noise.note = "0 (no noise) or in [1e-50, 1e50], so that its square, the default --kalman-r, is a "
               "variance in [1e-100, 1e100]";
  OptionSpec seed{"seed", OptionKind::kInteger, "1", "", "seed of the measurement noise and of random:STD"};
  seed.min = 0;
  seed.valueName = "N";
  OptionSpec estimator{"estimator", OptionKind::kText, "", "",
                       "state estimator: none (the controller uses the measurement) or kalman"};
  estimator.note = "default none when the full state is measured without noise and no disturbance "
                   "is estimated, else kalman";
  estimator.valueName = "E";
  OptionSpec estimateDisturbance{"estimate-disturbance", OptionKind::kFlag, "", "",
                                 "kalman: also estimate a constant input disturbance, which the "
                                 "controller compensates (offset-free tracking)"};
  OptionSpec q{"kalman-q", OptionKind::kNumber, "1e-10", "state units^2",
               "kalman: process noise variance per sample on every state"};
  q.rule = NumberRule::kPositive;
  q.minNumber = kMinVariance;
  q.maxNumber = kMaxVariance;
  OptionSpec qd{"kalman-qd", OptionKind::kNumber, "1e-3", "input units^2",
                "kalman: random-walk variance per sample of the disturbance estimate"};
  qd.rule = NumberRule::kPositive;
  qd.minNumber = kMinVariance;
  qd.maxNumber = kMaxVariance;
  OptionSpec r{"kalman-r", OptionKind::kNumber, "", "state units^2",
               "kalman: measurement noise variance of every measured channel"};
  r.rule = NumberRule::kPositive;
  r.minNumber = kMinVariance;
  r.maxNumber = kMaxVariance;
  r.note = "default --noise-std squared, 1e-12 when that is 0";
  return {disturbance, measure, noise, seed, estimator, estimateDisturbance, q, qd, r};
}

EstimationSettings estimationSettings(const OptionValues& v, const PlantShape& shape) {
  EstimationSettings s;
  s.seed = static_cast<std::uint64_t>(v.integer("seed"));
  s.disturbance = dynamics::parseInputDisturbance(v.text("disturbance"), shape.numInputs, s.seed, "--disturbance");
  s.positions = parseMeasure(v.text("measure"));
  s.numMeasured = s.positions ? shape.numPositions : shape.numStates;
  s.noiseStd = v.number("noise-std");
  if (s.noiseStd > 0.0 && s.noiseStd < kMinNoiseStd)
    throw std::invalid_argument("--noise-std must be 0 (no noise) or in [1e-50, 1e50] (state units), got " +
                                numberText(s.noiseStd) + " (its square, the default --kalman-r, must be a "
                                "variance in [1e-100, 1e100])");
  s.estimateDisturbance = v.flag("estimate-disturbance");
  if (v.has("estimator")) {
    const std::string& e = v.text("estimator");
    if (e != "none" && e != "kalman")
      throw std::invalid_argument("--estimator '" + e + "': expected none or kalman");
    s.kalman = e == "kalman";
    if (!s.kalman && s.positions)
      throw std::invalid_argument("--estimator none with --measure positions: the controllers need the "
                                  "full state; expected --estimator kalman (or --measure full)");
    if (!s.kalman && s.estimateDisturbance)
      throw std::invalid_argument("--estimate-disturbance needs --estimator kalman, got --estimator none");
  } else {
    s.kalman = s.positions || s.noiseStd > 0.0 || s.estimateDisturbance;
  }
  s.processNoise = v.number("kalman-q");
  s.disturbanceNoise = v.number("kalman-qd");
  s.measurementNoiseGiven = v.has("kalman-r");
  s.measurementNoise = v.has("kalman-r") ? v.number("kalman-r")
                       : s.noiseStd > 0.0 ? s.noiseStd * s.noiseStd
                                          : 1e-12;
  return s;
}

namespace {

// What to change when the filter's Riccati equation fails. A tiny Q/R is the measured cause on
// lpctl's plants: the mass (full or positions) and the arm settle with Q/R = 1e-58 and fail from
// 1e-63 (--kalman-q 1e-75 with the default R 1e-12): the filter then trusts its model so much
// that the doubling has not converged after 2^60 samples.
std::string riccatiHint(const EstimationSettings& s) {
  const double ratio = s.processNoise / s.measurementNoise;
  if (ratio < 1e-40)
    return "expected a larger --kalman-q / --kalman-r ratio (here " + numberText(ratio) +
           "; the mass and the arm settle from about 1e-58)";
  return "expected other --kalman-q / --kalman-r values or --measure full";
}

}  // namespace

std::unique_ptr<KalmanFilter> makeEstimator(const EstimationSettings& s, const PlantShape& shape,
                                            const dynamics::Plant& plant,
                                            const trajectories::Reference& reference, double dt) {
  if (!s.kalman) return nullptr;
  KalmanSettings k;
  k.numStates = shape.numStates;
  k.numInputs = shape.numInputs;
  k.numMeasured = s.numMeasured;
  k.estimateDisturbance = s.estimateDisturbance;
  k.processNoise = s.processNoise;
  k.disturbanceNoise = s.disturbanceNoise;
  k.measurementNoise = s.measurementNoise;
  // B = [0; H(q)⁻¹] (and for robots g) change with the state
  k.timeVarying = shape.factoredInputs || shape.stateDependentModel;
  k.dt = dt;
  Eigen::VectorXd x0;
  reference.evaluate(0.0, &x0);
  dynamics::LinearModel start;
  plant.modelAt(x0, &start);
  try {
    return std::make_unique<KalmanFilter>(k, start);
  } catch (const std::invalid_argument& e) {
    // The filter's own message names its matrices; the user set them through these options.
    const std::string r = s.measurementNoiseGiven ? "--kalman-r " + numberText(s.measurementNoise)
                          : s.noiseStd > 0.0      ? "--kalman-r " + numberText(s.measurementNoise) +
                                                   " (--noise-std " + numberText(s.noiseStd) + " squared)"
                                                  : "--kalman-r " + numberText(s.measurementNoise) + " (default)";
    throw std::invalid_argument("--kalman-q " + numberText(s.processNoise) + ", " + r +
                                (s.estimateDisturbance ? ", --kalman-qd " + numberText(s.disturbanceNoise) : "") +
                                ", --measure " + (s.positions ? "positions" : "full") + ": " + e.what() +
                                "; " + riccatiHint(s));
  }
}

std::unique_ptr<SampleColumns> estimationColumns(const EstimationSettings& s, const dynamics::Plant& plant,
                                                 const KalmanFilter* estimator) {
  if (s.disturbance.kind() == dynamics::DisturbanceKind::kNone && !s.measures()) return nullptr;
  return std::make_unique<EstimationColumns>(s, plant, estimator);
}

void addEstimationParameters(const EstimationSettings& s, const PlantShape& shape, Json* p) {
  Json& j = *p;
  j["disturbance"] = s.disturbance.toString();
  j["disturbance_unit"] = shape.inputUnits.front();
  j["measure"] = s.positions ? "positions" : "full";
  j["noise_std"] = s.noiseStd;
  j["seed"] = s.seed;
  j["estimator"] = s.kalman ? "kalman" : "none";
  if (!s.kalman) return;
  j["estimate_disturbance"] = s.estimateDisturbance;
  j["kalman_q"] = s.processNoise;
  if (s.estimateDisturbance) j["kalman_qd"] = s.disturbanceNoise;
  j["kalman_r"] = s.measurementNoise;
  j["kalman_gain"] = shape.factoredInputs || shape.stateDependentModel ? "time-varying" : "steady-state";
}

}  // namespace app
