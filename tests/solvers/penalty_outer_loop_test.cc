// The shared penalty / augmented-Lagrangian outer loop: the weight sequence
// each method runs, the cap, the iteration limit, and when multipliers move.

#include "solvers/penalty_outer_loop.h"

#include <gtest/gtest.h>

#include <vector>

namespace tpfit {
namespace {

// Records the weights solved at; reports violations[i] at step i, converged
// at step `converge_at` (never when negative).
struct Recorder {
  std::vector<double> violations;
  int converge_at = -1;
  std::vector<double> weights;
  std::vector<double> updates;
  OuterStep Solve(double w) {
    const int i = static_cast<int>(weights.size());
    weights.push_back(w);
    return OuterStep{violations[std::min<std::size_t>(i, violations.size() - 1)], i == converge_at};
  }
};

OuterLoopResult RunLoop(bool al, const PenaltySchedule& schedule, Recorder* r) {
  return RunPenaltyOuterLoop(
      al, schedule, [r](double w) { return r->Solve(w); },
      [r](double w) { r->updates.push_back(w); });
}

TEST(PenaltyOuterLoop, PenaltyGrowsEveryStepUntilTheCap) {
  Recorder r;
  r.violations = {1.0};
  const OuterLoopResult result = RunLoop(false, {1.0, 10.0, 1000.0, 0.25, 100}, &r);
  EXPECT_EQ(r.weights, (std::vector<double>{1.0, 10.0, 100.0, 1000.0}));
  EXPECT_EQ(result.iterations, 4);
  EXPECT_FALSE(result.converged);
  EXPECT_TRUE(r.updates.empty()) << "a penalty has no multipliers";
}

TEST(PenaltyOuterLoop, StopsAtTheFirstConvergedStepOrTheIterationLimit) {
  Recorder converging;
  converging.violations = {1.0};
  converging.converge_at = 2;
  const OuterLoopResult a = RunLoop(false, {1.0, 2.0, 1e14, 0.25, 10}, &converging);
  EXPECT_TRUE(a.converged);
  EXPECT_EQ(a.iterations, 3);
  EXPECT_EQ(a.final_weight, 4.0);
  Recorder limited;
  limited.violations = {1.0};
  const OuterLoopResult b = RunLoop(true, {1.0, 2.0, 1e14, 0.25, 5}, &limited);
  EXPECT_FALSE(b.converged);
  EXPECT_EQ(b.iterations, 5);
}

TEST(PenaltyOuterLoop, AugmentedLagrangianGrowsOnlyWhenTheViolationStalls) {
  Recorder r;
  // 1 -> 0.1 shrinks by more than 4x (keep the weight); 0.1 -> 0.09 stalls
  // (grow); 0.09 -> 0.001 shrinks (keep).
  r.violations = {1.0, 0.1, 0.09, 0.001, 0.0005};
  r.converge_at = 4;
  const OuterLoopResult result = RunLoop(true, {1.0, 10.0, 1e14, 0.25, 10}, &r);
  EXPECT_TRUE(result.converged);
  EXPECT_EQ(r.weights, (std::vector<double>{1.0, 1.0, 1.0, 10.0, 10.0}));
  // Multipliers move after every step that did not converge, at its weight.
  EXPECT_EQ(r.updates, (std::vector<double>{1.0, 1.0, 1.0, 10.0}));
}

TEST(PenaltyOuterLoop, AugmentedLagrangianWeightStaysAtTheCap) {
  Recorder r;
  r.violations = {1.0, 1.0};
  const OuterLoopResult result = RunLoop(true, {1.0, 10.0, 50.0, 0.25, 4}, &r);
  // The first step never grows the weight (no previous violation to compare).
  EXPECT_EQ(r.weights, (std::vector<double>{1.0, 1.0, 10.0, 50.0}));
  EXPECT_EQ(result.iterations, 4);
}

TEST(PenaltySchedule, IsValidRefusesEachBadField) {
  EXPECT_TRUE(PenaltySchedule().IsValid(nullptr));
  for (PenaltySchedule bad :
       {PenaltySchedule{0.0, 10, 1e14, 0.25, 40}, PenaltySchedule{10, 1.0, 1e14, 0.25, 40},
        PenaltySchedule{10, 10, 1.0, 0.25, 40}, PenaltySchedule{10, 10, 1e14, 1.0, 40},
        PenaltySchedule{10, 10, 1e14, 0.25, 0}}) {
    std::string why;
    EXPECT_FALSE(bad.IsValid(&why));
    EXPECT_FALSE(why.empty());
  }
}

}  // namespace
}  // namespace tpfit
