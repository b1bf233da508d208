// Regression bounds of the controller issue (issue 4), computed from the CSV the real `lpctl`
// binary writes: each experiment is run once (cached per test process) into a temporary folder,
// with the default in-house solver and the scenario defaults (dt = 1 ms, t from 0 to 2π s, start
// on the reference). The bounds are the issue's, tightened where our measurements allow (the
// measured value is given in each comment); never looser.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "TestCsv.h"

namespace {

namespace fs = std::filesystem;
using lpctl_test::Csv;
using lpctl_test::readRunCsv;

constexpr double kDt = 1e-3;  // s, the scenarios' default sample time


// A per-process temporary folder, removed when the test process ends.
struct WorkDir {
  fs::path path;
  WorkDir() : path(fs::temp_directory_path() / ("lpctl_regression_" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~WorkDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

fs::path workDir() {
  static const WorkDir dir;
  return dir.path;
}

// Runs `lpctl <args> --out DIR --name NAME` once per process and returns its CSV.
const Csv& run(const std::string& name, const std::string& args) {
  static std::map<std::string, Csv> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  const fs::path log = workDir() / (name + ".log");
  const std::string cmd = std::string(LPCTL_BINARY_DIR) + "/app/lpctl " + args + " --out " +
                          workDir().string() + " --name " + name + " > " + log.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    std::ifstream l(log);
    std::stringstream s;
    s << l.rdbuf();
    throw std::runtime_error("`" + cmd + "` failed (" + std::to_string(rc) + "): " + s.str());
  }
  Csv csv = readRunCsv(workDir() / (name + ".csv"));
  fs::remove(workDir() / (name + ".csv"));  // the chain's CSV is large; keep the folder small
  return cache.emplace(name, std::move(csv)).first->second;
}

double maxAbsDiff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) m = std::max(m, std::abs(a[k] - b[k]));
  return m;
}

double maxAbs(const std::vector<double>& a) {
  double m = 0.0;
  for (double v : a) m = std::max(m, std::abs(v));
  return m;
}

// ∑ |u_k| dt over the applied inputs (every row but the last, whose input is never applied).
double effort(const std::vector<double>& u) {
  double s = 0.0;
  for (std::size_t k = 0; k + 1 < u.size(); ++k) s += std::abs(u[k]) * kDt;
  return s;
}

int countAtBound(const std::vector<double>& u, double umax) {
  int c = 0;
  for (double v : u) c += std::abs(v) >= umax - 1e-9 ? 1 : 0;
  return c;
}

void expectEveryLpOptimal(const Csv& c, const std::string& what) {
  ASSERT_EQ(c.lpStatus.size(), c.rows()) << what;
  int bad = 0;
  for (const auto& s : c.lpStatus) bad += s == "optimal" ? 0 : 1;
  EXPECT_EQ(bad, 0) << what << ": samples whose LP did not end optimal";
}

void expectFormulationsAgree(const Csv& standard, const Csv& compact, int numInputs,
                             const std::string& what) {
  ASSERT_EQ(standard.rows(), compact.rows()) << what;
  for (int j = 1; j <= numInputs; ++j) {
    const std::string u = "u" + std::to_string(j);
    EXPECT_LE(maxAbsDiff(standard[u], compact[u]), 1e-9) << what << " " << u;
  }
}

const Csv& mass(double umax, const std::string& form) {
  std::ostringstream name, args;
  name << "mass_" << (umax == 10 ? "10" : "4_5") << "_" << form;
  args << "mass --umax " << umax << " --formulation " << form;
  return run(name.str(), args.str());
}

const Csv& massLqr(double umax) {
  std::ostringstream name, args;
  name << "mass_lqr_" << (umax == 10 ? "10" : "4_5");
  args << "mass-lqr --umax " << umax;
  return run(name.str(), args.str());
}

std::vector<double> positionError(const Csv& c) {
  std::vector<double> e(c.rows());
  for (std::size_t k = 0; k < c.rows(); ++k) e[k] = c["x1"][k] - 5.0 * std::sin(c["t"][k]);
  return e;
}

TEST(Regression, MassAtTenNewtonsTracksWithoutSaturating) {
  const Csv& c = mass(10, "compact");
  expectEveryLpOptimal(c, "mass 10");
  std::vector<double> ev(c.rows());
  for (std::size_t k = 0; k < c.rows(); ++k) ev[k] = c["x2"][k] - 5.0 * std::cos(c["t"][k]);
  // Issue: 0.011 m, 0.0055 m/s, 5.01 N. Measured 0.0100 m, 0.0050 m/s, 5.000 N (the one-sample
  // lag of comparing with x_d(k): about |ẋ_d| dt and |ẍ_d| dt).
  EXPECT_LE(maxAbs(positionError(c)), 0.0101);  // m
  EXPECT_LE(maxAbs(ev), 0.00505);               // m/s
  EXPECT_LE(maxAbs(c["u1"]), 5.001);            // N
  EXPECT_EQ(countAtBound(c["u1"], 10.0), 0);
}

TEST(Regression, MassAtFourAndAHalfNewtonsSaturates) {
  const Csv& c = mass(4.5, "compact");
  expectEveryLpOptimal(c, "mass 4.5");
  EXPECT_LE(maxAbs(c["u1"]), 4.5 + 1e-9);  // N
  // A substantial share of the samples sits on the bound (measured 43.4 %).
  EXPECT_GE(countAtBound(c["u1"], 4.5), static_cast<int>(c.rows() * 4 / 10));
  // Issue: between 0.2 and 0.3 m. Measured 0.2397 m.
  const double e = maxAbs(positionError(c));  // m
  EXPECT_GE(e, 0.235);
  EXPECT_LE(e, 0.245);
}

// Measured (LP vs LQR): u_max = 10: 0.0100 vs 0.475 m, 20.0 vs 21.2 N·s; u_max = 4.5: 0.240 vs
// 1.29 m, 20.0 vs 23.8 N·s.
TEST(Regression, LpBeatsLqrOnErrorAndEffort) {
  for (double umax : {10.0, 4.5}) {
    const Csv& lpRun = mass(umax, "compact");
    const Csv& lqr = massLqr(umax);
    EXPECT_LT(maxAbs(positionError(lpRun)), maxAbs(positionError(lqr))) << "umax " << umax;
    EXPECT_LT(effort(lpRun["u1"]), effort(lqr["u1"])) << "umax " << umax;
  }
}

TEST(Regression, MassFormulationsAgree) {
  for (double umax : {10.0, 4.5}) {
    expectEveryLpOptimal(mass(umax, "standard"), "mass standard");
    expectFormulationsAgree(mass(umax, "standard"), mass(umax, "compact"), 1,
                            "mass umax " + std::to_string(umax));
  }
}

const Csv& chain(const std::string& form, double umax) {
  return run("chain_400_" + form + (umax == 10 ? "_10" : "_4"),
             "chain --order 400 --umax " + std::to_string(umax) + " --formulation " + form);
}

TEST(Regression, ChainOfOrder400KeepsTheFirstStateOnTheReference) {
  for (double umax : {10.0, 4.0}) {
    const Csv& c = chain("compact", umax);
    expectEveryLpOptimal(c, "chain");
    // Issue: 1e-9. Measured 5.2e-14 at both bounds (x1 stays on its Taylor polynomial).
    EXPECT_LE(maxAbs(positionError(c)), 1e-12) << "umax " << umax;  // state units
    EXPECT_LE(maxAbs(c["u1"]), umax + 1e-9);
    double worst = 0.0;
    for (int i = 1; i <= 400; ++i) worst = std::max(worst, maxAbs(c["x" + std::to_string(i)]));
    EXPECT_LE(worst, 1e6) << "every state within its bounds ±1e6";
  }
  // In the same test: CTest runs every test in its own process, so the cached runs are shared
  // only within one test, and the chain runs are the expensive ones.
  const Csv& s = chain("standard", 10);
  expectEveryLpOptimal(s, "chain standard");
  expectFormulationsAgree(s, chain("compact", 10), 1, "chain 400");
}

const Csv& arm(const std::string& form) { return run("arm_" + form, "arm-circle --formulation " + form); }

double maxEndEffectorError(const Csv& c) {
  double m = 0.0;
  for (std::size_t k = 0; k < c.rows(); ++k)
    m = std::max(m, std::hypot(c["ee_x"][k] - c["ee_x_ref"][k], c["ee_y"][k] - c["ee_y_ref"][k]));
  return m;
}

TEST(Regression, ArmFollowsTheCircle) {
  const Csv& c = arm("compact");
  expectEveryLpOptimal(c, "arm");
  // Issue: 7.0e-4 m (the report states 6e-4). Measured 6.66e-4 m.
  EXPECT_LE(maxEndEffectorError(c), 6.8e-4);  // m
  EXPECT_LE(std::max(maxAbs(c["u1"]), maxAbs(c["u2"])), 50.0 + 1e-9);  // N·m
  expectEveryLpOptimal(arm("standard"), "arm standard");
  expectFormulationsAgree(arm("standard"), c, 2, "arm");
}

}  // namespace
