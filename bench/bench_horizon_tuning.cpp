// bench_horizon_tuning — what makes the horizon controller correct an offset (mass-offset) and
// keep a long chain on its reference (chain-long), and what it costs: closed loops of the exact
// discrete integrator chain (order 2: the unit mass; no Simbody) under lp::HorizonLp with the
// in-house simplex, one configuration per benchmark.
//
// A configuration is "name=value" pairs separated by ';' (LPCTL_BENCH_TUNING_CONFIGS holds a
// comma list of them; defaults below reproduce the README's tables):
//   n (chain order, 2 = mass), H, dtp (prediction step, s), w (weights, '/'-separated, one value
//   for all), wT (terminal weights, same form), disc (euler|zoh), offset (initial x1 offset),
//   T (duration, s), umax, xmax1 (bound on x1, 0 = none), solver (simplex|glpk|clp), drop (model
//   entries below drop × the largest are left out of Φ and Δ: a conditioning experiment)
// Reported per configuration (stdout table, counters): settle time (s; the first time after
// which |x1 − x_d1| stays below 1e-3), the max over states and time of |x_i − x_d,i| after 3 s
// (and over the whole run), LPs not optimal, the max |u|, median / p99 / max solve µs and pivots
// per sample. Written to output/bench_horizon_tuning.csv.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "app/studies/RuntimeStudy.h"
#include "bench/BenchSupport.h"
#include "lp/reference/ReferenceSolvers.h"
#include "lp/solver/Solver.h"
#include "lp/tracking/Discretization.h"
#include "lp/tracking/HorizonLp.h"
#include "trajectories/Sinusoid.h"

namespace {

constexpr double kDt = 1e-3;  // s

struct Config {
  std::string text;
  int n = 2, H = 50;
  double dtp = 1e-2, offset = 1.0, T = 10.0, umax = 10.0, xmax1 = 6.0, drop = 0.0;
  std::string solver = "simplex";
  std::vector<double> w{10.0, 1.0}, wT;
  lp::Discretization disc = lp::Discretization::kZeroOrderHold;
};

struct Outcome {
  Config c;
  double settle = -1, errAfter3 = 0, errAll = 0, umaxUsed = 0;
  double medianUs = 0, p99Us = 0, maxUs = 0, pivots = 0, firstUs = 0;
  int nonOptimal = 0;
};

std::vector<double> parseList(const std::string& v) {
  std::vector<double> out;
  std::stringstream ss(v);
  std::string item;
  while (std::getline(ss, item, '/')) out.push_back(std::stod(item));
  return out;
}

Config parseConfig(const std::string& text) {
  Config c;
  c.text = text;
  std::stringstream ss(text);
  std::string kv;
  while (std::getline(ss, kv, ';')) {
    const auto eq = kv.find('=');
    const std::string k = kv.substr(0, eq), v = kv.substr(eq + 1);
    if (k == "n") c.n = std::stoi(v);
    else if (k == "H") c.H = std::stoi(v);
    else if (k == "dtp") c.dtp = std::stod(v);
    else if (k == "w") c.w = parseList(v);
    else if (k == "wT") c.wT = parseList(v);
    else if (k == "disc") c.disc = lp::parseDiscretization(v);
    else if (k == "offset") c.offset = std::stod(v);
    else if (k == "T") c.T = std::stod(v);
    else if (k == "umax") c.umax = std::stod(v);
    else if (k == "xmax1") c.xmax1 = std::stod(v);
    else if (k == "solver") c.solver = v;
    else if (k == "drop") c.drop = std::stod(v);
    else throw std::invalid_argument("bench_horizon_tuning: unknown key '" + k + "' in " + text);
  }
  return c;
}

Eigen::VectorXd expand(const std::vector<double>& v, int n, double fallback) {
  if (v.empty()) return Eigen::VectorXd::Constant(n, fallback);
  if (v.size() == 1) return Eigen::VectorXd::Constant(n, v[0]);
  Eigen::VectorXd out(n);
  for (int i = 0; i < n; ++i) out[i] = v[std::min<std::size_t>(i, v.size() - 1)];
  return out;
}

Outcome run(const Config& c) {
  const int n = c.n;
  Eigen::SparseMatrix<double> A(n, n);
  for (int i = 0; i + 1 < n; ++i) A.insert(i, i + 1) = 1.0;
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, 1);
  B(n - 1, 0) = 1.0;
  lp::DiscreteModel plant, m;
  lp::discretize(lp::Discretization::kZeroOrderHold, A, B, {}, kDt, &plant);
  lp::discretize(c.disc, A, B, {}, c.dtp, &m);
  lp::HorizonLpSpec s;
  s.horizon = c.H;
  s.phi = m.phi.sparseView(1.0, c.drop);
  s.delta = m.delta.sparseView(m.phi.cwiseAbs().maxCoeff(), c.drop);
  s.weights = expand(c.w, n, 1.0);
  s.terminalWeights = expand(c.wT, n, 0.0);
  s.uLower = Eigen::VectorXd::Constant(1, -c.umax);
  s.uUpper = Eigen::VectorXd::Constant(1, c.umax);
  s.xUpper = Eigen::VectorXd::Constant(n, lp::kInf);
  if (c.xmax1 > 0) s.xUpper[0] = c.xmax1;
  s.xLower = -s.xUpper;
  lp::HorizonLp lpm(s, lp::makeSolver(c.solver));
  Outcome o;
  o.c = c;
  const trajectories::SinusoidStack ref(trajectories::Sinusoid(5.0, 1.0), n);
  Eigen::VectorXd xd, x, u;
  ref.evaluate(0.0, &xd);
  x = xd;
  x[0] += c.offset;
  Eigen::MatrixXd targets(n, c.H);
  const int K = static_cast<int>(std::lround(c.T / kDt));
  std::vector<double> times;
  times.reserve(K);
  long pivots = 0;
  double lastBad = 0.0;
  for (int k = 0; k <= K; ++k) {
    const double t = k * kDt;
    for (int j = 0; j < c.H; ++j) {
      ref.evaluate(t + (j + 1) * c.dtp, &xd);
      targets.col(j) = xd;
    }
    lp::HorizonSample sm;
    sm.x = &x;
    sm.targets = &targets;
    const lp::HorizonSolution r = lpm.solve(sm, &u);
    if (r.status != lp::Status::kOptimal) ++o.nonOptimal;
    if (k == 0) o.firstUs = r.solveMicros;
    if (k > 0) {
      times.push_back(r.solveMicros);
      pivots += r.iterations;
    }
    o.umaxUsed = std::max(o.umaxUsed, std::abs(u[0]));
    x = plant.phi * x + plant.delta * u;
    ref.evaluate(t + kDt, &xd);
    const double e1 = std::abs(x[0] - xd[0]);
    const double eAll = (x - xd).cwiseAbs().maxCoeff();
    if (e1 >= 1e-3) lastBad = t + kDt;
    o.errAll = std::max(o.errAll, eAll);
    if (t + kDt > 3.0) o.errAfter3 = std::max(o.errAfter3, eAll);
  }
  o.settle = lastBad < c.T ? lastBad : -1.0;
  o.medianUs = app::quantile(times, 0.5);
  o.p99Us = app::quantile(times, 0.99);
  o.maxUs = *std::max_element(times.begin(), times.end());
  o.pivots = static_cast<double>(pivots) / K;
  return o;
}

std::vector<Outcome> gOutcomes;

void tuningBenchmark(benchmark::State& state, Config c) {
  Outcome o;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    o = run(c);
    state.SetIterationTime(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  state.counters["settle_s"] = o.settle;
  state.counters["err_after_3s"] = o.errAfter3;
  state.counters["median_us"] = o.medianUs;
  state.counters["non_optimal"] = o.nonOptimal;
  gOutcomes.push_back(o);
}

}  // namespace

int main(int argc, char** argv) {
  lp::registerReferenceSolvers();
  benchmark::Initialize(&argc, argv);
  const std::vector<std::string> configs = bench::envList(
      "LPCTL_BENCH_TUNING_CONFIGS",
      {// mass-offset: the look-ahead rule (H − 1)·w1·Δt_pred > w2 (1 = w2 here)
       "H=50;dtp=0.001", "H=50;dtp=0.002", "H=50;dtp=0.0021", "H=50;dtp=0.005", "H=50;dtp=0.01",
       "H=50;dtp=0.02", "H=120;dtp=0.001", "H=200;dtp=0.001", "H=200;dtp=0.01",
       "H=50;dtp=0.001;wT=1000/0", "H=50;dtp=0.001;w=10/0.1", "H=50;dtp=0.01;disc=euler",
       // chain-long (order 10, 60 s, started on the reference)
       "n=10;H=1;dtp=0.001;w=1;disc=euler;offset=0;T=60;xmax1=0",
       "n=10;H=50;dtp=0.05;w=1;offset=0;T=60;xmax1=0",
       "n=10;H=50;dtp=0.1;w=1;offset=0;T=60;xmax1=0"});
  for (const std::string& text : configs) {
    const Config c = parseConfig(text);
    benchmark::RegisterBenchmark(("tuning/" + text).c_str(), tuningBenchmark, c)
        ->Iterations(1)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::ostringstream csv;
  csv << "config,settle_s,max_error_after_3s,max_error,non_optimal,max_abs_u,median_us,p99_us,"
         "max_us,pivots_per_sample,first_solve_us\n";
  std::cout << "\nconfig                                               settle s  err>3s     err all    "
               "non-opt  max|u|  median us  p99 us   max us  pivots/sample  first us\n";
  for (const Outcome& o : gOutcomes) {
    csv << '"' << o.c.text << "\"," << o.settle << ',' << o.errAfter3 << ',' << o.errAll << ','
        << o.nonOptimal << ',' << o.umaxUsed << ',' << o.medianUs << ',' << o.p99Us << ','
        << o.maxUs << ',' << o.pivots << ',' << o.firstUs << "\n";
    std::cout << std::left << std::setw(52) << o.c.text << std::right << std::setw(9)
              << std::setprecision(3) << o.settle << std::setw(11) << o.errAfter3 << std::setw(11)
              << o.errAll << std::setw(9) << o.nonOptimal << std::setw(8) << o.umaxUsed
              << std::fixed << std::setprecision(2) << std::setw(10) << o.medianUs << std::setw(9)
              << o.p99Us << std::setw(9) << o.maxUs << std::setw(10) << o.pivots << std::setw(12)
              << o.firstUs << std::defaultfloat << "\n";
  }
  const auto dir = bench::outputDir();
  bench::writeAtomically(dir / "bench_horizon_tuning.csv", csv.str(), "bench_horizon_tuning");
  std::cout << "wrote " << (dir / "bench_horizon_tuning.csv").string() << "\n";
  return 0;
}
