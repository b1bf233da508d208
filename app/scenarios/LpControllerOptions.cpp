#include "app/scenarios/LpControllerOptions.h"

#include <stdexcept>

#include "app/control/LpController.h"

namespace app {

namespace {

class LpBuilder final : public ControllerBuilder {
 public:
  LpBuilder(LpControllerSettings s, int n, int r) : s_(std::move(s)), n_(n), r_(r) {}
  std::unique_ptr<Controller> build(dynamics::Plant&, const trajectories::Reference&) override {
    return std::make_unique<LpController>(s_, n_, r_);
  }
  void addParameters(Json* p) const override {
    Json& j = *p;
    j["weights"] = std::vector<double>(s_.weights.data(), s_.weights.data() + s_.weights.size());
    j["x_min"] = std::vector<double>(s_.xLower.data(), s_.xLower.data() + s_.xLower.size());
    j["x_max"] = std::vector<double>(s_.xUpper.data(), s_.xUpper.data() + s_.xUpper.size());
    j["formulation"] = lp::toString(s_.formulation);
    j["solver"] = s_.solver;
    j["reference_at"] = s_.referenceAtNextSample ? "k+1" : "k";
  }

 private:
  LpControllerSettings s_;
  int n_, r_;
};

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
    return {weights, xmin, xmax, formulation, solver, at};
  }

  std::unique_ptr<ControllerBuilder> configure(const OptionValues& v, const PlantShape& shape,
                                               double umax) const override {
    const int n = shape.numStates, r = shape.numInputs;
    LpControllerSettings s;
    s.weights = perStateOption(v, "weights", n, false, "one weight per state");
    s.xLower = perStateOption(v, "xmin", n, true, "one lower state bound per state, or one for all");
    s.xUpper = perStateOption(v, "xmax", n, true, "one upper state bound per state, or one for all");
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
    s.uLower = Eigen::VectorXd::Constant(r, -umax);
    s.uUpper = Eigen::VectorXd::Constant(r, umax);
    s.formulation = parseFormulation(v.text("formulation"), "--formulation");
    s.solver = v.text("solver");
    requireKnownSolver(s.solver, "--solver");
    const std::string& at = v.text("reference-at");
    if (at != "k" && at != "k+1")
      throw std::invalid_argument("--reference-at '" + at + "': expected k or k+1");
    s.referenceAtNextSample = at == "k+1";
    return std::make_unique<LpBuilder>(std::move(s), n, r);
  }
};

}  // namespace

const ControllerOptions& lpControllerOptions() {
  static const LpOptions options;
  return options;
}

}  // namespace app
