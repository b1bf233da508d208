// trajectories::Reference — a desired state trajectory x_d(t) for a plant with size() states.
#pragma once

#include <Eigen/Dense>

namespace trajectories {

class Reference {
 public:
  virtual ~Reference() = default;
  virtual int size() const = 0;
  // Writes x_d(t) into *xd (resized to size() if needed). t in seconds. Must depend on t alone
  // (the same bits of t give the same bits of x_d): controllers memoise it by the exact time
  // (trajectories/ReferenceMemo.h).
  virtual void evaluate(double t, Eigen::VectorXd* xd) const = 0;
};

}  // namespace trajectories
