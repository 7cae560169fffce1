// Thelen 2003's three force-length curves (physics/thelen/ThelenForceLengthCurves.h) against
// their closed forms, the properties the paper gives them (1 at the optimal length, 1 at the
// strain of one normalized force, a tendon curve C1 where its toe ends, the paper's 0.609 and
// 1.712), and central differences for every derivative.

#include "musclesim/physics/thelen/ThelenForceLengthCurves.h"
#include "musclesim/base/ParameterError.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace musclesim {
namespace {

/// Central difference of `f` at `x`: truncation h² f''' / 6 ~ 1e-10, rounding ε f / h ~ 1e-11.
template <typename Curve> double centralDifference(const Curve& curve, double x) {
    constexpr double h = 1e-5;
    return (curve.calcValue(x + h) - curve.calcValue(x - h)) / (2.0 * h);
}

TEST(ThelenActiveForceLength, IsTheGaussianOfItsShapeOneAtTheOptimalLength) {
    const ThelenActiveForceLengthCurve arm26(0.5); // arm26's KshapeActive
    EXPECT_EQ(arm26.calcValue(1.0), 1.0);
    EXPECT_EQ(arm26.calcDerivative(1.0), 0.0);
    for (double l : {0.0, 0.5, 0.8, 1.2, 1.6, 2.5}) {
        // The closed form exp(-(l - 1)^2 / K), evaluated the same way: a few ulps.
        EXPECT_NEAR(arm26.calcValue(l), std::exp(-(l - 1.0) * (l - 1.0) / 0.5), 1e-16) << l;
        EXPECT_NEAR(arm26.calcValue(1.0 + (l - 1.0)), arm26.calcValue(1.0 - (l - 1.0)), 1e-16);
        EXPECT_NEAR(arm26.calcDerivative(l), centralDifference(arm26, l), 1e-9) << l;
    }
    // Never zero: at zero length exp(-1/K), 0.1084 for OpenSim's default 0.45.
    EXPECT_NEAR(ThelenActiveForceLengthCurve().calcValue(0.0), std::exp(-1.0 / 0.45), 1e-16);
}

TEST(ThelenFiberForceLength, IsZeroUpToTheOptimalLengthAndOneAtItsStrain) {
    const ThelenFiberForceLengthCurve arm26(0.6, 4.0); // arm26's FmaxMuscleStrain, KshapePassive
    for (double l : {-1.0, 0.5, 1.0}) {
        EXPECT_EQ(arm26.calcValue(l), 0.0) << l;
        EXPECT_EQ(arm26.calcDerivative(l), 0.0) << l;
    }
    // Rounding of exp(4) - 1 and its quotient: measured 8.9e-16.
    EXPECT_NEAR(arm26.calcValue(1.6), 1.0, 1e-14);
    // The slope jumps from 0 to kpe / (e0 (e^kpe - 1)) just past the optimal length.
    EXPECT_NEAR(arm26.calcDerivative(1.0 + 1e-12), 4.0 / (0.6 * (std::exp(4.0) - 1.0)), 1e-10);
    for (double l : {1.05, 1.2, 1.5, 1.6, 2.0}) {
        EXPECT_NEAR(arm26.calcValue(l),
                    (std::exp(4.0 * (l - 1.0) / 0.6) - 1.0) / (std::exp(4.0) - 1.0), 1e-15)
            << l;
        // Relative: the slope reaches ~30 at l = 2.
        EXPECT_NEAR(arm26.calcDerivative(l) / centralDifference(arm26, l), 1.0, 1e-8) << l;
    }
}

TEST(ThelenTendonForceLength, IsC1WhereItsToeEndsAndOneAtItsStrain) {
    for (double e0 : {0.033, 0.04, 0.1}) { // arm26's, OpenSim's default, a compliant tendon
        const ThelenTendonForceLengthCurve tendon(e0);
        const double toe = tendon.getToeEndStrain();
        // Thelen's constants, independent of e0: the toe ends at 0.609 e0 and the line's slope is
        // 1.712 / e0 (these digits: the closed forms 99 e^3 / (166 e^3 - 67) and 0.67 / (1 -
        // that)).
        const double e3 = std::exp(3.0);
        EXPECT_NEAR(toe / e0, 99.0 * e3 / (166.0 * e3 - 67.0), 1e-15);
        EXPECT_NEAR(toe / e0, 0.6086155378758797, 1e-15);
        EXPECT_NEAR(tendon.getLinearStiffness() * e0, 1.7118717395263434, 1e-13);
        EXPECT_EQ(tendon.calcValue(1.0), 0.0);
        EXPECT_EQ(tendon.calcValue(0.9), 0.0);
        EXPECT_EQ(tendon.calcDerivative(0.9), 0.0);
        // One at the strain of one normalized force; 0.33 where the toe ends, from both sides.
        EXPECT_NEAR(tendon.calcValue(1.0 + e0), 1.0, 1e-14) << e0;
        // 1 + x rounds x by up to 1.1e-16, times the slope (up to ~52): measured 3.4e-15.
        EXPECT_NEAR(tendon.calcValue(1.0 + toe), 0.33, 3e-14) << e0;
        EXPECT_NEAR(tendon.calcValue(1.0 + toe * (1.0 + 1e-12)), 0.33, 1e-10) << e0;
        // C1: the toe's slope where it ends is the line's (to the rounding of the constants).
        EXPECT_NEAR(tendon.calcDerivative(1.0 + toe) / tendon.getLinearStiffness(), 1.0, 1e-14)
            << e0;
        for (double x : {0.2 * toe, 0.5 * toe, 0.9 * toe, 1.5 * toe, 2.0 * e0}) {
            EXPECT_NEAR(tendon.calcDerivative(1.0 + x) / centralDifference(tendon, 1.0 + x), 1.0,
                        1e-6)
                << e0 << " " << x;
        }
    }
    // OpenSim's default e0 = 0.04: the toe ends at 0.0243446 and the line's slope is 42.797.
    const ThelenTendonForceLengthCurve opensim;
    EXPECT_NEAR(opensim.getToeEndStrain(), 0.02434462151503519, 1e-17);
    EXPECT_NEAR(opensim.getLinearStiffness(), 42.796793488158585, 1e-13);
}

TEST(ThelenForceLengthCurves, RefuseShapesAndStrainsThatAreNotPositive) {
    const auto messageOf = [](auto make) {
        try {
            make();
        } catch (const InvalidParameterError& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    EXPECT_EQ(messageOf([] { ThelenActiveForceLengthCurve(0.0); }),
              "Thelen2003Muscle: KshapeActive = 0 is out of range; allowed: KshapeActive > 0");
    EXPECT_EQ(messageOf([] { ThelenFiberForceLengthCurve(-0.6, 5.0); }),
              "Thelen2003Muscle: FmaxMuscleStrain = -0.6 is out of range; allowed: "
              "FmaxMuscleStrain > 0");
    EXPECT_EQ(messageOf([] { ThelenFiberForceLengthCurve(0.6, NAN); }),
              "Thelen2003Muscle: KshapePassive = nan is out of range; allowed: KshapePassive > 0");
    EXPECT_EQ(messageOf([] { ThelenTendonForceLengthCurve(0.0); }),
              "Thelen2003Muscle: FmaxTendonStrain = 0 is out of range; allowed: "
              "FmaxTendonStrain > 0");
}

} // namespace
} // namespace musclesim
