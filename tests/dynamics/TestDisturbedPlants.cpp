// Plants under an InputDisturbance applied by Simbody: each plant under each kind against closed
// forms (the mass and the chain: exact solutions; the arm: its angular momentum about the base,
// which only the joint-1 torque changes, and its work-energy balance), the reported value per
// sample, reproducibility from the seed, and bitwise identity with the undisturbed plant when the
// disturbance is zero.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include "dynamics/CounterGaussian.h"
#include "dynamics/IntegratorChain.h"
#include "dynamics/PointMass.h"
#include "dynamics/TwoLinkArm.h"
#include "DynamicsTestSupport.h"

namespace {

using dynamics::IntegratorChain;
using dynamics::IntegratorMethod;
using dynamics::IntegratorSettings;
using dynamics::InputDisturbance;
using dynamics::Plant;
using dynamics::PointMass;
using dynamics::TwoLinkArm;
using dynamics::parseInputDisturbance;

using dyntest::relErr;
using dyntest::vec;
const auto& exactHold = dyntest::exactChainHold;

bool bitwiseEqual(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

// ---- Point mass, u = 0: p'' = d(t) / m -------------------------------------------------------
struct MassCase {
  const char* spec;
  // Exact (p, v) at time t from (p0, v0) at 0 under d, mass m.
  std::function<Eigen::Vector2d(double t, double p0, double v0, double m)> exact;
};

TEST(DisturbedPointMass, MatchesTheExactSolutionUnderConstStepAndSin) {
  const double m = 1.6, V = -2.5, T = 0.0105, A = 0.8, w = 3.0;
  const MassCase cases[] = {
      {"const:-2.5",
       [=](double t, double p0, double v0, double mm) {
         return Eigen::Vector2d(p0 + v0 * t + V * t * t / (2 * mm), v0 + V * t / mm);
       }},
      {"step:0.0105:-2.5",  // the edge lies inside sample 10
       [=](double t, double p0, double v0, double mm) {
         const double s = std::max(0.0, t - T);
         return Eigen::Vector2d(p0 + v0 * t + V * s * s / (2 * mm), v0 + V * s / mm);
       }},
      {"sin:0.8:3",
       [=](double t, double p0, double v0, double mm) {
         const double c = A / (mm * w);
         return Eigen::Vector2d(p0 + v0 * t + c * (t - std::sin(w * t) / w),
                                v0 + c * (1 - std::cos(w * t)));
       }},
  };
  for (const MassCase& c : cases) {
    PointMass mass(m);
    mass.setDisturbance(parseInputDisturbance(c.spec, 1));
    const double p0 = 0.4, v0 = -0.9;
    mass.reset(vec({p0, v0}), 0.0);
    for (int k = 1; k <= 1000; ++k) {
      mass.step(vec({0.0}));
      const Eigen::Vector2d x = c.exact(mass.time(), p0, v0, m);
      ASSERT_LE(relErr(mass.state()[0], x[0]), 1e-10) << c.spec << " sample " << k;
      ASSERT_LE(relErr(mass.state()[1], x[1]), 1e-10) << c.spec << " sample " << k;
    }
  }
}

TEST(DisturbedPointMass, RandomIsHeldPerSampleAsReported) {
  const double m = 0.8, dt = 1e-3, sigma = 0.7;
  PointMass mass(m, IntegratorSettings{dt, 1e-10});
  mass.setDisturbance(parseInputDisturbance("random:0.7", 1, 5));
  double p = 0.0, v = 0.0;
  for (int k = 0; k < 500; ++k) {
    const double d = mass.currentDisturbance()[0];
    ASSERT_EQ(d, sigma * dynamics::counterGaussian(5, dynamics::kDisturbanceStream, k, 0));
    const double u = 0.3 * std::sin(0.01 * k);
    mass.step(vec({u}));
    p += v * dt + (u + d) / m * dt * dt / 2;
    v += (u + d) / m * dt;
    ASSERT_LE(relErr(mass.state()[0], p), 1e-10) << "sample " << k;
    ASSERT_LE(relErr(mass.state()[1], v), 1e-10) << "sample " << k;
  }
}

TEST(DisturbedPointMass, AHeldDisturbanceActsExactlyLikeTheSameExtraInput) {
  // Simbody sums the input force and the disturbance force: u + d, the same double as the
  // input u + d applied to an undisturbed plant.
  PointMass disturbed(1.3), shifted(1.3);
  disturbed.setDisturbance(parseInputDisturbance("const:0.75", 1));
  for (int k = 0; k < 300; ++k) {
    const double u = std::cos(0.02 * k);
    disturbed.step(vec({u}));
    shifted.step(vec({u + 0.75}));
    ASSERT_TRUE(bitwiseEqual(disturbed.state(), shifted.state())) << "sample " << k;
  }
}

// ---- Integrator chain of order 3, u = 0: x''' = d(t) ------------------------------------------
// The m-fold integral of sin(ω s) from 0 with zero initial values:
//   F_m(t) = ω^-m [sin(ωt − mπ/2) − Σ_{j<m} (ωt)^j / j! · sin(−(m−j)π/2)].
double repeatedSineIntegral(int m, double w, double t) {
  double sum = 0.0, term = 1.0;
  for (int j = 0; j < m; ++j) {
    sum += term * std::sin(-(m - j) * M_PI / 2);
    term *= w * t / (j + 1);
  }
  return (std::sin(w * t - m * M_PI / 2) - sum) / std::pow(w, m);
}

TEST(DisturbedIntegratorChain, MatchesTheExactSolutionUnderEveryKind) {
  const Eigen::VectorXd x0 = vec({0.3, -0.2, 0.5});
  const double dt = 1e-3;
  {  // const
    IntegratorChain chain(3);
    chain.setDisturbance(parseInputDisturbance("const:1.25", 1));
    chain.reset(x0, 0.0);
    for (int k = 0; k < 1000; ++k) chain.step(vec({0.0}));
    const Eigen::VectorXd x = exactHold(x0, 1.25, 1.0);
    for (int i = 0; i < 3; ++i) EXPECT_LE(relErr(chain.state()[i], x[i]), 1e-10) << "const " << i;
  }
  {  // step with its edge inside sample 400
    IntegratorChain chain(3);
    chain.setDisturbance(parseInputDisturbance("step:0.4003:-2", 1));
    chain.reset(x0, 0.0);
    for (int k = 0; k < 1000; ++k) chain.step(vec({0.0}));
    const Eigen::VectorXd x = exactHold(exactHold(x0, 0.0, 0.4003), -2.0, 1.0 - 0.4003);
    for (int i = 0; i < 3; ++i) EXPECT_LE(relErr(chain.state()[i], x[i]), 1e-10) << "step " << i;
  }
  {  // sin, evaluated inside every step (a per-sample hold would be off by O(dt))
    const double A = 0.9, w = 3.0;
    IntegratorChain chain(3);
    chain.setDisturbance(parseInputDisturbance("sin:0.9:3", 1));
    chain.reset(x0, 0.0);
    for (int k = 0; k < 1000; ++k) chain.step(vec({0.0}));
    const Eigen::VectorXd free = exactHold(x0, 0.0, 1.0);
    for (int i = 0; i < 3; ++i) {
      const double x = free[i] + A * repeatedSineIntegral(3 - i, w, 1.0);
      EXPECT_LE(relErr(chain.state()[i], x), 1e-10) << "sin " << i;
    }
  }
  {  // random: the exact hold of u + d_k over each sample
    IntegratorChain chain(3, IntegratorSettings{dt, 1e-10});
    chain.setDisturbance(parseInputDisturbance("random:2", 1, 77));
    chain.reset(x0, 0.0);
    Eigen::VectorXd x = x0;
    for (int k = 0; k < 300; ++k) {
      const double d = chain.currentDisturbance()[0];
      chain.step(vec({0.5}));
      x = exactHold(x, 0.5 + d, dt);
      for (int i = 0; i < 3; ++i) ASSERT_LE(relErr(chain.state()[i], x[i]), 1e-10) << k;
    }
  }
}

// ---- Two-link arm, u = 0 ------------------------------------------------------------------------
// Angular momentum about the base axis, L = (H q̇)_1: nothing but the joint-1 torque changes it
// (T does not depend on θ1; the joint-2 torque is internal), so L(t) = L(0) + ∫ d1.
double baseMomentum(const TwoLinkArm& arm) {
  return (arm.massMatrix() * arm.state().tail<2>())[0];
}

TEST(DisturbedTwoLinkArm, AngularMomentumAboutTheBaseIntegratesTheJoint1Disturbance) {
  const Eigen::VectorXd x0 = vec({0.3, 1.2, 1.5, -2.0});
  struct Case {
    const char* spec;
    std::function<double(double)> integral;  // ∫_0^t d1
  };
  const Case cases[] = {
      {"const:0.6,-0.4", [](double t) { return 0.6 * t; }},
      {"step:0.2505,0.1:-1.5", [](double t) { return -1.5 * std::max(0.0, t - 0.2505); }},
      {"sin:0.5,2:3,7", [](double t) { return 0.5 / 3 * (1 - std::cos(3 * t)); }},
  };
  for (const Case& c : cases) {
    TwoLinkArm arm(dynamics::TwoLinkArmParameters{0.7, 1.3, 2.0, 0.45});
    arm.setDisturbance(parseInputDisturbance(c.spec, 2));
    arm.reset(x0, 0.0);
    const double L0 = baseMomentum(arm);
    for (int k = 1; k <= 1000; ++k) {
      arm.step(Eigen::VectorXd::Zero(2));
      ASSERT_LE(relErr(baseMomentum(arm), L0 + c.integral(arm.time())), 1e-9)
          << c.spec << " sample " << k;
    }
    EXPECT_GT((arm.state() - x0).norm(), 0.5) << c.spec;  // it really moved
  }
  // random: L changes by d1_k dt per sample.
  TwoLinkArm arm;
  arm.setDisturbance(parseInputDisturbance("random:1.5", 2, 3));
  arm.reset(x0, 0.0);
  double L = baseMomentum(arm);
  for (int k = 0; k < 500; ++k) {
    L += arm.currentDisturbance()[0] * arm.sampleTime();
    arm.step(Eigen::VectorXd::Zero(2));
    ASSERT_LE(relErr(baseMomentum(arm), L), 1e-9) << "random sample " << k;
  }
}

TEST(DisturbedTwoLinkArm, SinOnBothJointsDoesTheWorkItsPowerIntegratesTo) {
  // Work-energy balance T(t) − T(0) = ∫ d(t)·q̇ dt, the integral by Simpson's rule over fine
  // samples (dt = 0.1 ms; its error, O(dt⁴), is far below the tolerance).
  const double dt = 1e-4;
  TwoLinkArm arm({}, IntegratorSettings{dt, 1e-12});
  arm.setDisturbance(parseInputDisturbance("sin:0.7,-1.1:4,9", 2));
  arm.reset(vec({0.3, 1.2, 0.5, -0.8}), 0.0);
  const double T0 = arm.kineticEnergy();
  const auto power = [&] { return arm.currentDisturbance().dot(arm.state().tail<2>()); };
  double simpson = power();  // first point
  const int N = 5000;        // even
  for (int k = 1; k <= N; ++k) {
    arm.step(Eigen::VectorXd::Zero(2));
    simpson += (k == N ? 1 : (k % 2 ? 4 : 2)) * power();
  }
  const double work = simpson * dt / 3;
  EXPECT_GT(std::abs(work), 0.05);
  EXPECT_LE(std::abs(arm.kineticEnergy() - T0 - work), 1e-9 * std::max(1.0, std::abs(work)));
}

TEST(DisturbedTwoLinkArm, HeldDisturbancesActOnTheirOwnJointsExactlyLikeExtraTorques) {
  for (const char* spec : {"const:0.6,-0.4", "random:0.5,2"}) {
    TwoLinkArm disturbed, shifted;
    const InputDisturbance d = parseInputDisturbance(spec, 2, 8);
    disturbed.setDisturbance(d);
    for (int k = 0; k < 300; ++k) {
      const Eigen::Vector2d u(std::sin(0.01 * k), -0.5);
      const Eigen::VectorXd dk = disturbed.currentDisturbance();
      disturbed.step(u);
      shifted.step(u + dk);
      ASSERT_TRUE(bitwiseEqual(disturbed.state(), shifted.state())) << spec << " sample " << k;
    }
  }
}

// ---- Every plant ------------------------------------------------------------------------------
std::unique_ptr<Plant> makePlant(int which, IntegratorSettings s = {}) {
  if (which == 0) return std::make_unique<PointMass>(1.7, s);
  if (which == 1) return std::make_unique<TwoLinkArm>(dynamics::TwoLinkArmParameters{}, s);
  return std::make_unique<IntegratorChain>(50, s);
}

// Steps p with seeded random inputs (every 7th input exactly −0.0); returns all states.
std::vector<Eigen::VectorXd> trajectory(Plant& p, int samples) {
  Eigen::VectorXd x0(p.numStates());
  for (int i = 0; i < x0.size(); ++i) x0[i] = std::cos(0.7 * i);
  p.reset(x0, 0.25);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> input(-2.0, 2.0);
  Eigen::VectorXd u(p.numInputs());
  std::vector<Eigen::VectorXd> xs;
  for (int k = 0; k < samples; ++k) {
    for (Eigen::Index i = 0; i < u.size(); ++i) u[i] = k % 7 == 3 ? -0.0 : input(rng);
    p.step(u);
    xs.push_back(p.state());
  }
  return xs;
}

TEST(DisturbedPlants, ZeroDisturbanceGivesBitwiseTheUndisturbedTrajectory) {
  for (int which = 0; which < 3; ++which) {
    for (IntegratorMethod method :
         {IntegratorMethod::kRungeKuttaMerson, IntegratorMethod::kSimbodyRungeKuttaMerson}) {
      IntegratorSettings s;
      s.method = method;
      auto plain = makePlant(which, s);
      const std::vector<Eigen::VectorXd> reference = trajectory(*plain, 200);
      const int r = plain->numInputs();
      for (const char* spec : {"none", "const:0", "step:0.3:0", "sin:0:3", "random:0"}) {
        auto p = makePlant(which, s);
        p->setDisturbance(parseInputDisturbance(spec, r));
        const std::vector<Eigen::VectorXd> xs = trajectory(*p, 200);
        for (std::size_t k = 0; k < xs.size(); ++k) {
          ASSERT_TRUE(bitwiseEqual(xs[k], reference[k])) << p->name() << " " << spec << " " << k;
        }
        EXPECT_EQ(p->currentDisturbance(), Eigen::VectorXd::Zero(r));
      }
      // Set, used, then removed: after reset() the plant is the undisturbed one again.
      auto p = makePlant(which, s);
      p->setDisturbance(parseInputDisturbance("sin:2:5", r));
      trajectory(*p, 20);
      p->setDisturbance(InputDisturbance());
      const std::vector<Eigen::VectorXd> xs = trajectory(*p, 200);
      for (std::size_t k = 0; k < xs.size(); ++k) {
        ASSERT_TRUE(bitwiseEqual(xs[k], reference[k])) << p->name() << " cleared " << k;
      }
    }
  }
}

TEST(DisturbedPlants, SameSeedSameTrajectoryDifferentSeedDifferent) {
  for (int which = 0; which < 3; ++which) {
    auto a = makePlant(which), b = makePlant(which), c = makePlant(which);
    const int r = a->numInputs();
    a->setDisturbance(parseInputDisturbance("random:0.5", r, 21));
    b->setDisturbance(parseInputDisturbance("random:0.5", r, 21));
    c->setDisturbance(parseInputDisturbance("random:0.5", r, 22));
    const auto xa = trajectory(*a, 100), xb = trajectory(*b, 100), xc = trajectory(*c, 100);
    for (std::size_t k = 0; k < xa.size(); ++k) ASSERT_TRUE(bitwiseEqual(xa[k], xb[k])) << k;
    EXPECT_FALSE(bitwiseEqual(xa.back(), xc.back())) << a->name();
    // reset() restarts the sequence: a second run is the first one again.
    const auto again = trajectory(*a, 100);
    for (std::size_t k = 0; k < xa.size(); ++k) ASSERT_TRUE(bitwiseEqual(xa[k], again[k])) << k;
  }
}

TEST(DisturbedPlants, ReportTheValueAtTheStartOfEachSample) {
  IntegratorChain chain(2);
  chain.setDisturbance(parseInputDisturbance("sin:0.5:3", 1));
  for (int k = 0; k < 50; ++k) {
    EXPECT_EQ(chain.currentDisturbance()[0], 0.5 * std::sin(3 * chain.time()));
    chain.step(vec({0.0}));
  }
  TwoLinkArm arm;
  arm.setDisturbance(parseInputDisturbance("step:0.0105,0.002:1,2", 2));
  for (int k = 0; k < 15; ++k) {
    const Eigen::VectorXd& d = arm.currentDisturbance();
    EXPECT_EQ(d[0], k >= 11 ? 1.0 : 0.0) << k;  // t_k >= 0.0105 from sample 11 on
    EXPECT_EQ(d[1], k >= 2 ? 2.0 : 0.0) << k;
    arm.step(Eigen::VectorXd::Zero(2));
  }
}

TEST(DisturbedPlants, AgreeWithSimbodysIntegratorUnderSinAndStepDisturbances) {
  for (int which = 0; which < 3; ++which) {
    for (const char* spec : {"sin:1.5:40", "step:0.0123:3"}) {
      IntegratorSettings s;
      s.method = IntegratorMethod::kSimbodyRungeKuttaMerson;
      auto ours = makePlant(which), simbody = makePlant(which, s);
      const InputDisturbance d = parseInputDisturbance(spec, ours->numInputs());
      ours->setDisturbance(d);
      simbody->setDisturbance(d);
      const auto xo = trajectory(*ours, 100), xs = trajectory(*simbody, 100);
      for (std::size_t k = 0; k < xo.size(); ++k) {
        ASSERT_LE((xo[k] - xs[k]).cwiseAbs().maxCoeff(), 1e-14 * (1 + xs[k].norm()))
            << ours->name() << " " << spec << " sample " << k;
      }
      EXPECT_EQ(ours->integratorStats().stepsAttempted, simbody->integratorStats().stepsAttempted)
          << ours->name() << " " << spec;
    }
  }
}

TEST(DisturbedPlants, RejectADisturbanceWithTheWrongNumberOfChannels) {
  TwoLinkArm arm;
  try {
    arm.setDisturbance(parseInputDisturbance("const:1", 1));
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "arm: the disturbance const:1 has 1 channel, expected one per input (2)");
  }
  EXPECT_EQ(arm.disturbance().kind(), dynamics::DisturbanceKind::kNone);
  PointMass mass;
  EXPECT_THROW(mass.setDisturbance(parseInputDisturbance("const:1,2", 2)), std::invalid_argument);
}

}  // namespace
