// When the stiffness-switching integrator changes method, on synthetic sequences of step sizes
// and spectral radii: the counts, resets, cost balance and backoff its class comment states.

#include "musclesim/integrators/StiffnessSwitchingPolicy.h"

#include <gtest/gtest.h>

#include <vector>

namespace musclesim {
namespace {

using Policy = StiffnessSwitchingPolicy;

constexpr double kRadius_per_s = 500.0;                 // the study arm's damped fiber
constexpr double kStiffStep_s = 2.0 / kRadius_per_s;    // h ρ = 2 > 1.5: stability-limited
constexpr double kNonStiffStep_s = 1.0 / kRadius_per_s; // h ρ = 1: accuracy-limited

/// Explicit steps of `step_s` until the policy asks for W; the count (or -1 within `limit`).
int explicitStepsUntilSwitch(Policy& policy, double step_s, int limit = 1000) {
    for (int k = 1; k <= limit; ++k) {
        if (policy.onExplicitStep(step_s, kRadius_per_s)) {
            return k;
        }
    }
    return -1;
}

TEST(StiffnessSwitchingPolicy, FifteenStabilityLimitedStepsAskForTheWMethod) {
    Policy policy;
    EXPECT_EQ(explicitStepsUntilSwitch(policy, kStiffStep_s), Policy::kStiffSteps);
    Policy accurate;
    EXPECT_EQ(explicitStepsUntilSwitch(accurate, kNonStiffStep_s), -1);
}

TEST(StiffnessSwitchingPolicy, SixOtherStepsInARowResetTheCount) {
    Policy five_between;
    for (int k = 0; k < Policy::kStiffSteps - 1; ++k) {
        ASSERT_FALSE(five_between.onExplicitStep(kStiffStep_s, kRadius_per_s));
    }
    for (int k = 0; k < Policy::kNonStiffRun - 1; ++k) {
        ASSERT_FALSE(five_between.onExplicitStep(kNonStiffStep_s, kRadius_per_s));
    }
    EXPECT_TRUE(five_between.onExplicitStep(kStiffStep_s, kRadius_per_s)); // the count held

    Policy six_between;
    for (int k = 0; k < Policy::kStiffSteps - 1; ++k) {
        ASSERT_FALSE(six_between.onExplicitStep(kStiffStep_s, kRadius_per_s));
    }
    for (int k = 0; k < Policy::kNonStiffRun; ++k) {
        ASSERT_FALSE(six_between.onExplicitStep(kNonStiffStep_s, kRadius_per_s));
    }
    EXPECT_EQ(explicitStepsUntilSwitch(six_between, kStiffStep_s), Policy::kStiffSteps);
}

TEST(StiffnessSwitchingPolicy, ProbesEveryTenthExplicitStepStartingWithTheFirst) {
    Policy policy;
    std::vector<int> probed_at;
    for (int k = 0; k < 30; ++k) {
        if (policy.isProbeDue()) {
            probed_at.push_back(k);
        }
    }
    EXPECT_EQ(probed_at, (std::vector<int>{0, 10, 20}));
}

TEST(StiffnessSwitchingPolicy, WPaysOnlyAboveItsCostBalance) {
    // n = 2 states, Jacobian every 10 steps: W costs (4 + 0.2)/h, the explicit pair
    // 3/min(h, 1.5/ρ), so W pays for h ρ > 1.5 (4.2 / 3) = 2.1.
    const int n = 2, refresh = 10;
    Policy cheap;
    cheap.onEnterRosenbrock();
    for (int k = 0; k < 100; ++k) {
        ASSERT_FALSE(cheap.onRosenbrockStep(2.2 / kRadius_per_s, n, refresh, kRadius_per_s));
    }
    Policy costly;
    costly.onEnterRosenbrock();
    for (int k = 1; k < Policy::kCostlyRun; ++k) {
        ASSERT_FALSE(costly.onRosenbrockStep(2.0 / kRadius_per_s, n, refresh, kRadius_per_s));
    }
    EXPECT_TRUE(costly.onRosenbrockStep(2.0 / kRadius_per_s, n, refresh, kRadius_per_s));
}

TEST(StiffnessSwitchingPolicy, ACheapWStepResetsTheCostlyRun) {
    const int n = 2, refresh = 10;
    Policy policy;
    policy.onEnterRosenbrock();
    for (int k = 1; k < Policy::kCostlyRun; ++k) {
        ASSERT_FALSE(policy.onRosenbrockStep(kNonStiffStep_s, n, refresh, kRadius_per_s));
    }
    ASSERT_FALSE(policy.onRosenbrockStep(10.0 / kRadius_per_s, n, refresh, kRadius_per_s));
    for (int k = 1; k < Policy::kCostlyRun; ++k) {
        ASSERT_FALSE(policy.onRosenbrockStep(kNonStiffStep_s, n, refresh, kRadius_per_s));
    }
    EXPECT_TRUE(policy.onRosenbrockStep(kNonStiffStep_s, n, refresh, kRadius_per_s));
}

TEST(StiffnessSwitchingPolicy, ShortWStretchesDoubleTheWaitUpToFourfold) {
    Policy policy;
    const int n = 2, refresh = 10;
    const int expected_waits[] = {15, 30, 60, 60};
    for (int expected : expected_waits) {
        ASSERT_EQ(explicitStepsUntilSwitch(policy, kStiffStep_s), expected);
        policy.onEnterRosenbrock();
        for (int k = 0; k < Policy::kCostlyRun; ++k) { // a stretch of 5 costly steps
            policy.onRosenbrockStep(kNonStiffStep_s, n, refresh, kRadius_per_s);
        }
        policy.onEnterExplicit(kNonStiffStep_s, kRadius_per_s);
    }
    EXPECT_EQ(policy.getBackoff(), Policy::kMaxBackoff);
    // A stretch that paid for more than 10 steps resets the wait.
    ASSERT_EQ(explicitStepsUntilSwitch(policy, kStiffStep_s), 60);
    policy.onEnterRosenbrock();
    for (int k = 0; k < 2 * Policy::kCostlyRun + 1; ++k) {
        policy.onRosenbrockStep(10.0 / kRadius_per_s, n, refresh, kRadius_per_s);
    }
    policy.onEnterExplicit(10.0 / kRadius_per_s, kRadius_per_s);
    EXPECT_EQ(policy.getBackoff(), 1);
    EXPECT_EQ(explicitStepsUntilSwitch(policy, kStiffStep_s), Policy::kStiffSteps);
}

TEST(StiffnessSwitchingPolicy, TheExplicitPairRestartsAtItsStableStep) {
    Policy policy;
    EXPECT_DOUBLE_EQ(policy.onEnterExplicit(0.1, kRadius_per_s), 1.5 / kRadius_per_s);
    EXPECT_DOUBLE_EQ(policy.onEnterExplicit(1e-4, kRadius_per_s), 1e-4); // shorter W step kept
    EXPECT_EQ(policy.onEnterExplicit(0.1, 0.0), 0.1); // no stiffness measured: no limit
}

} // namespace
} // namespace musclesim
