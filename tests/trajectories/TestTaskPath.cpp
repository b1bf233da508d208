// TaskPath: circle geometry (radius, centre, plane, period, direction, start point rule with the
// normal along x), the line's rest-to-rest time law, the file path, spec parsing and its errors.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "trajectories/TaskPath.h"

namespace {

using trajectories::CirclePath;
using trajectories::parseTaskPath;
using trajectories::SampledPath;
using trajectories::TaskPath;

const double kPi = std::acos(-1.0);

std::string errorOf(const std::string& spec) {
  try {
    parseTaskPath(spec);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

// p, ṗ, p̈ against central differences over a range of times.
void checkDerivatives(const TaskPath& path, double t0, double t1) {
  const double h = 1e-5;
  Eigen::Vector3d p, v, a, pp, pm, vp, vm;
  for (double t = t0; t <= t1; t += (t1 - t0) / 97) {
    path.evaluate(t, &p, &v, &a);
    path.evaluate(t + h, &pp, &vp);
    path.evaluate(t - h, &pm, &vm);
    EXPECT_LT((v - (pp - pm) / (2 * h)).norm(), 1e-8 * (1 + v.norm())) << t;
    EXPECT_LT((a - (vp - vm) / (2 * h)).norm(), 1e-7 * (1 + a.norm())) << t;
  }
}

TEST(CirclePath, GeometryOfAGeneralCircle) {
  const Eigen::Vector3d c(0.4, -0.1, 0.3), nRaw(1.0, 2.0, 2.0);
  const Eigen::Vector3d n = nRaw / 3.0;
  const auto path = parseTaskPath("circle:0.4,-0.1,0.3,0.15,1,2,2,4");
  const auto& circle = dynamic_cast<const CirclePath&>(*path);
  EXPECT_LT((circle.normal() - n).norm(), 1e-16);
  EXPECT_EQ(circle.period(), 4.0);
  EXPECT_EQ(path->describe(), "--path circle:0.4,-0.1,0.3,0.15,1,2,2,4");
  Eigen::Vector3d p, v, a;
  for (double t = -1.0; t < 5.0; t += 0.0731) {
    path->evaluate(t, &p, &v, &a);
    EXPECT_NEAR((p - c).norm(), 0.15, 1e-15);          // radius about the centre
    EXPECT_NEAR((p - c).dot(n), 0.0, 1e-15);           // in the plane
    EXPECT_NEAR(v.norm(), 2 * kPi * 0.15 / 4.0, 1e-15);  // constant speed, one turn per period
    EXPECT_GT((p - c).cross(v).dot(n), 0.0);           // counter-clockwise about n
    EXPECT_LT((a + (2 * kPi / 4) * (2 * kPi / 4) * (p - c)).norm(), 1e-14);
  }
  // One period returns to the start; a quarter period turns by 90° about n.
  EXPECT_LT((path->position(4.0) - path->position(0.0)).norm(), 1e-15);
  const Eigen::Vector3d r0 = path->position(0.0) - c, r1 = path->position(1.0) - c;
  EXPECT_NEAR(r0.dot(r1), 0.0, 1e-15);
  EXPECT_LT((n.cross(r0) - r1).norm(), 1e-15);
  // Start: centre + R·e, e = x projected onto the plane and normalised.
  const Eigen::Vector3d e = (Eigen::Vector3d::UnitX() - n.x() * n).normalized();
  EXPECT_LT((path->position(0.0) - (c + 0.15 * e)).norm(), 1e-16);
  checkDerivatives(*path, -1.0, 5.0);
}

TEST(CirclePath, DefaultsAreTheHorizontalCircleOfPeriodTwoPi) {
  const auto path = parseTaskPath("circle:1,0,0,0.5");
  EXPECT_LT((path->position(0.0) - Eigen::Vector3d(1.5, 0, 0)).norm(), 1e-16);
  EXPECT_LT((path->position(kPi / 2) - Eigen::Vector3d(1.0, 0.5, 0)).norm(), 1e-15);  // +y: CCW
  EXPECT_LT((path->position(2 * kPi) - Eigen::Vector3d(1.5, 0, 0)).norm(), 1e-15);
  for (double t = 0; t < 7; t += 0.1) EXPECT_EQ(path->position(t)[2], 0.0);
  // A normal given as (0, 0, −3): normalised, and now clockwise seen from +z.
  const auto down = parseTaskPath("circle:1,0,0,0.5,0,0,-3");
  EXPECT_LT((down->position(kPi / 2) - Eigen::Vector3d(1.0, -0.5, 0)).norm(), 1e-15);
}

TEST(CirclePath, NormalAlongXStartsAlongY) {
  for (const char* spec : {"circle:0,0,1,0.2,1,0,0", "circle:0,0,1,0.2,-2,0,0"}) {
    const auto path = parseTaskPath(spec);
    const auto& circle = dynamic_cast<const CirclePath&>(*path);
    EXPECT_LT((circle.startDirection() - Eigen::Vector3d::UnitY()).norm(), 1e-16) << spec;
    EXPECT_LT((path->position(0.0) - Eigen::Vector3d(0, 0.2, 1)).norm(), 1e-16);
    Eigen::Vector3d p, v;
    path->evaluate(0.3, &p, &v);
    EXPECT_NEAR(p[0], 0.0, 1e-17);  // in the y–z plane
    EXPECT_GT((p - Eigen::Vector3d(0, 0, 1)).cross(v).dot(circle.normal()), 0.0);
  }
  // Normal along y: x still lies in the plane and is the start direction.
  const auto alongY = parseTaskPath("circle:0,0,0,1,0,1,0");
  const auto& c = dynamic_cast<const CirclePath&>(*alongY);
  EXPECT_LT((c.startDirection() - Eigen::Vector3d::UnitX()).norm(), 1e-16);
}

TEST(LinePath, RestToRestQuintic) {
  const auto path = parseTaskPath("line:0.1,0.2,0.3,0.5,-0.2,0.3,2");
  const Eigen::Vector3d p0(0.1, 0.2, 0.3), p1(0.5, -0.2, 0.3);
  Eigen::Vector3d p, v, a;
  for (double t : {-1.0, 0.0}) {
    path->evaluate(t, &p, &v, &a);
    EXPECT_EQ(p, p0);
    EXPECT_EQ(v, Eigen::Vector3d::Zero());
    EXPECT_EQ(a, Eigen::Vector3d::Zero());
  }
  for (double t : {2.0, 2.5, 100.0}) {
    path->evaluate(t, &p, &v, &a);
    EXPECT_LT((p - p1).norm(), 1e-16);
    EXPECT_EQ(v, Eigen::Vector3d::Zero());
    EXPECT_EQ(a, Eigen::Vector3d::Zero());
  }
  // Symmetric time law: half way at T/2, at peak speed 15/8 |Δ|/T, on the segment throughout.
  path->evaluate(1.0, &p, &v, &a);
  EXPECT_LT((p - 0.5 * (p0 + p1)).norm(), 1e-16);
  EXPECT_NEAR(v.norm(), 15.0 / 8.0 * (p1 - p0).norm() / 2.0, 1e-15);
  EXPECT_LT(a.norm(), 1e-15);
  for (double t = 0.0; t <= 2.0; t += 0.01) {
    path->evaluate(t, &p, &v);
    EXPECT_LT((p - p0).cross(p1 - p0).norm(), 1e-15);
    EXPECT_GE(v.dot(p1 - p0), 0.0);  // never backwards
  }
  // Velocity and acceleration vanish continuously at the ends (no jump entering the hold).
  path->evaluate(1e-4, &p, &v, &a);
  EXPECT_LT(v.norm(), 1e-6);
  EXPECT_LT(a.norm(), 1e-2);
  path->evaluate(2.0 - 1e-4, &p, &v, &a);
  EXPECT_LT(v.norm(), 1e-6);
  EXPECT_LT(a.norm(), 1e-2);
  checkDerivatives(*path, 0.01, 1.99);
}

TEST(SampledPath, SplineThroughTheFileHeldAtBothEnds) {
  const std::string path = std::string(LPCTL_BINARY_DIR) + "/task-path-test.csv";
  {
    std::ofstream f(path);
    f << "t,x,y,z\n0.5,0,0,0\n1,1,1,2\n1.5,2,4,4\n2,3,9,6\n";  // x = 2(t − .5), y = x², z = 2x
  }
  const auto p = parseTaskPath(path);
  EXPECT_EQ(p->describe(), path);
  Eigen::Vector3d x, v, a;
  for (double t = 0.5; t <= 2.0; t += 0.01) {
    p->evaluate(t, &x, &v, &a);
    const double s = 2 * (t - 0.5);
    EXPECT_LT((x - Eigen::Vector3d(s, s * s, 2 * s)).norm(), 1e-13) << t;
    EXPECT_LT((v - Eigen::Vector3d(2, 4 * s, 4)).norm(), 1e-12) << t;
    EXPECT_LT((a - Eigen::Vector3d(0, 8, 0)).norm(), 1e-11) << t;
  }
  p->evaluate(0.0, &x, &v, &a);
  EXPECT_EQ(x, Eigen::Vector3d::Zero());
  EXPECT_EQ(v, Eigen::Vector3d::Zero());
  p->evaluate(9.0, &x, &v, &a);
  EXPECT_EQ(x, Eigen::Vector3d(3, 9, 6));
  EXPECT_EQ(a, Eigen::Vector3d::Zero());
  {
    std::ofstream f(path);
    f << "t,x,y\n0,0,0\n";
  }
  const std::string m = errorOf(path);
  EXPECT_EQ(m.rfind(path + ":1: header \"t,x,y\"", 0), 0u) << m;
  EXPECT_NE(m.find("expected \"t,x,y,z\""), std::string::npos) << m;
  std::remove(path.c_str());
  EXPECT_NE(errorOf(path).find("cannot open the file"), std::string::npos);
  // One row: a point held.
  std::istringstream one("t,x,y,z\n3,1,2,3\n");
  const SampledPath held = SampledPath::fromStream(one, "one.csv");
  held.evaluate(0.0, &x, &v, &a);
  EXPECT_EQ(x, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(v, Eigen::Vector3d::Zero());
}

TEST(TaskPath, SpecErrorsNameTheSpecAndWhatWasExpected) {
  struct Case {
    const char* spec;
    const char* detail;
  };
  const Case cases[] = {
      {"circle:1,0,0,-0.5", "radius must be > 0 m, got -0.5"},
      {"circle:1,0,0,0", "radius must be > 0 m, got 0"},
      {"circle:1,0,0,0.5,0,0,0", "the normal must not be zero"},
      {"circle:1,0,0,0.5,0,0,1,0", "period must be > 0 s, got 0"},
      {"circle:1,0,0,0.5,0,0,1,-2", "period must be > 0 s"},
      {"circle:1,0,0", "3 numbers, expected 4, 7 or 8"},
      {"circle:1,0,0,0.5,0,1", "6 numbers, expected 4, 7 or 8"},
      {"circle:1,0,0,0.5,0,0,1,2,3", "9 numbers"},
      {"circle:1,0,zero,0.5", "field 3 \"zero\" is not a number"},
      {"circle:1,0,0,0.5,", "field 5 \"\" is not a number"},
      {"circle:", "field 1 \"\" is not a number"},
      {"circle:1,0,0,inf", "field 4 \"inf\" is not finite"},
      {"circle:1,0,0,0.5 ", "field 4 \"0.5 \" is not a number"},
      {"line:0,0,0,1,1,1", "6 numbers, expected 7"},
      {"line:0,0,0,1,1,1,0", "duration T must be > 0 s, got 0"},
      {"line:0,0,0,1,1,nan,1", "field 6 \"nan\" is not finite"},
      {"spiral:1,2,3", "unknown path, expected circle:"},
      {"circle", "unknown path"},
      {"", "unknown path"},
  };
  for (const Case& c : cases) {
    const std::string m = errorOf(c.spec);
    EXPECT_EQ(m.rfind(std::string("--path ") + c.spec + ": ", 0), 0u) << m;
    EXPECT_NE(m.find(c.detail), std::string::npos) << c.spec << " -> " << m;
  }
}

}  // namespace
