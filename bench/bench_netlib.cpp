// bench_netlib — cold solves of every tests/data/*.mps with the in-house simplex, GLPK and CLP in
// one process, then a summary table of time and iteration ratios (in-house / GLPK, in-house / CLP),
// also written as CSV.
//
// Outline:
//   1. main() puts glibc's allocator in its fast configuration for every solver alike (no heap
//      trimming, large mmap threshold: GLPK's time depends on it, see shared/simplex-notes.md), reads
//      the instances and registers one benchmark per (instance, solver).
//   2. Each benchmark iteration loads the model into a fresh solver (not timed) and times solve()
//      alone (manual time): a cold start from the slack basis. CLP runs its dual simplex except
//      when the model has free columns (the adapter then uses primal, see lp/reference/ClpSolver.h);
//      the method used is recorded in the CSV.
//   3. After Google Benchmark's own report (wall time), the median solve time of each (instance,
//      solver) over all timed iterations, wall and thread-CPU, and its iteration count go into the
//      summary table (CPU time: robust when other processes share the cores) and the CSV (both).
//
// Usage: bench_netlib [--csv=PATH] [Google Benchmark flags]. The CSV path defaults to
// $LPCTL_BENCH_NETLIB_CSV, else output/bench_netlib.csv under the current directory.
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "lp/model/Model.h"
#include "lp/model/MpsReader.h"
#include "lp/reference/ReferenceSolvers.h"
#include "lp/solver/Solver.h"

namespace {

const char* const kSolvers[] = {"simplex", "glpk", "clp"};

struct Instance {
  std::string name;  // file name without .mps
  lp::Model model;
};

struct Measurement {
  std::vector<double> seconds;     // wall time of every timed solve
  std::vector<double> cpuSeconds;  // thread CPU time of the same solves (robust on a loaded machine)
  int iterations = 0;
  lp::Status status = lp::Status::kNotSolved;
  double objective = 0.0;
  std::string method;  // first word(s) of the solver's message
  std::string error;   // exception text, if the solver threw
};

std::vector<Instance> gInstances;
std::map<std::pair<std::string, std::string>, Measurement> gResults;  // (instance, solver)

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void solveBenchmark(benchmark::State& state, const Instance* inst, const std::string solver) {
  Measurement& m = gResults[{inst->name, solver}];
  for (auto _ : state) {
    try {
      auto s = lp::makeSolver(solver);
      s->load(inst->model);
      const double c0 = threadCpuSeconds();
      const auto t0 = std::chrono::steady_clock::now();
      const lp::Result r = s->solve();
      const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      m.cpuSeconds.push_back(threadCpuSeconds() - c0);
      state.SetIterationTime(dt);
      m.seconds.push_back(dt);
      m.iterations = r.iterations;
      m.status = r.status;
      m.objective = r.objective;
      m.method = r.message.substr(0, r.message.find(':'));
    } catch (const std::exception& e) {
      m.error = e.what();
      state.SkipWithError(e.what());
      break;
    }
  }
  state.counters["iterations"] = m.iterations;
  state.SetLabel(std::string(lp::toString(m.status)));
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t k = v.size() / 2;
  return v.size() % 2 ? v[k] : 0.5 * (v[k - 1] + v[k]);
}

std::string csvPathFrom(int* argc, char** argv) {
  std::string path;
  if (const char* env = std::getenv("LPCTL_BENCH_NETLIB_CSV")) path = env;
  int out = 1;
  for (int i = 1; i < *argc; ++i) {
    if (std::strncmp(argv[i], "--csv=", 6) == 0) path = argv[i] + 6;
    else argv[out++] = argv[i];
  }
  *argc = out;
  return path.empty() ? std::string("output/bench_netlib.csv") : path;
}

void writeSummary(const std::string& csvPath) {
  std::filesystem::path p(csvPath);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  std::ofstream csv(csvPath);
  csv << "instance,rows,cols,nonzeros";
  for (const char* s : kSolvers)
    csv << "," << s << "_status," << s << "_objective," << s << "_median_seconds," << s
        << "_median_cpu_seconds," << s << "_iterations," << s << "_method";
  csv << ",time_ratio_simplex_glpk,time_ratio_simplex_clp,cpu_ratio_simplex_glpk,"
         "cpu_ratio_simplex_clp,iteration_ratio_simplex_glpk,iteration_ratio_simplex_clp,"
         "clp_at_least_10ms,within_3x_of_clp,objectives_agree_1e-6\n";

  std::printf("\nNetlib cold solves: median thread-CPU time of solve() over all timed runs (wall-time "
              "ratios in the CSV); ratios in-house / reference\n");
  std::printf("%-10s %5s %5s | %10s %10s %10s | %7s %7s %7s | %7s %7s | %7s %7s\n", "instance",
              "rows", "cols", "simplex ms", "glpk ms", "clp ms", "it spx", "it glpk", "it clp",
              "t/glpk", "t/clp", "it/glpk", "it/clp");
  for (const Instance& inst : gInstances) {
    const Measurement* m[3];
    double t[3], cpu[3];
    for (int s = 0; s < 3; ++s) {
      m[s] = &gResults[{inst.name, kSolvers[s]}];
      t[s] = median(m[s]->seconds);
      cpu[s] = median(m[s]->cpuSeconds);
    }
    auto ratio = [](double a, double b) { return (b > 0 && std::isfinite(a)) ? a / b : NAN; };
    const double tg = ratio(t[0], t[1]), tc = ratio(t[0], t[2]);
    const double cg = ratio(cpu[0], cpu[1]), cc = ratio(cpu[0], cpu[2]);
    const double ig = ratio(m[0]->iterations, m[1]->iterations);
    const double ic = ratio(m[0]->iterations, m[2]->iterations);
    if (m[0]->seconds.empty() && m[1]->seconds.empty() && m[2]->seconds.empty()) continue;  // filtered out
    bool agree = true;
    for (int s = 1; s < 3; ++s)
      agree = agree && m[s]->status == m[0]->status &&
              std::fabs(m[s]->objective - m[0]->objective) <=
                  1e-6 * std::max(1.0, std::fabs(m[s]->objective));
    const bool clpSlow = cpu[2] >= 0.010;  // issue 5: instances CLP needs at least 10 ms for
    std::printf("%-10s %5d %5d | %10.3f %10.3f %10.3f | %7d %7d %7d | %7.2f %7.2f | %7.2f %7.2f%s\n",
                inst.name.c_str(), inst.model.numRows(), inst.model.numCols(), cpu[0] * 1e3,
                cpu[1] * 1e3, cpu[2] * 1e3, m[0]->iterations, m[1]->iterations, m[2]->iterations, cg,
                cc, ig, ic, agree ? "" : "  (statuses/objectives differ)");
    csv << inst.name << "," << inst.model.numRows() << "," << inst.model.numCols() << ","
        << inst.model.A.numNonzeros();
    csv.precision(12);
    for (int s = 0; s < 3; ++s)
      csv << "," << (m[s]->error.empty() ? lp::toString(m[s]->status) : "error") << ","
          << m[s]->objective << "," << t[s] << "," << cpu[s] << "," << m[s]->iterations << ","
          << m[s]->method;
    csv << "," << tg << "," << tc << "," << cg << "," << cc << "," << ig << "," << ic << ","
        << (clpSlow ? 1 : 0) << "," << (clpSlow ? (cc <= 3.0 ? "1" : "0") : "") << ","
        << (agree ? 1 : 0) << "\n";
  }
  std::printf("CSV written to %s\n", csvPath.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  // The same allocator configuration for every solver: no trimming of the heap top and no mmap
  // for blocks below 256 MiB, so repeated solves do not pay for returning memory to the kernel.
  mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
  mallopt(M_TOP_PAD, 64 * 1024 * 1024);
  mallopt(M_MMAP_THRESHOLD, 256 * 1024 * 1024);

  lp::registerReferenceSolvers();
  const std::string csvPath = csvPathFrom(&argc, argv);
  const std::string dataDir = std::string(LPCTL_SOURCE_DIR) + "/tests/data";
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dataDir))
    if (e.path().extension() == ".mps") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  for (const std::string& f : files)
    gInstances.push_back({std::filesystem::path(f).stem().string(), lp::readMps(f)});
  // Small first: the table reads top to bottom by size.
  std::stable_sort(gInstances.begin(), gInstances.end(), [](const Instance& a, const Instance& b) {
    return a.model.A.numNonzeros() < b.model.A.numNonzeros();
  });

  for (const Instance& inst : gInstances)
    for (const char* solver : kSolvers)
      benchmark::RegisterBenchmark(("netlib/" + inst.name + "/" + solver).c_str(), solveBenchmark,
                                   &inst, std::string(solver))
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond)
          ->MinTime(0.3);

  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  writeSummary(csvPath);
  return 0;
}
