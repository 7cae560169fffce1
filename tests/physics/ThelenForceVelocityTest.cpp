// Thelen 2003's force-velocity relation used backwards (physics/thelen/ThelenForceVelocity.h):
// inside its region it is the paper's hyperbola (checked by its closed-form inverse), its ends
// are the tangent lines (continuous in value and slope), the whole is strictly increasing, its
// fixed points are the paper's (isometric at a f_L, the fastest shortening (0.25 + 0.75 a) v_max
// at zero force) and its derivative is the central difference.

#include "musclesim/physics/thelen/ThelenForceVelocity.h"
#include "musclesim/base/ParameterError.h"
#include "musclesim/physics/MuscleModel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace musclesim {
namespace {

/// f_V from ṽ by the closed forms of the hyperbola (OpenSim never forms them): concentric
/// (c + ṽ) / (c − ṽ/Af), eccentric (c + k Flen ṽ) / (c + k ṽ) with k = (2 + 2/Af) / (Flen − 1).
double closedFormForceVelocity(const ThelenForceVelocityParameters& p, double a, double v) {
    const double c = 0.25 + 0.75 * a;
    if (v <= 0.0) {
        return (c + v) / (c - v / p.Af);
    }
    const double k = (2.0 + 2.0 / p.Af) / (p.Flen - 1.0);
    return (c + k * p.Flen * v) / (c + k * v);
}

const ThelenForceVelocityParameters kArm26{0.3, 1.8, 0.95}; // a model's own: Af, Flen, threshold

TEST(ThelenForceVelocity, InsideItsRegionItIsThePapersHyperbola) {
    for (const ThelenForceVelocityParameters& p : {ThelenForceVelocityParameters{}, kArm26}) {
        const ThelenForceVelocity fv(p);
        for (double a : {0.01, 0.3, 1.0}) {
            for (double fal : {0.2, 1.0}) {
                for (double f_v : {0.05, 0.25, 0.5, 0.9, 1.0, 1.1, 1.3, 0.99 * 0.95 * p.Flen}) {
                    const double v = fv.calcNormalizedFiberVelocity(a, fal, a * fal * f_v);
                    // Rounding of a few operations on numbers of order 1: measured 4.4e-16.
                    EXPECT_NEAR(closedFormForceVelocity(p, a, v), f_v, 5e-15)
                        << a << " " << fal << " " << f_v;
                }
            }
        }
    }
    // By hand, a = f_L = 1 with arm26's parameters: f_V 0.5 is (0.5 - 1) / (1 + 0.5/0.3).
    EXPECT_NEAR(ThelenForceVelocity(kArm26).calcNormalizedFiberVelocity(1.0, 1.0, 0.5), -0.1875,
                1e-16);
}

TEST(ThelenForceVelocity, IsIsometricAtActiveForceAndFastestAtZeroForce) {
    const ThelenForceVelocity fv;
    for (double a : {0.01, 0.5, 1.0}) {
        EXPECT_EQ(fv.calcNormalizedFiberVelocity(a, 0.7, a * 0.7), 0.0) << a;
        EXPECT_NEAR(fv.calcNormalizedFiberVelocity(a, 0.7, 0.0), -(0.25 + 0.75 * a), 1e-16) << a;
    }
}

TEST(ThelenForceVelocity, ItsEndsAreTheTangentLinesAndTheWholeIsIncreasing) {
    for (const ThelenForceVelocityParameters& p : {ThelenForceVelocityParameters{}, kArm26}) {
        const ThelenForceVelocity fv(p);
        const double a = 0.6, fal = 0.9, afl = a * fal;
        for (double end : {0.0, p.fv_linear_extrap_threshold * (afl * p.Flen)}) {
            // Just inside and at the end: the line takes the hyperbola's value and slope there.
            const double inside = end == 0.0 ? 1e-9 : end * (1.0 - 1e-9);
            const double gap = fv.calcNormalizedFiberVelocity(a, fal, inside) -
                               fv.calcNormalizedFiberVelocity(a, fal, end);
            // The hyperbola moves by slope x 1e-9 over the step (slope below 40 here).
            EXPECT_LT(std::abs(gap), 4e-8) << end;
            EXPECT_NEAR(fv.calcDerivative(a, fal, inside) / fv.calcDerivative(a, fal, end), 1.0,
                        1e-6)
                << end;
        }
        double previous = -INFINITY;
        for (double force = -1.0; force <= 3.0; force += 1e-3) {
            const double v = fv.calcNormalizedFiberVelocity(a, fal, force);
            EXPECT_GT(v, previous) << force;
            previous = v;
            constexpr double h = 1e-7; // central difference: h^2 f''' ~ 1e-12, rounding 1e-9
            const double difference = (fv.calcNormalizedFiberVelocity(a, fal, force + h) -
                                       fv.calcNormalizedFiberVelocity(a, fal, force - h)) /
                                      (2.0 * h);
            const bool at_a_kink =
                std::abs(force) < h || std::abs(force - afl) < h ||
                std::abs(force - p.fv_linear_extrap_threshold * afl * p.Flen) < h;
            if (!at_a_kink) {
                EXPECT_NEAR(fv.calcDerivative(a, fal, force) / difference, 1.0, 1e-5) << force;
            }
        }
    }
}

TEST(ThelenForceVelocity, RefusesParametersInOpenSimsOrder) {
    const auto messageOf = [](const ThelenForceVelocityParameters& p) {
        try {
            ThelenForceVelocity check(p);
        } catch (const InvalidParameterError& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    EXPECT_EQ(messageOf({0.0, 1.4, 0.95}),
              "Thelen2003Muscle: Af = 0 is out of range; allowed: Af > 0");
    EXPECT_EQ(messageOf({0.25, 1.0, 0.95}),
              "Thelen2003Muscle: Flen = 1 is out of range; allowed: Flen > 1");
    EXPECT_EQ(messageOf({0.25, 2.0, 0.5}),
              "Thelen2003Muscle: fv_linear_extrap_threshold = 0.5 is out of range; allowed: "
              "fv_linear_extrap_threshold > 1/Flen = 0.5");
    EXPECT_EQ(messageOf({}), "(no error)");
}

} // namespace
} // namespace musclesim

namespace musclesim {
namespace {

TEST(ThelenForceVelocityInverse, RecoversTheMultiplierOfEveryVelocity) {
    // The inverse's f_V must move the fiber at the velocity it was asked for, on the hyperbola
    // and on both lines: to 1e-11, ten times the tolerance asked of it.
    const ThelenForceVelocity relation(kArm26);
    for (const double a : {0.01, 0.3, 1.0}) {
        for (const double fal : {0.2, 1.0}) {
            for (const double v : {-1.2, -0.9, -0.3, 0.0, 0.05, 0.3, 1.5}) {
                const double fv = relation.calcForceVelocityMultiplier(a, fal, v, 1e-12, 100);
                if (fv == 0.0) { // clipped: the velocity is faster than zero force gives
                    EXPECT_LT(v, relation.calcNormalizedFiberVelocity(a, fal, 0.0));
                    continue;
                }
                EXPECT_NEAR(relation.calcNormalizedFiberVelocity(a, fal, a * fal * fv), v, 1e-11)
                    << a << " " << fal << " " << v;
            }
        }
    }
    // An isometric fiber is at f_V = 1 after one step, exactly.
    EXPECT_EQ(relation.calcForceVelocityMultiplier(0.5, 0.8, 0.0, 1e-12, 100), 1.0);
}

TEST(ThelenForceVelocityInverse, ANewtonThatCannotConvergeIsReported) {
    const ThelenForceVelocity relation(kArm26);
    EXPECT_THROW(relation.calcForceVelocityMultiplier(1.0, 1.0, 0.3, 1e-12, 1), MuscleSolveError);
}

} // namespace
} // namespace musclesim
