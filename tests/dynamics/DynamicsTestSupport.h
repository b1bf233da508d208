// Helpers shared by the dynamics tests: vector literals, relative errors, the exact solution of
// the integrator chain under a held input, and the message of an expected exception.
#pragma once

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

namespace dyntest {

inline Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd x(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double e : v) x[i++] = e;
  return x;
}

// |got − exact| / max(1, |exact|): absolute below 1, relative above.
inline double relErr(double got, double exact) {
  return std::abs(got - exact) / std::max(1.0, std::abs(exact));
}

// The largest relErr over the entries.
inline double maxRelErr(const Eigen::VectorXd& got, const Eigen::VectorXd& exact) {
  double worst = 0.0;
  for (Eigen::Index i = 0; i < exact.size(); ++i) worst = std::max(worst, relErr(got[i], exact[i]));
  return worst;
}

// Exact solution of x^(n) = w (w constant) at time t from x(0) = x0 (x0[i] = i-th derivative):
//   x_i(t) = Σ_{j=0}^{n-1-i} x0[i+j] t^j / j!  +  w t^(n-i) / (n-i)!     (0-based i)
// The powers over factorials are built by recurrence, so no factorial ever overflows.
inline Eigen::VectorXd exactChainHold(const Eigen::VectorXd& x0, double w, double t) {
  const int n = static_cast<int>(x0.size());
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) {
    double term = 1.0;  // t^j / j!
    double sum = 0.0;
    for (int j = 0; j < n - i; ++j) {
      sum += x0[i + j] * term;
      term *= t / (j + 1);
    }
    x[i] = sum + w * term;  // term = t^(n-i) / (n-i)!
  }
  return x;
}

// The what() of the E that f throws, or a marker that fails any comparison.
template <class E = std::invalid_argument, class F>
std::string thrownMessage(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "<expected exception not thrown>";
}

}  // namespace dyntest
