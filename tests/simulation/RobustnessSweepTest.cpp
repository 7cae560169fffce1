// Random arms across physiological ranges (tests/support/RandomArms.h; the full 10,000-case
// sweep is build/bin/musclesim_robustness_sweep), with OpenSim's integrator settings, with the
// app's default, and as rigid-tendon and no-activation-dynamics muscles: each must run to its end
// with finite outputs, or stop keeping every row before the time it reports. No crash, no NaN, no
// stray exception.

#include "support/RandomArms.h"

#include <gtest/gtest.h>

#include <cmath>

namespace musclesim {
namespace {

constexpr double kTEnd_s = 0.5;
constexpr double kOutputInterval_s = 0.01; // as runCase samples

struct Variant {
    const char* name;
    IntegratorKind integrator;
    double accuracy;
    bool rigid_tendon;
    bool no_activation_dynamics;
};

class RobustnessSweep : public ::testing::TestWithParam<Variant> {};

TEST_P(RobustnessSweep, TwoHundredRandomArmsRunOrStopKeepingTheirRows) {
    const Variant& v = GetParam();
    setLogSink([](LogLevel, const std::string&) {}); // warnings are expected here, not shown
    int completed = 0, stopped = 0;
    for (unsigned k = 0; k < 200; ++k) {
        bench::RandomCase c = bench::randomCase(/*seed=*/1, k);
        c.rigid_tendon = v.rigid_tendon;
        c.no_activation_dynamics = v.no_activation_dynamics;
        bench::CaseOutcome outcome;
        ASSERT_NO_THROW(outcome = bench::runCase(c, kTEnd_s, v.integrator, v.accuracy))
            << "case " << k;
        EXPECT_TRUE(outcome.finite) << "case " << k;
        if (outcome.completed) {
            ++completed;
            EXPECT_EQ(outcome.rows, 51u) << "case " << k;
            EXPECT_EQ(outcome.last_row_time_s, kTEnd_s) << "case " << k;
        } else {
            ++stopped;
            // Every sample before the stop is kept, none after it.
            EXPECT_LT(outcome.stopped_at_s, kTEnd_s) << "case " << k << ": " << outcome.failure;
            EXPECT_GE(outcome.stopped_at_s, outcome.last_row_time_s) << "case " << k;
            EXPECT_LT(outcome.stopped_at_s, outcome.last_row_time_s + kOutputInterval_s + 1e-12)
                << "case " << k;
        }
    }
    setLogSink(nullptr);
    std::cout << "[ measured ] " << v.name << ": 200 random arms, " << completed << " completed, "
              << stopped << " stopped with a reported error\n";
    // Measured 200 of 200 in every variant (the full sweep: 9,998 of 10,000 with bs23-rosw);
    // the ranges are physiological, so more than a few stopping means something broke.
    EXPECT_GE(completed, 190);
}

INSTANTIATE_TEST_SUITE_P(
    Variants, RobustnessSweep,
    ::testing::Values(
        Variant{"OpenSimSettings", IntegratorKind::RungeKuttaMerson, 1e-5, false, false},
        Variant{"AppDefault", IntegratorKind::BogackiShampineRosenbrock, 1e-7, false, false},
        Variant{"RigidTendon", IntegratorKind::BogackiShampineRosenbrock, 1e-7, true, false},
        Variant{"NoActivationDynamics", IntegratorKind::BogackiShampineRosenbrock, 1e-7, false,
                true}),
    [](const ::testing::TestParamInfo<Variant>& variant) { return std::string(variant.param.name); });

} // namespace
} // namespace musclesim
