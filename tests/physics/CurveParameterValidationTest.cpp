// Bad curve parameters are refused with a message that names the curve, the parameter, the value
// and what is allowed. Each rule of docs/PHYSICS.md §3.3-§3.7 has its case.

#include "musclesim/base/ParameterError.h"
#include "musclesim/physics/curves/ActiveForceLengthCurve.h"
#include "musclesim/physics/curves/FiberForceLengthCurve.h"
#include "musclesim/physics/curves/ForceVelocityInverseCurve.h"
#include "musclesim/physics/curves/TendonForceLengthCurve.h"

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <string>

namespace musclesim {
namespace {

std::string errorOf(const std::function<void()>& build) {
    try {
        build();
    } catch (const InvalidParameterError& e) {
        return e.what();
    }
    return "(no error)";
}

template <class Curve, class Parameters> std::string errorFor(const Parameters& parameters) {
    return errorOf([&] { Curve curve(parameters); });
}

template <class Parameters, class Mutate> Parameters with(Parameters p, Mutate mutate) {
    mutate(p);
    return p;
}

TEST(ActiveForceLengthValidation, NamesTheParameterValueAndRange) {
    using P = ActiveForceLengthParameters;
    EXPECT_EQ(errorFor<ActiveForceLengthCurve>(with(P{}, [](P& p) { p.minimum_value = -0.1; })),
              "ActiveForceLengthCurve: minimum_value = -0.1 is out of range; allowed: 0 <= "
              "minimum_value < 1");
    EXPECT_EQ(errorFor<ActiveForceLengthCurve>(
                  with(P{}, [](P& p) { p.min_norm_active_fiber_length = -0.2; })),
              "ActiveForceLengthCurve: min_norm_active_fiber_length = -0.2 is out of range; "
              "allowed: min_norm_active_fiber_length >= 0");
    EXPECT_EQ(errorFor<ActiveForceLengthCurve>(
                  with(P{}, [](P& p) { p.transition_norm_fiber_length = 0.4; })),
              "ActiveForceLengthCurve: transition_norm_fiber_length = 0.4 is out of range; "
              "allowed: transition_norm_fiber_length > min_norm_active_fiber_length = 0.4441");
    EXPECT_EQ(errorFor<ActiveForceLengthCurve>(
                  with(P{}, [](P& p) { p.transition_norm_fiber_length = 1.0; })),
              "ActiveForceLengthCurve: transition_norm_fiber_length = 1 is out of range; allowed: "
              "transition_norm_fiber_length < 1 (the plateau end)");
    EXPECT_EQ(errorFor<ActiveForceLengthCurve>(
                  with(P{}, [](P& p) { p.max_norm_active_fiber_length = 0.95; })),
              "ActiveForceLengthCurve: max_norm_active_fiber_length = 0.95 is out of range; "
              "allowed: max_norm_active_fiber_length > 1.1 (the plateau end 1 plus its two "
              "rounded shoulders of 0.05)");
    EXPECT_EQ(
        errorFor<ActiveForceLengthCurve>(with(P{}, [](P& p) { p.shallow_ascending_slope = 4.0; })),
        "ActiveForceLengthCurve: shallow_ascending_slope = 4 is out of range; allowed: 0 <= "
        "shallow_ascending_slope < (1 - minimum_value) / (1 - transition_norm_fiber_length) "
        "= 3.333333333333333");
}

TEST(ActiveForceLengthValidation, RejectsADescendingLimbShorterThanThePlateauShoulders) {
    // OpenSim accepts 1 < max_norm_active_fiber_length <= 1.1 but then builds a descending limb
    // with an infinite or positive slope; musclesim refuses it.
    EXPECT_EQ(
        errorFor<ActiveForceLengthCurve>(with(
            ActiveForceLengthParameters{}, [](auto& p) { p.max_norm_active_fiber_length = 1.1; })),
        "ActiveForceLengthCurve: max_norm_active_fiber_length = 1.1 is out of range; "
        "allowed: max_norm_active_fiber_length > 1.1 (the plateau end 1 plus its two "
        "rounded shoulders of 0.05)");
}

TEST(ActiveForceLengthValidation, RejectsParametersThatCannotMakeACorner) {
    // Each value is in its range, but a shallow slope this steep, this close to the plateau,
    // leaves tangents that cannot form a C-shaped corner on the shallow ascending limb.
    const std::string message =
        errorFor<ActiveForceLengthCurve>(with(ActiveForceLengthParameters{}, [](auto& p) {
            p.transition_norm_fiber_length = 0.93;
            p.shallow_ascending_slope = 9.0;
        }));
    EXPECT_EQ(message.rfind("ActiveForceLengthCurve: segment 1 from (", 0), 0u) << message;
    EXPECT_NE(message.find("do not make a C-shaped corner"), std::string::npos) << message;
}

TEST(ForceVelocityValidation, NamesTheParameterValueAndRange) {
    using P = ForceVelocityParameters;
    EXPECT_EQ(errorFor<ForceVelocityCurve>(
                  with(P{}, [](P& p) { p.max_eccentric_velocity_force_multiplier = 1.0; })),
              "ForceVelocityCurve: max_eccentric_velocity_force_multiplier = 1 is out of range; "
              "allowed: max_eccentric_velocity_force_multiplier > 1");
    EXPECT_EQ(errorFor<ForceVelocityCurve>(with(P{}, [](P& p) { p.isometric_slope = 0.9; })),
              "ForceVelocityCurve: isometric_slope = 0.9 is out of range; allowed: "
              "isometric_slope > 1");
    EXPECT_EQ(errorFor<ForceVelocityCurve>(with(P{}, [](P& p) { p.concentric_curviness = 1.1; })),
              "ForceVelocityCurve: concentric_curviness = 1.1 is out of range; allowed: 0 <= "
              "concentric_curviness <= 1");
    EXPECT_EQ(errorFor<ForceVelocityCurve>(with(P{}, [](P& p) { p.eccentric_curviness = -0.1; })),
              "ForceVelocityCurve: eccentric_curviness = -0.1 is out of range; allowed: 0 <= "
              "eccentric_curviness <= 1");
    EXPECT_EQ(
        errorFor<ForceVelocityCurve>(with(P{}, [](P& p) { p.concentric_slope_at_vmax = -0.01; })),
        "ForceVelocityCurve: concentric_slope_at_vmax = -0.01 is out of range; allowed: 0 "
        "<= concentric_slope_at_vmax < 1");
    EXPECT_EQ(
        errorFor<ForceVelocityCurve>(with(P{}, [](P& p) { p.concentric_slope_near_vmax = 1.5; })),
        "ForceVelocityCurve: concentric_slope_near_vmax = 1.5 is out of range; allowed: "
        "concentric_slope_at_vmax = 0 < concentric_slope_near_vmax <= 1");
    EXPECT_EQ(
        errorFor<ForceVelocityCurve>(with(P{}, [](P& p) { p.eccentric_slope_at_vmax = 0.4; })),
        "ForceVelocityCurve: eccentric_slope_near_vmax = 0.15 is out of range; allowed: "
        "eccentric_slope_at_vmax = 0.4 <= eccentric_slope_near_vmax < "
        "max_eccentric_velocity_force_multiplier - 1 = 0.3999999999999999");
    EXPECT_EQ(
        errorFor<ForceVelocityCurve>(with(P{}, [](P& p) { p.eccentric_slope_near_vmax = 0.5; })),
        "ForceVelocityCurve: eccentric_slope_near_vmax = 0.5 is out of range; allowed: "
        "eccentric_slope_at_vmax = 0 <= eccentric_slope_near_vmax < "
        "max_eccentric_velocity_force_multiplier - 1 = 0.3999999999999999");
    EXPECT_EQ(errorFor<ForceVelocityCurve>(with(P{},
                                                [](P& p) {
                                                    p.eccentric_slope_at_vmax = -0.1;
                                                    p.eccentric_slope_near_vmax = 0.0;
                                                })),
              "ForceVelocityCurve: eccentric_slope_at_vmax = -0.1 is out of range; allowed: 0 <= "
              "eccentric_slope_at_vmax < max_eccentric_velocity_force_multiplier - 1 = "
              "0.3999999999999999");
}

TEST(ForceVelocityInverseValidation, RequiresStrictlyPositiveEndSlopes) {
    // The plain force-velocity curve accepts end slopes of 0; the inverse cannot (its
    // extrapolation slope would be infinite).
    ForceVelocityParameters p;
    EXPECT_EQ(errorFor<ForceVelocityInverseCurve>(p),
              "ForceVelocityInverseCurve: concentric_slope_at_vmax = 0 is out of range; allowed: 0 "
              "< concentric_slope_at_vmax < 1");
    p.concentric_slope_at_vmax = 0.1;
    EXPECT_EQ(errorFor<ForceVelocityInverseCurve>(p),
              "ForceVelocityInverseCurve: eccentric_slope_at_vmax = 0 is out of range; allowed: 0 "
              "< eccentric_slope_at_vmax < max_eccentric_velocity_force_multiplier - 1 = "
              "0.3999999999999999");
    p = ForceVelocityInverseCurve::defaultParameters();
    p.concentric_slope_near_vmax = 1.0; // allowed for the curve, not for its inverse
    EXPECT_EQ(errorFor<ForceVelocityInverseCurve>(p),
              "ForceVelocityInverseCurve: concentric_slope_near_vmax = 1 is out of range; allowed: "
              "concentric_slope_at_vmax = 0.1 < concentric_slope_near_vmax < 1");
    EXPECT_EQ(errorOf([] {
                  ForceVelocityCurve curve(with(ForceVelocityParameters{}, [](auto& q) {
                      q.concentric_slope_near_vmax = 1.0;
                  }));
              }),
              "(no error)");
}

TEST(FiberForceLengthValidation, NamesTheParameterValueAndRange) {
    using P = FiberForceLengthParameters;
    EXPECT_EQ(
        errorFor<FiberForceLengthCurve>(with(P{}, [](P& p) { p.strain_at_one_norm_force = 0; })),
        "FiberForceLengthCurve: strain_at_one_norm_force = 0 is out of range; allowed: "
        "strain_at_one_norm_force > strain_at_zero_force = 0");
    EXPECT_EQ(errorFor<FiberForceLengthCurve>(with(P{},
                                                   [](P& p) {
                                                       p.stiffness_at_one_norm_force = 1.0;
                                                       p.stiffness_at_low_force = 0.2;
                                                       p.curviness = 0.75;
                                                   })),
              "FiberForceLengthCurve: stiffness_at_one_norm_force = 1 is out of range; allowed: "
              "stiffness_at_one_norm_force > 1 / (strain_at_one_norm_force - strain_at_zero_force) "
              "= 1.4285714285714286");
    EXPECT_EQ(errorFor<FiberForceLengthCurve>(with(P{},
                                                   [](P& p) {
                                                       p.stiffness_at_one_norm_force = 3.0;
                                                       p.stiffness_at_low_force = 2.0;
                                                       p.curviness = 0.75;
                                                   })),
              "FiberForceLengthCurve: stiffness_at_low_force = 2 is out of range; allowed: 0 < "
              "stiffness_at_low_force < 1 / (strain_at_one_norm_force - strain_at_zero_force) = "
              "1.4285714285714286");
    EXPECT_EQ(errorFor<FiberForceLengthCurve>(with(P{},
                                                   [](P& p) {
                                                       p.stiffness_at_one_norm_force = 3.0;
                                                       p.stiffness_at_low_force = 0.2;
                                                       p.curviness = 2.0;
                                                   })),
              "FiberForceLengthCurve: curviness = 2 is out of range; allowed: 0 <= curviness <= 1");
}

TEST(FiberForceLengthValidation, RefusesAPartlyGivenOptionalTrio) {
    FiberForceLengthParameters p;
    p.stiffness_at_one_norm_force = 3.0;
    EXPECT_EQ(
        errorFor<FiberForceLengthCurve>(p),
        "FiberForceLengthCurve: stiffness_at_one_norm_force given but stiffness_at_low_force, "
        "curviness missing; give all of them or none (none derives them from the strain "
        "parameters)");
}

TEST(FiberForceLengthValidation, ReportsTheTrioInUse) {
    const FiberForceLengthCurve derived;
    EXPECT_DOUBLE_EQ(derived.getStiffnessAtOneNormForceInUse(), 2.0 / 0.7);
    EXPECT_EQ(derived.getStiffnessAtLowForceInUse(), 0.2);
    EXPECT_EQ(derived.getCurvinessInUse(), 0.75);
    FiberForceLengthParameters p;
    p.stiffness_at_one_norm_force = 4.0;
    p.stiffness_at_low_force = 0.5;
    p.curviness = 0.25;
    const FiberForceLengthCurve given(p);
    EXPECT_EQ(given.getStiffnessAtOneNormForceInUse(), 4.0);
    // A stiffer curve reaches 1 at the same strain but with a steeper slope there.
    EXPECT_NEAR(given.calcValue(1.7), 1.0, 5e-14); // u solved to 2.2e-14 in x, times slope 4
    EXPECT_NEAR(given.calcDerivative(1.7, 1), 4.0, 1e-11);
}

TEST(TendonForceLengthValidation, NamesTheParameterValueAndRange) {
    using P = TendonForceLengthParameters;
    EXPECT_EQ(
        errorFor<TendonForceLengthCurve>(with(P{}, [](P& p) { p.strain_at_one_norm_force = 0; })),
        "TendonForceLengthCurve: strain_at_one_norm_force = 0 is out of range; allowed: "
        "strain_at_one_norm_force > 0");
    EXPECT_EQ(errorFor<TendonForceLengthCurve>(with(P{},
                                                    [](P& p) {
                                                        p.stiffness_at_one_norm_force = 10.0;
                                                        p.norm_force_at_toe_end = 2.0 / 3.0;
                                                        p.curviness = 0.5;
                                                    })),
              "TendonForceLengthCurve: stiffness_at_one_norm_force = 10 is out of range; allowed: "
              "stiffness_at_one_norm_force > 1 / strain_at_one_norm_force = 20.408163265306122");
    EXPECT_EQ(errorFor<TendonForceLengthCurve>(with(P{},
                                                    [](P& p) {
                                                        p.stiffness_at_one_norm_force = 30.0;
                                                        p.norm_force_at_toe_end = 1.0;
                                                        p.curviness = 0.5;
                                                    })),
              "TendonForceLengthCurve: norm_force_at_toe_end = 1 is out of range; allowed: 0 < "
              "norm_force_at_toe_end < 1");
    EXPECT_EQ(
        errorFor<TendonForceLengthCurve>(with(P{},
                                              [](P& p) {
                                                  p.stiffness_at_one_norm_force = 30.0;
                                                  p.norm_force_at_toe_end = 0.5;
                                                  p.curviness = -1.0;
                                              })),
        "TendonForceLengthCurve: curviness = -1 is out of range; allowed: 0 <= curviness <= 1");
    EXPECT_EQ(errorFor<TendonForceLengthCurve>(with(P{}, [](P& p) { p.curviness = 0.5; })),
              "TendonForceLengthCurve: curviness given but stiffness_at_one_norm_force, "
              "norm_force_at_toe_end missing; give all of them or none (none derives them from "
              "the strain parameters)");
}

TEST(TendonForceLengthValidation, AStifferTendonStillPassesThroughOneAtItsStrain) {
    TendonForceLengthParameters p;
    p.strain_at_one_norm_force = 0.02;
    const TendonForceLengthCurve curve(p);
    EXPECT_NEAR(curve.calcValue(1.02), 1.0, 1e-13);
    EXPECT_DOUBLE_EQ(curve.getStiffnessAtOneNormForceInUse(), 1.375 / 0.02);
    EXPECT_DOUBLE_EQ(curve.getNormForceAtToeEndInUse(), 2.0 / 3.0);
}

TEST(ParameterMessages, ShowTheShortestExactNumber) {
    EXPECT_EQ(formatNumber(0.1), "0.1");
    EXPECT_EQ(formatNumber(0.47 - 0.0259), "0.4441");
    EXPECT_EQ(formatNumber(-2.5e-7), "-2.5e-07");
    EXPECT_EQ(formatNumber(std::numeric_limits<double>::infinity()), "inf");
}

} // namespace
} // namespace musclesim
