// The reflex laws against values computed by hand at given sensor inputs, each clipping and
// threshold case included, and their parameter checks.

#include "musclesim/physics/reflexes/ReflexLaw.h"
#include "musclesim/base/ParameterError.h"

#include <gtest/gtest.h>

#include <limits>

namespace musclesim {
namespace {

// The study's biceps: l_o 0.34 m, v_max 10 l_o/s, F_o 109 N.
const MuscleScales kBiceps{0.34, 10.0, 109.0};

ReflexInputs withMtuSpeed(double speed_mps) {
    ReflexInputs in;
    in.mtu_lengthening_speed_mps = speed_mps;
    return in;
}

TEST(ToyReflexLaw, IsGainTimesLengtheningSpeedOverOptimalLengthTimesVmax) {
    const ToyReflexLaw law({2.0});
    // 0.17 m/s lengthening = 0.05 l_o v_max: 2 × 0.05 = 0.1.
    EXPECT_DOUBLE_EQ(law.calcExcitation(withMtuSpeed(0.17), kBiceps), 0.1);
    // Shortening adds nothing (OpenSim's ½(|v| + v)); nor does rest.
    EXPECT_EQ(law.calcExcitation(withMtuSpeed(-0.5), kBiceps), 0.0);
    EXPECT_EQ(law.calcExcitation(withMtuSpeed(0.0), kBiceps), 0.0);
    // Fiber velocity, force and joint values are not what it reads.
    ReflexInputs other = withMtuSpeed(0.034);
    other.fiber_velocity_mps = 5.0;
    other.tendon_force_N = 100.0;
    other.joint_speed_radps = 3.0;
    EXPECT_DOUBLE_EQ(law.calcExcitation(other, kBiceps), 2.0 * 0.034 / 3.4);
    EXPECT_DOUBLE_EQ(ToyReflexLaw().getGain(), 1.0); // OpenSim's default
    for (int k = 0; k < kNumReflexInputs; ++k) {     // what its delay lines are made for
        const auto input = static_cast<ReflexInput>(k);
        EXPECT_EQ(law.readsInput(input), input == ReflexInput::MtuLengtheningSpeed) << k;
    }
}

StretchThresholdLaw::Parameters tsrt(double sign) {
    StretchThresholdLaw::Parameters p;
    p.coordinate = "elbow_coord_0";
    p.stretch_sign = sign;
    p.gain = 0.5;
    p.threshold_rad = 1.0;
    p.velocity_sensitivity_s = 0.25;
    return p;
}

ReflexInputs atJoint(double angle_rad, double speed_radps) {
    ReflexInputs in;
    in.joint_angle_rad = angle_rad;
    in.joint_speed_radps = speed_radps;
    return in;
}

TEST(StretchThresholdLaw, ActsBeyondTheDynamicThresholdInTheStretchingDirection) {
    // Stretched by increasing q: x = q.
    const StretchThresholdLaw up(tsrt(+1.0));
    EXPECT_DOUBLE_EQ(up.calcExcitation(atJoint(1.2, 0.0), kBiceps), 0.5 * 0.2); // tonic
    EXPECT_EQ(up.calcExcitation(atJoint(0.8, 0.0), kBiceps), 0.0);              // below λ
    // Stretching at 2 rad/s lowers the threshold by μ·ẋ = 0.5 rad: 0.8 − 1 + 0.5 = 0.3.
    EXPECT_DOUBLE_EQ(up.calcExcitation(atJoint(0.8, 2.0), kBiceps), 0.5 * 0.3);
    // Shortening raises it: 1.2 − 1 − 0.25 × 2 < 0.
    EXPECT_EQ(up.calcExcitation(atJoint(1.2, -2.0), kBiceps), 0.0);
    // Stretched by decreasing q (an elbow flexor, q = flexion): the reflex acts below λ = 1 rad.
    const StretchThresholdLaw down(tsrt(-1.0));
    EXPECT_DOUBLE_EQ(down.calcExcitation(atJoint(0.8, 0.0), kBiceps), 0.5 * 0.2);
    EXPECT_EQ(down.calcExcitation(atJoint(1.2, 0.0), kBiceps), 0.0);
    // Extending at 2 rad/s (q̇ = −2) starts it 0.5 rad early; flexing delays it.
    EXPECT_DOUBLE_EQ(down.calcExcitation(atJoint(1.2, -2.0), kBiceps), 0.5 * 0.3);
    EXPECT_EQ(down.calcExcitation(atJoint(0.8, 2.0), kBiceps), 0.0);
    EXPECT_EQ(up.getCoordinate(), "elbow_coord_0");
    EXPECT_TRUE(up.readsInput(ReflexInput::JointAngle));
    EXPECT_TRUE(up.readsInput(ReflexInput::JointSpeed));
    EXPECT_FALSE(up.readsInput(ReflexInput::FiberLength));
}

TEST(MuscleReflexLaw, SumsItsTermsClippingThoseThatMayNotBeNegative) {
    MuscleReflexLaw::Parameters p;
    p.C0 = 0.05;
    p.KL = 0.4; // L0 = 1, may be negative (SCONE's defaults)
    p.KV = 0.1; // V0 = 0, may not
    p.KF = 0.2; // F0 = 0, may be negative
    p.F0 = 0.5;
    const MuscleReflexLaw law(p);
    EXPECT_TRUE(law.readsInput(ReflexInput::FiberLength));
    EXPECT_TRUE(law.readsInput(ReflexInput::TendonForce));
    EXPECT_FALSE(law.readsInput(ReflexInput::MtuLength));
    ReflexInputs in;
    in.fiber_length_m = 0.34 * 1.1;   // L = 1.1
    in.fiber_velocity_mps = 0.34 * 2; // V = 2 l_o/s
    in.tendon_force_N = 109.0 * 0.75; // F = 0.75
    EXPECT_NEAR(law.calcExcitation(in, kBiceps), 0.05 + 0.4 * 0.1 + 0.1 * 2 + 0.2 * 0.25, 1e-15);
    // Shortening: the velocity term is clipped to 0; a short fiber and a small force subtract.
    in.fiber_length_m = 0.34 * 0.9;
    in.fiber_velocity_mps = -0.34;
    in.tendon_force_N = 109.0 * 0.25;
    EXPECT_NEAR(law.calcExcitation(in, kBiceps), 0.05 - 0.4 * 0.1 + 0.0 - 0.2 * 0.25, 1e-15);
    // With every term non-negative only: the length and force terms are clipped too.
    p.allow_neg_L = p.allow_neg_F = false;
    EXPECT_DOUBLE_EQ(MuscleReflexLaw(p).calcExcitation(in, kBiceps), 0.05);
    // A negative velocity term where allowed.
    p.allow_neg_V = true;
    EXPECT_NEAR(MuscleReflexLaw(p).calcExcitation(in, kBiceps), 0.05 - 0.1, 1e-15);
}

TEST(ForceFeedbackLaw, SwitchesForceAndForceRateFeedbackOnAboveTheirThresholds) {
    ForceFeedbackLaw::Parameters p;
    p.force_gain = 0.5;
    p.force_threshold = 0.2;
    p.rate_gain = 2.0;
    p.rate_threshold_per_s = 0.0;
    p.switch_sharpness = 100.0;
    const ForceFeedbackLaw law(p);
    ReflexInputs in;
    // F̃ = 0.5, well above 0.2: H = ½ tanh(30) + ½ = 1 to 1e-26; no rate.
    in.tendon_force_N = 0.5 * 109.0;
    EXPECT_NEAR(law.calcExcitation(in, kBiceps), 0.5 * 0.5 + 2.0 * 0.0, 1e-15);
    // At the threshold the switch is half on.
    in.tendon_force_N = 0.2 * 109.0;
    EXPECT_NEAR(law.calcExcitation(in, kBiceps), 0.5 * 0.2 * 0.5, 1e-15);
    // Well below it, off: ½ tanh(−15) + ½ = 4.7e-14.
    in.tendon_force_N = 0.05 * 109.0;
    EXPECT_NEAR(law.calcExcitation(in, kBiceps), 0.0, 1e-14);
    // A rising force (3 F_o/s) adds the rate term; a falling one does not.
    in.tendon_force_rate_Nps = 3.0 * 109.0;
    EXPECT_NEAR(law.calcExcitation(in, kBiceps), 2.0 * 3.0, 1e-12);
    in.tendon_force_rate_Nps = -3.0 * 109.0;
    EXPECT_NEAR(law.calcExcitation(in, kBiceps), 0.0, 1e-12);
    EXPECT_TRUE(law.readsInput(ReflexInput::TendonForce));
    EXPECT_TRUE(law.readsInput(ReflexInput::TendonForceRate));
    EXPECT_FALSE(law.readsInput(ReflexInput::FiberLength));
    p.rate_gain = 0.0;
    EXPECT_FALSE(ForceFeedbackLaw(p).readsInput(ReflexInput::TendonForceRate));
    p.switch_sharpness = 0.0;
    EXPECT_THROW(ForceFeedbackLaw{p}, InvalidParameterError);
}

TEST(ReflexLaws, RefuseBadParametersNamingThem) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(ToyReflexLaw({-1.0}), InvalidParameterError);
    EXPECT_THROW(ToyReflexLaw({nan}), InvalidParameterError);
    auto p = tsrt(1.0);
    p.stretch_sign = 0.5;
    EXPECT_THROW(StretchThresholdLaw{p}, InvalidParameterError);
    p = tsrt(1.0);
    p.velocity_sensitivity_s = -0.1;
    try {
        StretchThresholdLaw law(p);
        FAIL() << "accepted a negative mu";
    } catch (const InvalidParameterError& e) {
        EXPECT_EQ(std::string(e.what()), "stretch-threshold reflex: mu = -0.1 is out of range; "
                                         "allowed: finite, >= 0 s");
    }
    p = tsrt(1.0);
    p.coordinate.clear();
    EXPECT_THROW(StretchThresholdLaw{p}, InvalidParameterError);
    MuscleReflexLaw::Parameters m;
    m.KF = std::numeric_limits<double>::infinity();
    EXPECT_THROW(MuscleReflexLaw{m}, InvalidParameterError);
}

TEST(SpindleTendonOrganLaw, SpindleDriveLessTendonOrganInhibitionClampedToTheUnitRange) {
    SpindleTendonOrganLaw::Parameters p;
    p.velocity_gain = 2.0;
    p.velocity_exponent = 0.5;
    p.length_gain = 3.0;
    p.length_threshold = 1.1;
    p.force_gain = 4.0;
    p.force_threshold = 0.1;
    const SpindleTendonOrganLaw law(p);
    const double scale_mps = kBiceps.optimal_fiber_length_m * kBiceps.max_contraction_velocity;
    ReflexInputs in;
    in.fiber_velocity_mps = 0.04 * scale_mps;                  // v̂ = 0.04: sqrt 0.2
    in.fiber_length_m = 1.15 * kBiceps.optimal_fiber_length_m; // 0.05 past l₀
    in.tendon_force_N = 0.12 * kBiceps.max_isometric_force_N;  // 0.02 past F₀
    // 2·0.2 + 3·0.05 − 4·0.02 = 0.4 + 0.15 − 0.08
    EXPECT_NEAR(law.calcExcitation(in, kBiceps), 0.47, 1e-14);
    ReflexInputs shortening = in;
    shortening.fiber_velocity_mps = -in.fiber_velocity_mps; // spindles silent when shortening
    EXPECT_NEAR(law.calcExcitation(shortening, kBiceps), 0.15 - 0.08, 1e-14);
    ReflexInputs short_fiber = in;
    short_fiber.fiber_length_m = 1.0 * kBiceps.optimal_fiber_length_m; // below l₀: no length term
    EXPECT_NEAR(law.calcExcitation(short_fiber, kBiceps), 0.4 - 0.08, 1e-14);
    ReflexInputs low_force = in;
    low_force.tendon_force_N = 0.05 * kBiceps.max_isometric_force_N; // below F₀: no inhibition
    EXPECT_NEAR(law.calcExcitation(low_force, kBiceps), 0.55, 1e-14);
    ReflexInputs high_force = in;
    high_force.tendon_force_N = 0.3 * kBiceps.max_isometric_force_N; // inhibition 0.8 > drive
    EXPECT_EQ(law.calcExcitation(high_force, kBiceps), 0.0);
    ReflexInputs fast = low_force;
    fast.fiber_velocity_mps = 0.5 * scale_mps; // 2·0.707 + 0.15 > 1
    EXPECT_EQ(law.calcExcitation(fast, kBiceps), 1.0);
    EXPECT_TRUE(law.readsInput(ReflexInput::FiberVelocity));
    EXPECT_TRUE(law.readsInput(ReflexInput::TendonForce));
    EXPECT_FALSE(law.readsInput(ReflexInput::MtuLengtheningSpeed));
    p.length_gain = 0.0;
    EXPECT_FALSE(SpindleTendonOrganLaw(p).readsInput(ReflexInput::FiberLength));
    p.velocity_exponent = 1.5;
    try {
        SpindleTendonOrganLaw bad(p);
        FAIL() << "accepted an exponent of 1.5";
    } catch (const InvalidParameterError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "spindle and tendon-organ reflex: velocity_exponent = 1.5 is out of range; "
                  "allowed: 0 < velocity_exponent <= 1");
    }
    p.velocity_exponent = 0.5;
    p.force_gain = -1.0;
    EXPECT_THROW(SpindleTendonOrganLaw{p}, InvalidParameterError);
}

} // namespace
} // namespace musclesim
