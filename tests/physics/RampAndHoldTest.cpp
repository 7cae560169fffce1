// The ramp-and-hold a stretch test imposes: it starts and ends where asked, moves at the asked
// speed between its corners, and its speed and acceleration are the exact derivatives of its
// angle (Simbody requires that of a prescribed motion), continuous across every corner.

#include "musclesim/base/ParameterError.h"
#include "musclesim/physics/motions/PrescribedAngle.h"

#include <gtest/gtest.h>

#include <cmath>

namespace musclesim {
namespace {

constexpr double kDeg = M_PI / 180.0;

RampAndHoldParameters extension(double speed_degps) {
    RampAndHoldParameters p;
    p.from_rad = 120.0 * kDeg;
    p.to_rad = 20.0 * kDeg;
    p.speed_radps = speed_degps * kDeg;
    p.start_s = 0.5;
    p.corner_s = 0.05;
    return p;
}

TEST(RampAndHold, HoldsAtBothEndsAndMovesAtTheAskedSpeedBetweenItsCorners) {
    const RampAndHold ramp(extension(60.0));
    EXPECT_EQ(ramp.calcAngle(0.0), 120.0 * kDeg);
    EXPECT_EQ(ramp.calcAngle(0.5), 120.0 * kDeg);
    EXPECT_EQ(ramp.calcSpeed(0.2), 0.0);
    // 100° at 60°/s: the second corner starts 100/60 s after the first.
    EXPECT_NEAR(ramp.getConstantSpeedStart(), 0.55, 1e-15);
    EXPECT_NEAR(ramp.getConstantSpeedEnd(), 0.5 + 100.0 / 60.0, 1e-15);
    EXPECT_NEAR(ramp.getMoveEnd(), 0.55 + 100.0 / 60.0, 1e-15);
    for (double t = ramp.getConstantSpeedStart(); t <= ramp.getConstantSpeedEnd(); t += 0.1) {
        EXPECT_NEAR(ramp.calcSpeed(t), -60.0 * kDeg, 1e-15) << t;
        EXPECT_EQ(ramp.calcAcceleration(t), 0.0) << t;
    }
    // Each corner covers V·t_c/2: 1.5° at 60°/s over 50 ms.
    EXPECT_NEAR(ramp.calcAngle(ramp.getConstantSpeedStart()), 118.5 * kDeg, 1e-14);
    EXPECT_NEAR(ramp.calcAngle(ramp.getMoveEnd()), 20.0 * kDeg, 1e-14);
    EXPECT_NEAR(ramp.calcAngle(10.0), 20.0 * kDeg, 1e-14);
    // The acceleration peaks mid-corner at 1.5·V/t_c.
    EXPECT_NEAR(ramp.calcAcceleration(0.525), -1.5 * 60.0 * kDeg / 0.05, 1e-12);
}

TEST(RampAndHold, SpeedAndAccelerationAreTheDerivativesOfTheAngle) {
    for (const double speed_degps : {15.0, 240.0}) {
        const RampAndHold ramp(extension(speed_degps));
        const double h = 1e-6; // central differences: truncation ~h²·q''' ≈ 1e-8 of V/t_c²
        for (double t = 0.45; t < ramp.getMoveEnd() + 0.05; t += 0.00731) {
            const double dq = (ramp.calcAngle(t + h) - ramp.calcAngle(t - h)) / (2 * h);
            const double dv = (ramp.calcSpeed(t + h) - ramp.calcSpeed(t - h)) / (2 * h);
            // Bounds ~10x the measured differences (rounding of q/h ~ 1e-10 rad/s; the
            // acceleration's kinks at the corner ends ~ 6V/t_c² · h).
            EXPECT_NEAR(ramp.calcSpeed(t), dq, 1e-8) << speed_degps << " deg/s, t = " << t;
            EXPECT_NEAR(ramp.calcAcceleration(t), dv, 1e-3) << speed_degps << " deg/s, t = " << t;
        }
    }
}

TEST(RampAndHold, IsContinuousAcrossEveryCorner) {
    const RampAndHold ramp(extension(240.0));
    const double eps = 1e-12;
    for (const double t :
         {0.5, ramp.getConstantSpeedStart(), ramp.getConstantSpeedEnd(), ramp.getMoveEnd()}) {
        EXPECT_NEAR(ramp.calcAngle(t - eps), ramp.calcAngle(t + eps), 1e-11) << t;
        EXPECT_NEAR(ramp.calcSpeed(t - eps), ramp.calcSpeed(t + eps), 1e-9) << t;
        // The acceleration is continuous too (zero at each corner's ends), only its slope jumps.
        EXPECT_NEAR(ramp.calcAcceleration(t - eps), ramp.calcAcceleration(t + eps), 1e-6) << t;
    }
}

TEST(RampAndHold, MovesUpAsWellAsDown) {
    RampAndHoldParameters p = extension(30.0);
    std::swap(p.from_rad, p.to_rad);
    const RampAndHold ramp(p);
    EXPECT_NEAR(ramp.calcSpeed(1.0), 30.0 * kDeg, 1e-15);
    EXPECT_NEAR(ramp.calcAngle(100.0), 120.0 * kDeg, 1e-14);
}

void expectRefused(const RampAndHoldParameters& p, const std::string& expected) {
    try {
        const RampAndHold ramp(p);
        ADD_FAILURE() << "accepted; expected: " << expected;
    } catch (const InvalidParameterError& e) {
        EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
}

TEST(RampAndHold, RefusesAMoveItCannotMake) {
    RampAndHoldParameters p = extension(0.0);
    expectRefused(p, "RampAndHold: speed_radps = 0 is out of range; allowed: speed_radps > 0 "
                     "(a speed of zero never moves)");
    p = extension(60.0);
    p.to_rad = p.from_rad;
    expectRefused(p, "to_rad");
    p = extension(60.0);
    p.corner_s = 0.0;
    expectRefused(p, "corner_s = 0");
    p = extension(60.0);
    p.start_s = -1.0;
    expectRefused(p, "start_s = -1");
    // 100° in 50 ms corners: at most 2000°/s.
    expectRefused(extension(2500.0), "the move of 100 deg is too short for two corners of 0.05 s");
}

} // namespace
} // namespace musclesim
