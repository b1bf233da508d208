// Scenario `arm-wall` (issue 10): the `arm-circle` arm and circle (it reaches y = 0.5 m) with a
// task-space wall y <= --wall-y (0.3 m): the end effector slides along the wall while the circle is
// above it and returns to the circle below it. The wall is a constraint G x̂ <= h on every
// predicted state, linearised at every sample from Simbody's end-effector position p(q_k) and
// Jacobian J(q_k) (dynamics::TwoLinkArm): p_y + J_y (q − q_k) <= wall_y, i.e. G = [J_y, 0, 0],
// h = wall_y − p_y + J_y q_k. Defaults: arm-offset's (H = 50, zoh, weights [10, 10, 1, 1]) with
// Δt_pred = 5 ms: the wall holds only at the prediction nodes and in the linearisation, and the
// excess between them grows with Δt_pred² (bench_horizon: 2.2e-4 m above the wall at 10 ms,
// 7.4e-5 m at 5 ms, within the 1e-4 m). With --horizon 1 the wall cannot be enforced (the
// one-step prediction of the position does not depend on u): those samples are infeasible LPs,
// listed on stderr and in the JSON (lp.non_optimal_samples). Extra CSV column: wall_y (m).
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "app/output/CsvColumns.h"
#include "app/scenarios/LpControllerOptions.h"
#include "app/scenarios/Registry.h"
#include "dynamics/TwoLinkArm.h"

namespace app {

namespace {

class Wall final : public StateConstraints {
 public:
  Wall(const dynamics::TwoLinkArm& arm, double wallY) : arm_(arm), wallY_(wallY) {}
  std::string describe() const override { return "wall y <= " + numberText(wallY_) + " m"; }
  Eigen::SparseMatrix<double> pattern() const override {
    Eigen::SparseMatrix<double> p(1, 4);
    p.insert(0, 0) = 1.0;
    p.insert(0, 1) = 1.0;
    return p;
  }
  void evaluate(double, const Eigen::VectorXd& x, Eigen::MatrixXd* G, Eigen::VectorXd* h) override {
    // Linearised at the state the controller sees: the plant's own, or an estimate (issue 11,
    // on a scratch Simbody state).
    const bool current = x == arm_.state();
    const Eigen::Vector2d p = current ? arm_.endEffectorPosition() : arm_.endEffectorPositionAt(x);
    const Eigen::Matrix2d J = current ? arm_.endEffectorJacobian() : arm_.endEffectorJacobianAt(x);
    G->setZero(1, 4);
    G->block<1, 2>(0, 0) = J.row(1);
    h->resize(1);
    (*h)[0] = wallY_ - p.y() + J.row(1).dot(x.head<2>());
  }

 private:
  const dynamics::TwoLinkArm& arm_;
  double wallY_;
};

class WallColumn final : public SampleColumns {
 public:
  explicit WallColumn(double wallY) : wallY_(wallY) {}
  std::vector<std::string> names() const override { return {csv::kWallY}; }
  void record(const SampleContext&, double* values) override { values[0] = wallY_; }

 private:
  double wallY_;
};

double wallOf(const OptionValues& v) {
  const double y = v.number("wall-y");
  if (!std::isfinite(y)) throw std::invalid_argument("--wall-y must be a finite height (m), got " + numberText(y));
  return y;
}

}  // namespace

ScenarioDescriptor armWallScenario() {
  ScenarioDescriptor d = armCircleScenario();
  d.name = "arm-wall";
  d.summary = "receding-horizon LP on the two-link arm's circle with a task-space wall y <= --wall-y";
  setHorizonDefaults(&d, "50", "0.005");
  OptionSpec wall{"wall-y", OptionKind::kNumber, "0.3", "m",
                  "the wall: the end effector must stay at y <= wall-y (the default circle reaches 0.5)"};
  d.options.push_back(wall);
  auto build = d.build;
  d.build = [build](const OptionValues& v, const dynamics::IntegratorSettings& integrator, double duration) {
    const double wallY = wallOf(v);
    ScenarioParts parts = build(v, integrator, duration);
    const auto* arm = dynamic_cast<const dynamics::TwoLinkArm*>(parts.plant.get());
    if (arm == nullptr) throw std::logic_error("arm-wall: the plant is not the two-link arm");
    parts.columns.push_back(std::make_unique<WallColumn>(wallY));
    parts.constraints = std::make_unique<Wall>(*arm, wallY);
    return parts;
  };
  auto parameters = d.parameters;
  d.parameters = [parameters](const OptionValues& v) {
    Json j = parameters(v);
    j["wall_y_m"] = v.number("wall-y");
    return j;
  };
  return d;
}

}  // namespace app
