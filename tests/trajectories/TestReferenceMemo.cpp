// ReferenceMemo (trajectories/ReferenceMemo.h): every value is bitwise the reference's own
// evaluate at that time, whatever the table's size (a one-set table evicts on almost every
// lookup), a repeated time is not re-evaluated while its slot holds it, and 0.0 and −0.0 are
// different times.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "trajectories/ReferenceMemo.h"
#include "trajectories/TaskCircle.h"

namespace {

// A pure reference that counts its evaluations and whose value shows the time's sign bit.
class CountingReference final : public trajectories::Reference {
 public:
  int size() const override { return 3; }
  void evaluate(double t, Eigen::VectorXd* xd) const override {
    ++calls;
    if (xd->size() != 3) xd->resize(3);
    *xd << std::sin(t), std::signbit(t) ? -1.0 : 1.0, t * t;
  }
  mutable long long calls = 0;
};

bool sameBits(const double* a, const Eigen::VectorXd& b) {
  return std::memcmp(a, b.data(), sizeof(double) * b.size()) == 0;
}

TEST(ReferenceMemo, ValuesAreTheReferencesBitForBitAtEveryTableSize) {
  const trajectories::ArmCircleReference arm(trajectories::CircleSpec{}, trajectories::ArmGeometry{},
                                             trajectories::ElbowBranch::kPositive, 10.0);
  std::mt19937_64 rng(20);
  std::uniform_real_distribution<double> time(0.0, 10.0);
  std::vector<double> pool(300);
  for (double& t : pool) t = time(rng);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(pool.size()) - 1);
  Eigen::VectorXd direct(4);
  for (int sets : {1, 2, 16, 1024}) {
    trajectories::ReferenceMemo memo(arm, sets);
    for (int k = 0; k < 5000; ++k) {
      const double t = pool[pick(rng)];
      const double* v = memo.value(t);
      arm.evaluate(t, &direct);
      ASSERT_TRUE(sameBits(v, direct)) << "sets " << sets << ", lookup " << k << ", t = " << t;
    }
    EXPECT_EQ(memo.lookups(), 5000);
    // 1024 sets: most of the 300 times are evaluated once (a set that three of them hash to
    // re-evaluates); one set: two slots for 300 times, nearly every lookup evaluates.
    if (sets == 1024) {
      EXPECT_GE(memo.evaluations(), 300);
      EXPECT_LT(memo.evaluations(), 500);
    }
    if (sets == 1) {
      EXPECT_GT(memo.evaluations(), 4000);
    }
  }
}

TEST(ReferenceMemo, RepeatsAreNotEvaluatedAgainAndSignedZerosDiffer) {
  CountingReference ref;
  trajectories::ReferenceMemo memo(ref, 64);
  const double* a = memo.value(0.5);
  EXPECT_EQ(a[0], std::sin(0.5));
  memo.value(0.5);
  memo.value(0.5);
  EXPECT_EQ(ref.calls, 1);
  EXPECT_EQ(memo.value(0.0)[1], 1.0);
  EXPECT_EQ(memo.value(-0.0)[1], -1.0);  // not the slot of +0.0
  EXPECT_EQ(memo.value(0.0)[1], 1.0);
  EXPECT_EQ(ref.calls, 3);
  EXPECT_EQ(memo.evaluations(), 3);
  EXPECT_EQ(memo.lookups(), 6);
}

TEST(ReferenceMemo, TwoWaysKeepTheMostRecentlyUsedOfEachSet) {
  CountingReference ref;
  trajectories::ReferenceMemo memo(ref, 1);  // one set: two slots for every time
  memo.value(1.0);
  memo.value(2.0);
  memo.value(1.0);  // hit: 2.0 becomes the older slot
  memo.value(3.0);  // replaces 2.0
  EXPECT_EQ(ref.calls, 3);
  memo.value(1.0);
  memo.value(3.0);
  EXPECT_EQ(ref.calls, 3);
  memo.value(2.0);  // was evicted
  EXPECT_EQ(ref.calls, 4);
}

TEST(ReferenceMemo, SetsForHorizonArePowersOfTwoWithinTheCap) {
  using trajectories::ReferenceMemo;
  EXPECT_EQ(ReferenceMemo::setsForHorizon(50, 10, 4), 1024);  // arm-offset: 2·50·10 → 1024
  EXPECT_EQ(ReferenceMemo::setsForHorizon(50, 5, 4), 512);
  EXPECT_EQ(ReferenceMemo::setsForHorizon(1, 1, 4), 2);
  for (int H : {1, 7, 50, 200})
    for (int steps : {1, 3, 10, 1000000})
      for (int size : {1, 4, 12, 100000}) {
        const int sets = ReferenceMemo::setsForHorizon(H, steps, size);
        EXPECT_GE(sets, 1);
        EXPECT_EQ(sets & (sets - 1), 0) << sets;
        EXPECT_LE(2.0 * sets * (size + 1), (1 << 17) + 2.0 * (size + 1)) << H << " " << steps << " " << size;
      }
}

}  // namespace
