#include "dynamics/TwoLinkArm.h"

#include <sstream>
#include <stdexcept>

namespace dynamics {

namespace {

// Every parameter, then the inertia products that build H (H11 = m1 l1²/3 + m2 (l1² + l2²/3 +
// l1 l2 cos θ2), H22 = m2 l2²/3, the coupling m2 l1 l2 is their geometric mean), each within
// [kMinPlantParameter, kMaxPlantParameter], before Simbody sees them.
void requireArmParameters(const TwoLinkArmParameters& p) {
  TwoLinkArm::requirePlantParameter(p.l1, "TwoLinkArm link length l1", "m");
  TwoLinkArm::requirePlantParameter(p.l2, "TwoLinkArm link length l2", "m");
  TwoLinkArm::requirePlantParameter(p.m1, "TwoLinkArm link mass m1", "kg");
  TwoLinkArm::requirePlantParameter(p.m2, "TwoLinkArm link mass m2", "kg");
  const auto product = [](const char* name, double m, const char* mName, double l,
                          const char* lName) {
    std::ostringstream what;
    what << "TwoLinkArm inertia scale " << name << " (" << mName << " = " << m << " kg, " << lName
         << " = " << l << " m)";
    TwoLinkArm::requirePlantParameter(m * l * l, what.str(), "kg·m²");
  };
  product("m1·l1²", p.m1, "m1", p.l1, "l1");
  product("m2·l2²", p.m2, "m2", p.l2, "l2");
  product("m2·l1²", p.m2, "m2", p.l1, "l1");
}

// The arm's description after its parameter checks (they run before MultibodyPlant's, so the
// messages name l1..m2 rather than a link of the description).
RobotDescription checkedArmDescription(const TwoLinkArmParameters& p) {
  requireArmParameters(p);
  return twoLinkArmDescription(p.l1, p.l2, p.m1, p.m2);
}

MultibodyPlantOptions armOptions() {
  MultibodyPlantOptions o;
  o.gravity.setZero();  // the arm moves in the horizontal plane: no gravity element
  o.name = "arm";
  return o;
}

}  // namespace

TwoLinkArm::TwoLinkArm(TwoLinkArmParameters p, IntegratorSettings settings)
    : MultibodyPlant(checkedArmDescription(p), armOptions(), settings),
      p_(p),
      tip_(description().findFrame("tip")),
      jacobian_(3, 2) {}

TwoLinkArm::~TwoLinkArm() = default;
TwoLinkArm::TwoLinkArm(TwoLinkArm&&) noexcept = default;
TwoLinkArm& TwoLinkArm::operator=(TwoLinkArm&&) noexcept = default;

Eigen::Matrix2d TwoLinkArm::massMatrix() const { return MultibodyPlant::massMatrix(); }
Eigen::Vector2d TwoLinkArm::coriolis() const { return MultibodyPlant::coriolis(); }
Eigen::Vector2d TwoLinkArm::endEffectorPosition() const { return framePosition(tip_).head<2>(); }
Eigen::Matrix2d TwoLinkArm::endEffectorJacobian() const {
  frameJacobianInto(state(), tip_, &jacobian_);
  return jacobian_.topRows<2>();
}
Eigen::Vector2d TwoLinkArm::endEffectorVelocity() const { return frameVelocity(tip_).head<2>(); }

Eigen::Matrix2d TwoLinkArm::massMatrixAt(const Eigen::VectorXd& x) const {
  return MultibodyPlant::massMatrixAt(x);
}
Eigen::Vector2d TwoLinkArm::coriolisAt(const Eigen::VectorXd& x) const {
  return MultibodyPlant::coriolisAt(x);
}
Eigen::Vector2d TwoLinkArm::endEffectorPositionAt(const Eigen::VectorXd& x) const {
  return framePositionAt(x, tip_).head<2>();
}
Eigen::Matrix2d TwoLinkArm::endEffectorJacobianAt(const Eigen::VectorXd& x) const {
  frameJacobianInto(x, tip_, &jacobian_);
  return jacobian_.topRows<2>();
}
Eigen::Vector2d TwoLinkArm::endEffectorVelocityAt(const Eigen::VectorXd& x) const {
  return frameVelocityAt(x, tip_).head<2>();
}

}  // namespace dynamics
