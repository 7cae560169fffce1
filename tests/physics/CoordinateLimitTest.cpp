// OpenSim's CoordinateLimitForce law on its own: zero between the limits, a linear spring of the
// given stiffness per degree beyond the transitions, the potential energy whose slope is the
// spring torque, damping phased in like the stiffness, and the properties it refuses.

#include "musclesim/physics/CoordinateLimit.h"
#include "musclesim/base/ParameterError.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace musclesim {
namespace {

constexpr double kDeg = M_PI / 180.0;

CoordinateLimitParameters elbowLimits() {
    CoordinateLimitParameters p; // as data/simulations_t2/coordinate_limit.osim
    p.upper_stiffness = 1.0;
    p.upper_limit = 105.0;
    p.lower_stiffness = 2.0;
    p.lower_limit = 70.0;
    p.damping = 0.02;
    p.transition = 5.0;
    return p;
}

TEST(CoordinateLimit, NothingBetweenTheLimits) {
    const CoordinateLimit limit("elbow_limit", elbowLimits());
    for (double q_deg : {70.0, 80.0, 90.0, 105.0}) {
        EXPECT_EQ(limit.calcTorque(q_deg * kDeg, 3.0), 0.0) << q_deg;
        EXPECT_EQ(limit.calcPotentialEnergy(q_deg * kDeg), 0.0) << q_deg;
    }
}

TEST(CoordinateLimit, BeyondTheTransitionALinearSpringPerDegree) {
    const CoordinateLimit limit("elbow_limit", elbowLimits());
    // 15° past the upper limit (10° past its transition): −1 N·m/° × 15° at rest.
    EXPECT_NEAR(limit.calcTorque(120.0 * kDeg, 0.0), -15.0, 1e-12);
    // 8° below the lower limit: +2 N·m/° × 8°; with 1 rad/s, damping −0.02 N·m/(°/s) × 57.3 °/s.
    EXPECT_NEAR(limit.calcTorque(62.0 * kDeg, 0.0), 16.0, 1e-12);
    EXPECT_NEAR(limit.calcTorque(62.0 * kDeg, 1.0), 16.0 - 0.02 / kDeg, 1e-12);
    // Halfway through the transition the quintic step is 1/2: half the stiffness, half the damping.
    EXPECT_NEAR(limit.calcTorque(107.5 * kDeg, 0.0), -0.5 * 2.5, 1e-12);
    EXPECT_NEAR(limit.calcTorque(107.5 * kDeg, 1.0) - limit.calcTorque(107.5 * kDeg, 0.0),
                -0.5 * 0.02 / kDeg, 1e-12);
}

TEST(CoordinateLimit, TheSpringTorqueIsMinusTheEnergySlope) {
    const CoordinateLimit limit("elbow_limit", elbowLimits());
    const double h = 1e-6; // rad
    double worst = 0.0;
    for (double q_deg : {60.0, 66.0, 68.5, 90.0, 106.0, 108.0, 115.0}) {
        const double q = q_deg * kDeg;
        const double slope =
            (limit.calcPotentialEnergy(q + h) - limit.calcPotentialEnergy(q - h)) / (2 * h);
        worst = std::max(worst, std::abs(limit.calcTorque(q, 0.0) + slope));
        // Measured 1.6e-9 N·m (the difference's rounding, ε E / h); bound ~10x.
        EXPECT_NEAR(limit.calcTorque(q, 0.0), -slope, 2e-8) << q_deg;
    }
    std::cout << "[ measured ] worst |torque + dE/dq| " << worst << " N·m\n";
}

TEST(CoordinateLimit, RefusesPropertiesOutOfRange) {
    CoordinateLimitParameters p = elbowLimits();
    p.transition = 0.0;
    EXPECT_THROW(CoordinateLimit("limit", p), InvalidParameterError);
    p = elbowLimits();
    p.lower_limit = 110.0;
    try {
        CoordinateLimit("limit", p);
        FAIL() << "a lower limit above the upper one was accepted";
    } catch (const InvalidParameterError& e) {
        EXPECT_STREQ(e.what(), "CoordinateLimitForce 'limit': lower_limit = 110 is out of range; "
                               "allowed: a finite angle in degrees <= upper_limit = 105");
    }
    p = elbowLimits();
    p.damping = -1.0;
    EXPECT_THROW(CoordinateLimit("limit", p), InvalidParameterError);
}

} // namespace
} // namespace musclesim
