// bench_dynamics — per-call cost of the plants' per-sample operations: step() with and without
// an input disturbance, model(), and the arm's end-effector position and Jacobian (issue 10's
// task-space wall needs both every sample).
//
// Outline: one Google Benchmark per operation; each iteration is one call on a plant that is
// kept stepping (so the state changes as in a run). Timings are noisy on a shared machine: compare
// the rows of one run with each other (e.g. step with a `sin` disturbance against step without).
// Standard Google Benchmark flags apply (--benchmark_filter, --benchmark_repetitions).
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "dynamics/IntegratorChain.h"
#include "dynamics/PointMass.h"
#include "dynamics/TwoLinkArm.h"

namespace {

std::unique_ptr<dynamics::Plant> makePlant(const std::string& which) {
  if (which == "mass") return std::make_unique<dynamics::PointMass>();
  if (which == "arm") return std::make_unique<dynamics::TwoLinkArm>();
  return std::make_unique<dynamics::IntegratorChain>(1000);
}

// step(): one 1 ms sample with a slowly varying input, under the given disturbance SPEC (one
// reset() per 1000 samples is included).
void plantStep(benchmark::State& state, std::string which, std::string spec) {
  auto plant = makePlant(which);
  plant->setDisturbance(dynamics::parseInputDisturbance(spec, plant->numInputs(), 1));
  Eigen::VectorXd u = Eigen::VectorXd::Constant(plant->numInputs(), 0.1);
  long k = 0;
  for (auto _ : state) {
    u[0] = 0.1 * std::sin(1e-3 * static_cast<double>(k++));
    plant->step(u);
    benchmark::DoNotOptimize(plant->state().data());
    // Back to rest every second, so a constant disturbance cannot spin the arm up without bound.
    if (k % 1000 == 0) plant->reset(Eigen::VectorXd::Zero(plant->numStates()), 0.0);
  }
}

void armModel(benchmark::State& state) {
  dynamics::TwoLinkArm arm;
  dynamics::LinearModel model;
  arm.step(Eigen::Vector2d(0.3, -0.1));
  for (auto _ : state) {
    arm.model(&model);
    benchmark::DoNotOptimize(model.B.data());
  }
}

// The wall linearisation's inputs at the current (already realized) state.
void armEndEffectorPositionAndJacobian(benchmark::State& state) {
  dynamics::TwoLinkArm arm;
  arm.step(Eigen::Vector2d(0.3, -0.1));
  for (auto _ : state) {
    const Eigen::Vector2d p = arm.endEffectorPosition();
    const Eigen::Matrix2d J = arm.endEffectorJacobian();
    benchmark::DoNotOptimize(p.data());
    benchmark::DoNotOptimize(J.data());
  }
}

}  // namespace

BENCHMARK_CAPTURE(plantStep, mass, "mass", "none");
BENCHMARK_CAPTURE(plantStep, mass_sin, "mass", "sin:0.5:3");
BENCHMARK_CAPTURE(plantStep, arm, "arm", "none");
BENCHMARK_CAPTURE(plantStep, arm_const, "arm", "const:0.5");
BENCHMARK_CAPTURE(plantStep, arm_sin, "arm", "sin:0.5:3");
BENCHMARK_CAPTURE(plantStep, arm_random, "arm", "random:0.5");
BENCHMARK_CAPTURE(plantStep, chain1000, "chain", "none");
BENCHMARK_CAPTURE(plantStep, chain1000_sin, "chain", "sin:0.5:3");
BENCHMARK_CAPTURE(plantStep, chain1000_random, "chain", "random:0.5");
BENCHMARK(armModel);
BENCHMARK(armEndEffectorPositionAndJacobian);

BENCHMARK_MAIN();
