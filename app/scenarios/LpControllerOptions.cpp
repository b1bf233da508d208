#include "app/scenarios/LpControllerOptions.h"

#include <algorithm>
#include <stdexcept>

#include "app/control/HorizonController.h"
#include "app/control/LpController.h"
#include "app/control/SoftFallbackController.h"

namespace app {

namespace {

// The options that only the horizon LP has: given explicitly (or a scenario with state
// constraints), they make --horizon 1 run lp::HorizonLp instead of the report's one-step LP.
const char* const kHorizonOnlyOptions[] = {"terminal-weight", "input-weight", "rate-weight",
                                           "prediction-dt", "discretization", "soft-state-bounds"};

class LpBuilder final : public ControllerBuilder {
 public:
  LpBuilder(HorizonControllerSettings s, bool horizonRequested, int n, int r, LpFailurePolicy onFailure)
      : s_(std::move(s)), horizonRequested_(horizonRequested), n_(n), r_(r), onFailure_(onFailure) {}
  std::unique_ptr<Controller> build(dynamics::Plant&, const trajectories::Reference& reference,
                                    StateConstraints* constraints) override {
    usesHorizon_ = horizonRequested_ || constraints != nullptr;
    if (constraints) constraintText_ = constraints->describe();
    std::unique_ptr<Controller> hard;
    if (usesHorizon_)
      hard = std::make_unique<HorizonController>(s_, n_, r_, reference, constraints);
    else
      hard = std::make_unique<LpController>(s_.base, n_, r_);
    if (onFailure_ != LpFailurePolicy::kSoft) return hard;
    return std::make_unique<SoftFallbackController>(
        std::move(hard), std::make_unique<HorizonController>(softFallbackSettings(), n_, r_, reference, constraints));
  }
  void addParameters(Json* p) const override {
    Json& j = *p;
    const LpControllerSettings& b = s_.base;
    j["weights"] = std::vector<double>(b.weights.data(), b.weights.data() + b.weights.size());
    j["x_min"] = std::vector<double>(b.xLower.data(), b.xLower.data() + b.xLower.size());
    j["x_max"] = std::vector<double>(b.xUpper.data(), b.xUpper.data() + b.xUpper.size());
    j["formulation"] = lp::toString(b.formulation);
    j["solver"] = b.solver;
    j["reference_at"] = b.referenceAtNextSample ? "k+1" : "k";
    j["on_infeasible"] = toString(onFailure_);
    j["lp_time_limit_s"] = b.lpTimeLimitSeconds;
    if (onFailure_ == LpFailurePolicy::kSoft) j["soft_fallback_weight"] = softFallbackSettings().softStateBoundWeight;
    if (!usesHorizon_) return;  // the report's one-step LP: its parameters as before
    j["horizon"] = s_.horizon;
    j["prediction_dt_s"] = s_.predictionDt;
    j["discretization"] = lp::toString(s_.discretization);
    j["terminal_weights"] = std::vector<double>(s_.terminalWeights.data(),
                                                s_.terminalWeights.data() + s_.terminalWeights.size());
    j["input_weight"] = s_.inputWeight;
    j["rate_weight"] = s_.rateWeight;
    j["soft_state_bound_weight"] = s_.softStateBoundWeight;
    j["state_bounds"] = s_.softStateBoundWeight > 0.0 ? "soft" : "hard";
    j["factored_inputs"] = s_.factoredInputs && s_.inputWeight == 0.0 && s_.rateWeight == 0.0;
    j["state_constraints"] = constraintText_.empty() ? Json(nullptr) : Json(constraintText_);
  }
  LpFailurePolicy lpFailurePolicy() const override { return onFailure_; }

 private:
  // The soft-bounded twin of the controller: the same LP at H = 1 (the report's one-step LP) or
  // at the horizon, with every state bound and constraint L1-penalised
  // (app/control/SoftFallbackController.h; a weight already given by --soft-state-bounds is kept).
  HorizonControllerSettings softFallbackSettings() const {
    HorizonControllerSettings soft = s_;
    if (soft.softStateBoundWeight > 0.0) return soft;
    double largest = 1.0;
    for (int i = 0; i < soft.base.weights.size(); ++i) largest = std::max(largest, soft.base.weights[i]);
    for (int i = 0; i < soft.terminalWeights.size(); ++i) largest = std::max(largest, soft.terminalWeights[i]);
    soft.softStateBoundWeight = kSoftFallbackWeightFactor * largest;
    return soft;
  }

  HorizonControllerSettings s_;
  bool horizonRequested_;
  int n_, r_;
  bool usesHorizon_ = false;
  std::string constraintText_;
  LpFailurePolicy onFailure_;
};

// The largest weight a user may give (lp::kMaxObjectiveWeight / 1000, so that --on-infeasible
// soft's 1000-times weight stays within the LPs' limit).
constexpr double kMaxUserWeight = lp::kMaxObjectiveWeight / kSoftFallbackWeightFactor;
constexpr double kMaxLpTimeLimitSeconds = 1e6;  // 11.6 days: more is no bound

// A weight above `limit` (named `option`, entry i + 1 of a list or the value of a number).
void requireUserWeight(double w, const std::string& option, double limit) {
  if (w > limit)
    throw std::invalid_argument(option + " is " + numberText(w) + " (expected at most " + numberText(limit) +
                                ": larger objective weights are beyond what the LP solvers resolve; "
                                "scale all weights down together)");
}

void requireUserWeights(const Eigen::VectorXd& w, const char* option, double limit) {
  for (Eigen::Index i = 0; i < w.size(); ++i)
    requireUserWeight(w[i], std::string("--") + option + ": entry " + std::to_string(i + 1), limit);
}

LpFailurePolicy parseLpFailurePolicy(const std::string& text) {
  if (text == "hold") return LpFailurePolicy::kHold;
  if (text == "stop") return LpFailurePolicy::kStop;
  if (text == "soft") return LpFailurePolicy::kSoft;
  throw std::invalid_argument("--on-infeasible '" + text + "': expected hold, stop or soft");
}

class LpOptions final : public ControllerOptions {
 public:
  LpOptions() : ControllerOptions("lp", true, "LP controller options") {}

  std::vector<OptionSpec> options() const override {
    const OptionSpec weights = perStateListSpec("weights", "1", "LP weights w_i, comma list of one per state");
    OptionSpec xmin{"xmin", OptionKind::kNumberList, "-inf", "",
                    "lower state bounds on the prediction x(k+1): comma list of one per state, "
                    "or one value for all; inf and -inf allowed"};
    xmin.valueName = "LIST";
    OptionSpec xmax = xmin;
    xmax.name = "xmax";
    xmax.defaultText = "inf";
    xmax.help = "upper state bounds, as --xmin";
    OptionSpec formulation{"formulation", OptionKind::kText, "compact", "",
                           "LP form: standard (the report's) or compact (bounded)"};
    OptionSpec solver{"solver", OptionKind::kText, "simplex", "",
                      "LP solver: simplex (in-house), glpk or clp"};
    OptionSpec at{"reference-at", OptionKind::kText, "k", "",
                  "compare the prediction x(k+1) with x_d(k) (k, as the report) or x_d(k+1) (k+1)"};
    OptionSpec onInfeasible{"on-infeasible", OptionKind::kText, "hold", "",
                            "a sample whose LP is not optimal: hold the previous input and go on "
                            "(hold), or end the run there (stop), both exit 3; or apply the input "
                            "of the same LP with its state bounds L1-penalised (soft; a sample "
                            "where that fails too is held)"};
    onInfeasible.valueName = "POLICY";
    OptionSpec horizon{"horizon", OptionKind::kInteger, "1", "",
                       "prediction horizon H (samples of --prediction-dt); 1 = the report's one-step "
                       "LP unless a horizon option below is given or the scenario has state "
                       "constraints"};
    horizon.min = 1;
    horizon.max = lp::kMaxHorizon;
    horizon.valueName = "H";
    const OptionSpec terminal = perStateListSpec(
        "terminal-weight", "0", "horizon: extra weights on the last predicted state, one per state");
    OptionSpec inputWeight{"input-weight", OptionKind::kNumber, "0", "",
                           "horizon: L1 weight R on |u(k+j)| (per input unit)"};
    inputWeight.rule = NumberRule::kNonNegative;
    OptionSpec rateWeight{"rate-weight", OptionKind::kNumber, "0", "",
                          "horizon: L1 weight S on |u(k+j) - u(k+j-1)| (per input unit)"};
    rateWeight.rule = NumberRule::kNonNegative;
    OptionSpec predictionDt{"prediction-dt", OptionKind::kNumber, "", "s",
                            "horizon: prediction step (coarser than --dt gives a longer look-ahead "
                            "for the same H)"};
    predictionDt.rule = NumberRule::kPositive;
    predictionDt.note = "default --dt";
    OptionSpec discretization{"discretization", OptionKind::kText, "euler", "",
                              "horizon: prediction model, euler (the report's I + A dt) or zoh "
                              "(exact zero-order hold)"};
    OptionSpec soft{"soft-state-bounds", OptionKind::kNumber, "0", "",
                    "horizon: 0 = hard state bounds and constraints; W > 0 = L1-penalised with "
                    "weight W (an LP that would be infeasible returns the least-violating input)"};
    soft.rule = NumberRule::kNonNegative;
    soft.valueName = "W";
    OptionSpec timeLimit{"lp-time-limit", OptionKind::kNumber, numberText(kDefaultLpTimeLimitSeconds), "s",
                         "wall-clock bound on one sample's LP solve: a sample that reaches it ends "
                         "the run (exit 4)"};
    timeLimit.rule = NumberRule::kPositive;
    timeLimit.maxNumber = kMaxLpTimeLimitSeconds;
    return {weights, xmin, xmax, formulation, solver, at, horizon, terminal, inputWeight,
            rateWeight, predictionDt, discretization, soft, onInfeasible, timeLimit};
  }

  std::unique_ptr<ControllerBuilder> configure(const OptionValues& v, const PlantShape& shape,
                                               const std::vector<double>& inputBounds) const override {
    const int n = shape.numStates, r = shape.numInputs;
    LpControllerSettings s;
    s.weights = !v.given("weights") && !shape.defaultWeights.empty()
                    ? Eigen::Map<const Eigen::VectorXd>(shape.defaultWeights.data(), n).eval()
                    : perStateOption(v, "weights", n, false, "one weight per state");
    // The model's state bounds (a URDF's joint limits) stand where --xmin / --xmax are not given.
    s.xLower = !v.given("xmin") && !shape.stateLower.empty()
                   ? Eigen::Map<const Eigen::VectorXd>(shape.stateLower.data(), n).eval()
                   : perStateOption(v, "xmin", n, true, "one lower state bound per state, or one for all");
    s.xUpper = !v.given("xmax") && !shape.stateUpper.empty()
                   ? Eigen::Map<const Eigen::VectorXd>(shape.stateUpper.data(), n).eval()
                   : perStateOption(v, "xmax", n, true, "one upper state bound per state, or one for all");
    for (int i = 0; i < n; ++i) {
      const std::string x = "x" + std::to_string(i + 1);
      if (s.xLower[i] > s.xUpper[i])
        throw std::invalid_argument("state bound for " + x + ": --xmin " + numberText(s.xLower[i]) +
                                    " is above --xmax " + numberText(s.xUpper[i]) +
                                    " (expected lower <= upper)");
      if (s.xLower[i] == lp::kInf || s.xUpper[i] == -lp::kInf)
        throw std::invalid_argument("state bound for " + x +
                                    ": expected --xmin < +inf and --xmax > -inf");
    }
    if (static_cast<int>(inputBounds.size()) != r) throw std::logic_error("LP controller: one input bound per input expected");
    s.uUpper = Eigen::Map<const Eigen::VectorXd>(inputBounds.data(), r);
    s.uLower = -s.uUpper;
    s.formulation = parseFormulation(v.text("formulation"), "--formulation");
    s.solver = v.text("solver");
    requireKnownSolver(s.solver, "--solver");
    const std::string& at = v.text("reference-at");
    if (at != "k" && at != "k+1")
      throw std::invalid_argument("--reference-at '" + at + "': expected k or k+1");
    s.referenceAtNextSample = at == "k+1";
    s.lpTimeLimitSeconds = v.number("lp-time-limit");
    HorizonControllerSettings h;
    h.base = std::move(s);
    h.horizon = static_cast<int>(v.integer("horizon"));
    h.terminalWeights = perStateOption(v, "terminal-weight", n, false, "one terminal weight per state");
    h.inputWeight = v.number("input-weight");
    h.rateWeight = v.number("rate-weight");
    h.predictionDt = v.has("prediction-dt") ? v.number("prediction-dt") : v.number("dt");
    try {
      h.discretization = lp::parseDiscretization(v.text("discretization"));
    } catch (const std::invalid_argument&) {
      throw std::invalid_argument("--discretization '" + v.text("discretization") +
                                  "': expected euler or zoh");
    }
    h.softStateBoundWeight = v.number("soft-state-bounds");
    requireUserWeights(h.base.weights, "weights", kMaxUserWeight);
    requireUserWeights(h.terminalWeights, "terminal-weight", kMaxUserWeight);
    requireUserWeight(h.inputWeight, "--input-weight", kMaxUserWeight);
    requireUserWeight(h.rateWeight, "--rate-weight", kMaxUserWeight);
    requireUserWeight(h.softStateBoundWeight, "--soft-state-bounds", lp::kMaxObjectiveWeight);
    h.factoredInputs = shape.factoredInputs;
    h.structuralPhiPattern = shape.stateDependentModel;
    bool horizonRequested = h.horizon > 1;
    for (const char* name : kHorizonOnlyOptions) horizonRequested = horizonRequested || v.given(name);
    if (h.horizon == 1) {
      // At H = 1 the one-step LP's values unless given: a scenario's defaults for these options
      // belong to its default horizon (arm-wall --horizon 1 predicts as the report: Euler at dt).
      if (!v.given("terminal-weight")) h.terminalWeights.setZero();
      if (!v.given("input-weight")) h.inputWeight = 0.0;
      if (!v.given("rate-weight")) h.rateWeight = 0.0;
      if (!v.given("prediction-dt")) h.predictionDt = v.number("dt");
      if (!v.given("discretization")) h.discretization = lp::Discretization::kEuler;
      if (!v.given("soft-state-bounds")) h.softStateBoundWeight = 0.0;
    }
    const LpFailurePolicy onFailure = parseLpFailurePolicy(v.text("on-infeasible"));
    return std::make_unique<LpBuilder>(std::move(h), horizonRequested, n, r, onFailure);
  }
};

}  // namespace

void setHorizonDefaults(ScenarioDescriptor* d, const char* horizon, const char* predictionDt) {
  d->defaults["horizon"] = horizon;
  d->defaults["prediction-dt"] = predictionDt;
  d->defaults["discretization"] = "zoh";
  d->defaults["reference-at"] = "k+1";
}

const ControllerOptions& lpControllerOptions() {
  static const LpOptions options;
  return options;
}

}  // namespace app
