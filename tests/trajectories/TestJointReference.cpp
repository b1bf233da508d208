// JointReference from CSV: the spline between rows, holds before the first and after the last
// row, given velocities, one row; every bad-input case names the file and the line.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "trajectories/CubicSpline.h"
#include "trajectories/JointReference.h"

namespace {

using trajectories::CubicSpline;
using trajectories::JointReference;

JointReference fromText(const std::string& text, int n) {
  std::istringstream in(text);
  return JointReference::fromStream(in, "ref.csv", n);
}

std::string errorOf(const std::string& text, int n) {
  try {
    fromText(text, n);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(JointReference, SplineBetweenRowsAndHoldsOutside) {
  // First row at t = 0.5 > 0: held at rest before it; uneven spacing; CRLF and spaces.
  const JointReference ref =
      fromText("\xEF\xBB\xBFt,q1,q2\r\n0.5, 0.1, -0.2\r\n0.7,0.3,0.0\r\n\r\n1.5,0.2,0.4\r\n2.0,-0.1,0.1\r\n", 2);
  EXPECT_EQ(ref.size(), 4);
  EXPECT_FALSE(ref.hasVelocities());
  EXPECT_EQ(ref.startTime(), 0.5);
  EXPECT_EQ(ref.endTime(), 2.0);
  Eigen::MatrixXd y(4, 2);
  y << 0.1, -0.2, 0.3, 0.0, 0.2, 0.4, -0.1, 0.1;
  const CubicSpline s({0.5, 0.7, 1.5, 2.0}, y);
  Eigen::VectorXd x, q, qd, qdd, acc;
  for (double t = 0.5; t <= 2.0; t += 0.01) {
    ref.evaluate(t, &x);
    s.evaluate(t, &q, &qd, &qdd);
    EXPECT_EQ(x.head(2), q);
    EXPECT_EQ(x.tail(2), qd);
    ref.jointAcceleration(t, &acc);
    EXPECT_EQ(acc, qdd);
  }
  ref.evaluate(0.7, &x);
  EXPECT_EQ(x.head(2), Eigen::Vector2d(0.3, 0.0));  // the rows themselves
  for (double t : {-1.0, 0.0, 0.49}) {
    ref.evaluate(t, &x);
    EXPECT_EQ(x, Eigen::Vector4d(0.1, -0.2, 0.0, 0.0)) << t;
    ref.jointAcceleration(t, &acc);
    EXPECT_EQ(acc, Eigen::Vector2d::Zero());
  }
  for (double t : {2.0 + 1e-12, 3.0, 100.0}) {
    ref.evaluate(t, &x);
    EXPECT_EQ(x, Eigen::Vector4d(-0.1, 0.1, 0.0, 0.0)) << t;
  }
}

TEST(JointReference, GivenVelocitiesAreSplinedSeparately) {
  const JointReference ref = fromText(
      "t,q1,qd1\n0,0,0\n1,1,2\n2,4,4\n3,9,6\n", 1);  // q = t², qd = 2t: consistent data
  EXPECT_TRUE(ref.hasVelocities());
  Eigen::VectorXd x, acc;
  for (double t = 0.0; t <= 3.0; t += 0.05) {
    ref.evaluate(t, &x);
    EXPECT_NEAR(x[0], t * t, 1e-13);
    EXPECT_NEAR(x[1], 2 * t, 1e-13);
    ref.jointAcceleration(t, &acc);
    EXPECT_NEAR(acc[0], 2.0, 1e-12);
  }
  // Inconsistent qd is taken as given, not replaced by dq/dt.
  const JointReference odd = fromText("t,q1,qd1\n0,0,5\n1,1,5\n", 1);
  odd.evaluate(0.5, &x);
  EXPECT_DOUBLE_EQ(x[0], 0.5);
  EXPECT_DOUBLE_EQ(x[1], 5.0);
}

TEST(JointReference, OneRowIsAPostureHeldAtRest) {
  const JointReference ref = fromText("t,q1,q2,qd1,qd2\n0.3,1.5,-0.5,0,0\n", 2);
  Eigen::VectorXd x;
  for (double t : {0.0, 0.3, 5.0}) {
    ref.evaluate(t, &x);
    EXPECT_EQ(x, Eigen::Vector4d(1.5, -0.5, 0.0, 0.0));
  }
  const std::string m = errorOf("t,q1,q2,qd1,qd2\n0.3,1.5,-0.5,0,0.1\n", 2);
  EXPECT_EQ(m.rfind("ref.csv:2: a single row", 0), 0u) << m;
  // The same without a file: the default reference, regulation to the initial posture.
  const JointReference held = JointReference::hold(Eigen::Vector3d(0.1, -0.2, 0.3));
  EXPECT_EQ(held.size(), 6);
  Eigen::VectorXd acc;
  for (double t : {-1.0, 0.0, 7.5}) {
    held.evaluate(t, &x);
    EXPECT_EQ(x, (Eigen::VectorXd(6) << 0.1, -0.2, 0.3, 0, 0, 0).finished());
    held.jointAcceleration(t, &acc);
    EXPECT_EQ(acc, Eigen::Vector3d::Zero());
  }
  EXPECT_THROW(JointReference::hold(Eigen::VectorXd()), std::invalid_argument);
  EXPECT_THROW(JointReference::hold(Eigen::Vector2d(0, NAN)), std::invalid_argument);
}

TEST(JointReference, BadInputNamesFileAndLine) {
  struct Case {
    const char* text;
    const char* prefix;  // the message must start with this
    const char* detail;  // and contain this
  };
  const Case cases[] = {
      {"", "ref.csv:1: empty file", "t,q1,q2"},
      {"t,q1\n0,1\n", "ref.csv:1: header \"t,q1\" (2 columns)", "expected \"t,q1,q2\" or \"t,q1,q2,qd1,qd2\""},
      {"t,q1,q3\n0,1,2\n", "ref.csv:1: header", "expected \"t,q1,q2\""},
      {"time,q1,q2\n0,1,2\n", "ref.csv:1: header", "t,q1,q2"},
      {"t,q1,q2,qd1\n0,1,2,3\n", "ref.csv:1: header", "(4 columns)"},
      {"t,q1,q2\n0,1,2\n1,2\n", "ref.csv:3: 2 cells, expected 3", "t,q1,q2"},
      {"t,q1,q2\n0,1,2\n1,2,3,4\n", "ref.csv:3: 4 cells, expected 3", ""},
      {"t,q1,q2\n0,1,abc\n", "ref.csv:2: column q2: \"abc\" is not a number", ""},
      {"t,q1,q2\n0,1.5x,2\n", "ref.csv:2: column q1: \"1.5x\" is not a number", ""},
      {"t,q1,q2\n0,,2\n", "ref.csv:2: column q1: \"\" is not a number", ""},
      {"t,q1,q2\n0,1,2\n1,inf,2\n", "ref.csv:3: column q1: \"inf\" is not finite", ""},
      {"t,q1,q2\nnan,1,2\n", "ref.csv:2: column t: \"nan\" is not finite", ""},
      {"t,q1,q2\n0,1,1e999\n", "ref.csv:2: column q2: \"1e999\" is not finite", ""},
      {"t,q1,q2\n0,1,2\n1,1,2\n1,1,2\n", "ref.csv:4: time t=1 s is not after the previous row's t=1 s (line 3)", "strictly increasing"},
      {"t,q1,q2\n0,1,2\n\n-1,1,2\n", "ref.csv:4: time t=-1 s", "(line 2)"},
      {"t,q1,q2\n", "ref.csv:1: no data rows", "at least one row"},
      {"t,q1,q2\n\n\n", "ref.csv:3: no data rows", ""},
  };
  for (const Case& c : cases) {
    const std::string m = errorOf(c.text, 2);
    EXPECT_EQ(m.rfind(c.prefix, 0), 0u) << "input:\n" << c.text << "\nmessage: " << m;
    EXPECT_NE(m.find(c.detail), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;  // one line
  }
}

TEST(JointReference, ReadsFilesAndReportsAMissingOne) {
  const std::string path = std::string(LPCTL_BINARY_DIR) + "/joint-reference-test.csv";
  {
    std::ofstream f(path);
    f << "t,q1\n0,1\n2,3\n";
  }
  const JointReference ref = JointReference::fromFile(path, 1);
  Eigen::VectorXd x;
  ref.evaluate(1.0, &x);
  EXPECT_NEAR(x[0], 2.0, 1e-15);
  EXPECT_NEAR(x[1], 1.0, 1e-15);
  {
    std::ofstream f(path);
    f << "t,q1\n0,1\n2,x\n";
  }
  try {
    JointReference::fromFile(path, 1);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ":3: column q1", 0), 0u) << e.what();
  }
  std::remove(path.c_str());
  try {
    JointReference::fromFile(path, 1);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": cannot open the file", 0), 0u) << e.what();
  }
  EXPECT_THROW(JointReference::fromFile(path, 0), std::invalid_argument);
}

}  // namespace
