#include "app/scenarios/LqrControllerOptions.h"

#include <stdexcept>

#include "app/control/Lqr.h"
#include "app/control/LqrController.h"

namespace app {

namespace {

class LqrBuilder final : public ControllerBuilder {
 public:
  LqrBuilder(Eigen::VectorXd q, double r, bool clip, int numInputs, Eigen::VectorXd umax)
      : q_(std::move(q)), r_(r), clip_(clip), numInputs_(numInputs), umax_(std::move(umax)) {}

  std::unique_ptr<Controller> build(dynamics::Plant& plant, const trajectories::Reference& reference,
                                    StateConstraints* constraints) override {
    if (constraints)
      throw std::invalid_argument("the LQR controller cannot impose " + constraints->describe());
    // The gain comes from the plant's own continuous model at x_d(0) (exact for the mass).
    Eigen::VectorXd x0;
    reference.evaluate(0.0, &x0);
    plant.reset(x0, 0.0);
    dynamics::LinearModel m;
    plant.model(&m);
    const Eigen::MatrixXd A = Eigen::MatrixXd(m.A);
    const Eigen::MatrixXd Q = q_.asDiagonal();
    const Eigen::MatrixXd R = r_ * Eigen::MatrixXd::Identity(numInputs_, numInputs_);
    gain_ = solveContinuousLqr(A, m.B, Q, R);
    return std::make_unique<LqrController>(gain_, -umax_, umax_, clip_);
  }

  void addParameters(Json* p) const override {
    Json& j = *p;
    j["lqr_q_diagonal"] = std::vector<double>(q_.data(), q_.data() + q_.size());
    j["lqr_r"] = r_;
    j["clip"] = clip_;
    j["lqr_gain"] = Json::array();
    for (Eigen::Index i = 0; i < gain_.rows(); ++i) {
      const Eigen::VectorXd row = gain_.row(i).transpose();
      j["lqr_gain"].push_back(std::vector<double>(row.data(), row.data() + row.size()));
    }
  }

 private:
  Eigen::VectorXd q_;
  double r_;
  bool clip_;
  int numInputs_;
  Eigen::VectorXd umax_;  // per input
  Eigen::MatrixXd gain_;
};

class LqrOptions final : public ControllerOptions {
 public:
  LqrOptions() : ControllerOptions("lqr", false, "LQR controller options") {}

  std::vector<OptionSpec> options() const override {
    const OptionSpec q =
        perStateListSpec("lqr-q", "1", "diagonal of Q, one per state (per squared state unit)");
    OptionSpec r{"lqr-r", OptionKind::kNumber, "1", "", "R, the input weight (per squared input unit)"};
    r.rule = NumberRule::kPositive;
    OptionSpec noClip{"no-clip", OptionKind::kFlag, "", "", "do not clip the LQR input at +-umax"};
    return {q, r, noClip};
  }

  std::unique_ptr<ControllerBuilder> configure(const OptionValues& v, const PlantShape& shape,
                                               const std::vector<double>& inputBounds) const override {
    return std::make_unique<LqrBuilder>(
        perStateOption(v, "lqr-q", shape.numStates, false, "diagonal of Q, one per state"),
        v.number("lqr-r"), !v.flag("no-clip"), shape.numInputs,
        Eigen::Map<const Eigen::VectorXd>(inputBounds.data(), static_cast<Eigen::Index>(inputBounds.size())));
  }
};

}  // namespace

const ControllerOptions& lqrControllerOptions() {
  static const LqrOptions options;
  return options;
}

}  // namespace app
