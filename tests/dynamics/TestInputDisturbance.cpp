// InputDisturbance: the SPEC parser (every accepted form, every rejection with a message naming
// the input and the accepted forms) and the signal's values, edges and reproducibility.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "dynamics/CounterGaussian.h"
#include "dynamics/InputDisturbance.h"

namespace {

using dynamics::DisturbanceKind;
using dynamics::InputDisturbance;
using dynamics::parseInputDisturbance;

std::string parseError(const std::string& spec, int numInputs) {
  try {
    parseInputDisturbance(spec, numInputs, 1, "--disturbance");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no std::invalid_argument thrown>";
}

TEST(InputDisturbance, ParsesEveryKindWithOneValueForAllInputs) {
  const InputDisturbance none = parseInputDisturbance("none", 2);
  EXPECT_EQ(none.kind(), DisturbanceKind::kNone);
  EXPECT_EQ(none.numChannels(), 0);
  EXPECT_TRUE(none.isZero());

  const InputDisturbance c = parseInputDisturbance("const:-1.5", 2);
  EXPECT_EQ(c.kind(), DisturbanceKind::kConstant);
  ASSERT_EQ(c.numChannels(), 2);
  EXPECT_EQ(c.valueAt(0, 0, 0.0), -1.5);
  EXPECT_EQ(c.valueAt(1, 99, 7.0), -1.5);

  const InputDisturbance s = parseInputDisturbance("step:0.25:3", 1);
  EXPECT_EQ(s.kind(), DisturbanceKind::kStep);
  EXPECT_EQ(s.valueAt(0, 0, 0.2499), 0.0);
  EXPECT_EQ(s.valueAt(0, 0, 0.25), 3.0);  // right-continuous: V from T on
  EXPECT_EQ(s.valueAt(0, 0, 10.0), 3.0);

  const InputDisturbance w = parseInputDisturbance("sin:0.5:3", 2);
  EXPECT_EQ(w.kind(), DisturbanceKind::kSine);
  EXPECT_EQ(w.valueAt(1, 0, 0.7), 0.5 * std::sin(3 * 0.7));
  EXPECT_EQ(w.heldValue(0, 0, 0.7), 0.0);
  EXPECT_EQ(w.amplitude(1), 0.5);
  EXPECT_EQ(w.omega(1), 3.0);

  const InputDisturbance r = parseInputDisturbance("random:0.2", 1, 42);
  EXPECT_EQ(r.kind(), DisturbanceKind::kRandom);
  EXPECT_EQ(r.seed(), 42u);
  EXPECT_EQ(r.valueAt(0, 17, 0.0),
            0.2 * dynamics::counterGaussian(42, dynamics::kDisturbanceStream, 17, 0));
}

TEST(InputDisturbance, ParsesOneValuePerInput) {
  const InputDisturbance c = parseInputDisturbance("const:1,-0.5", 2);
  EXPECT_EQ(c.valueAt(0, 0, 0.0), 1.0);
  EXPECT_EQ(c.valueAt(1, 0, 0.0), -0.5);

  const InputDisturbance s = parseInputDisturbance("step:0.1,0.2:2", 2);  // T per input, V shared
  EXPECT_EQ(s.valueAt(0, 0, 0.15), 2.0);
  EXPECT_EQ(s.valueAt(1, 0, 0.15), 0.0);

  const InputDisturbance w = parseInputDisturbance("sin:1,2:3,4", 2);
  EXPECT_EQ(w.valueAt(0, 0, 0.3), 1 * std::sin(3 * 0.3));
  EXPECT_EQ(w.valueAt(1, 0, 0.3), 2 * std::sin(4 * 0.3));

  const InputDisturbance r = parseInputDisturbance("random:0,1", 2, 3);
  EXPECT_EQ(r.valueAt(0, 5, 0.0), 0.0);
  EXPECT_NE(r.valueAt(1, 5, 0.0), 0.0);
}

TEST(InputDisturbance, CanonicalTextReadsBackToTheSameSignal) {
  for (const char* spec : {"none", "const:1,-0.5", "step:0.1,0.2:2,2", "sin:0.5,0.5:3,3",
                           "random:0.25,1"}) {
    const InputDisturbance d = parseInputDisturbance(spec, 2, 9);
    const InputDisturbance back = parseInputDisturbance(d.toString(), 2, 9);
    EXPECT_EQ(back.toString(), d.toString()) << spec;
    for (int k = 0; k < 5; ++k) {
      for (int i = 0; i < d.numChannels(); ++i) {
        EXPECT_EQ(back.valueAt(i, k, 0.05 * k), d.valueAt(i, k, 0.05 * k)) << spec;
      }
    }
  }
  EXPECT_EQ(parseInputDisturbance("sin:0.5:3", 1).toString(), "sin:0.5:3");
}

TEST(InputDisturbance, RejectsBadSpecsNamingTheInputAndTheAcceptedForms) {
  const std::string forms =
      "expected none, const:V, step:T:V, sin:A:OMEGA or random:STD, each number one value for "
      "every input or a comma list of 2 (one per input)";
  struct Case {
    const char* spec;
    const char* reason;
  };
  for (const Case& c : {
           Case{"", "unknown kind ''"},
           Case{"constant:1", "unknown kind 'constant'"},
           Case{"const", "const takes 1 field after the kind, got 0"},
           Case{"const:1:2", "const takes 1 field after the kind, got 2"},
           Case{"sin:1", "sin takes 2 fields after the kind, got 1"},
           Case{"step:1:2:3", "step takes 2 fields after the kind, got 3"},
           Case{"none:1", "none takes 0 fields after the kind, got 1"},
           Case{"const:1,2,3", "V has 3 entries"},
           Case{"sin:1,2,3:4", "A has 3 entries"},
           Case{"const:0x10", "V entry '0x10' is not a finite decimal number"},
           Case{"const:inf", "V entry 'inf' is not a finite decimal number"},
           Case{"const:nan", "V entry 'nan' is not a finite decimal number"},
           Case{"const:1e999", "V entry '1e999' is not a finite decimal number"},
           Case{"const: 1", "V entry ' 1' is not a finite decimal number"},
           Case{"const:", "V entry '' is not a finite decimal number"},
           Case{"const:1,", "V entry '' is not a finite decimal number"},
           Case{"step:x:1", "T entry 'x' is not a finite decimal number"},
           Case{"sin:1:abc", "OMEGA entry 'abc' is not a finite decimal number"},
           Case{"random:-0.1", "STD entry -0.1 must be >= 0"},
       }) {
    EXPECT_EQ(parseError(c.spec, 2),
              std::string("--disturbance '") + c.spec + "': " + c.reason + "; " + forms);
  }
  EXPECT_NE(parseError("const:1", 0).find("the plant has no inputs"), std::string::npos);
}

TEST(InputDisturbance, FactoriesRejectNonFiniteOrMismatchedParameters) {
  EXPECT_THROW(InputDisturbance::constant(Eigen::VectorXd()), std::invalid_argument);
  EXPECT_THROW(InputDisturbance::constant(Eigen::VectorXd::Constant(1, NAN)),
               std::invalid_argument);
  EXPECT_THROW(InputDisturbance::step(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(2)),
               std::invalid_argument);
  EXPECT_THROW(InputDisturbance::sine(Eigen::VectorXd::Ones(1), Eigen::VectorXd::Constant(1, INFINITY)),
               std::invalid_argument);
  EXPECT_THROW(InputDisturbance::random(Eigen::VectorXd::Constant(1, -1.0), 1),
               std::invalid_argument);
}

TEST(InputDisturbance, ZeroMagnitudesAreZero) {
  EXPECT_TRUE(parseInputDisturbance("const:0", 2).isZero());
  EXPECT_TRUE(parseInputDisturbance("step:1:0", 1).isZero());
  EXPECT_TRUE(parseInputDisturbance("sin:0:5", 1).isZero());
  EXPECT_TRUE(parseInputDisturbance("random:0", 1).isZero());
  EXPECT_FALSE(parseInputDisturbance("const:0,1e-300", 2).isZero());
  EXPECT_FALSE(parseInputDisturbance("sin:1:0", 1).isZero());  // A sin(0) = 0, but not declared so
}

TEST(InputDisturbance, StepEdgesInsideAnIntervalAreFoundInOrder) {
  const InputDisturbance s = parseInputDisturbance("step:0.3,0.1:1", 2);
  EXPECT_EQ(s.nextEdge(0.0, 1.0), 0.1);
  EXPECT_EQ(s.nextEdge(0.1, 1.0), 0.3);  // strictly after t0
  EXPECT_EQ(s.nextEdge(0.3, 1.0), 1.0);
  EXPECT_EQ(s.nextEdge(0.0, 0.1), 0.1);  // an edge at t1 is the next sample's start
  EXPECT_EQ(parseInputDisturbance("sin:1:1", 2).nextEdge(0.0, 0.5), 0.5);
}

TEST(InputDisturbance, RandomIsPiecewiseConstantAndReproducibleFromTheSeed) {
  const InputDisturbance a = parseInputDisturbance("random:0.5", 2, 11);
  const InputDisturbance b = parseInputDisturbance("random:0.5", 2, 11);
  const InputDisturbance c = parseInputDisturbance("random:0.5", 2, 12);
  int differ = 0;
  for (int k = 0; k < 100; ++k) {
    EXPECT_EQ(a.valueAt(0, k, 0.0), a.valueAt(0, k, 123.0));  // constant over the sample
    EXPECT_EQ(a.valueAt(0, k, 0.0), b.valueAt(0, k, 0.0));
    EXPECT_NE(a.valueAt(0, k, 0.0), a.valueAt(1, k, 0.0));  // channels independent
    differ += a.valueAt(0, k, 0.0) != c.valueAt(0, k, 0.0);
  }
  EXPECT_EQ(differ, 100);
}

TEST(InputDisturbance, ValuesAtFillsEveryInputAndZerosForNone) {
  Eigen::VectorXd d;
  InputDisturbance().valuesAt(3, 0.5, 2, &d);
  EXPECT_EQ(d, Eigen::VectorXd::Zero(2));
  parseInputDisturbance("const:1,2", 2).valuesAt(3, 0.5, 2, &d);
  EXPECT_EQ(d, (Eigen::VectorXd(2) << 1, 2).finished());
  const double* storage = d.data();
  parseInputDisturbance("sin:1:2", 2).valuesAt(3, 0.5, 2, &d);
  EXPECT_EQ(d.data(), storage);  // reused, no allocation
  EXPECT_EQ(d[1], std::sin(1.0));
}

}  // namespace
