// MillardMuscle on its own: OpenSim's configuration rules (and their logging), the three
// formulations' defining relations, the minimum-length clamp, pennation, and energy.

#include "musclesim/physics/MillardMuscle.h"
#include "musclesim/physics/ParameterError.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace musclesim {
namespace {

MillardMuscleParameters studyBiceps() {
    MillardMuscleParameters p;
    p.max_isometric_force = 109.0;
    p.optimal_fiber_length = 0.34;
    p.tendon_slack_length = 0.125;
    return p;
}

// ---- Configuration resolution (MODEL_SPEC §1.3) ------------------------------------------------

TEST(MillardConfiguration, DampedDefaultResolvesTheActiveForceLengthFloorToZero) {
    // The physics core logs nothing (it cannot: musclesim::physics does not link the log);
    // the notes carry their messages and MuscleForce reports them.
    const MillardMuscle muscle("biceps", studyBiceps());
    EXPECT_EQ(muscle.getFormulation(), MillardFormulation::ElasticDamped);
    EXPECT_EQ(muscle.getParameters().active_force_length.minimum_value, 0.0);
    ASSERT_EQ(muscle.getConfigurationNotes().size(), 1u);
    const ConfigurationNote& note = muscle.getConfigurationNotes()[0];
    EXPECT_EQ(note.property, "ActiveForceLengthCurve.minimum_value");
    EXPECT_EQ(note.given, 0.1);
    EXPECT_EQ(note.resolved, 0.0);
    EXPECT_FALSE(note.overrides_explicit_value); // a default quietly resolved: information
    EXPECT_EQ(note.message, "biceps: ActiveForceLengthCurve.minimum_value 0.1 is used as 0: the "
                            "damped elastic-tendon muscle uses an active force-length floor of 0");
}

TEST(MillardConfiguration, OverridingAnExplicitValueIsAWarningThatNamesIt) {
    MillardMuscleParameters p = studyBiceps();
    p.active_force_length.minimum_value = 0.3;
    p.explicitly_set = {"ActiveForceLengthCurve.minimum_value"};
    const MillardMuscle muscle("biceps", p);
    ASSERT_EQ(muscle.getConfigurationNotes().size(), 1u);
    EXPECT_EQ(muscle.getConfigurationNotes()[0].message,
              "biceps: ActiveForceLengthCurve.minimum_value 0.3 (set explicitly) "
              "is used as 0: the damped elastic-tendon muscle uses an active "
              "force-length floor of 0");
    EXPECT_TRUE(muscle.getConfigurationNotes()[0].overrides_explicit_value);
}

TEST(MillardConfiguration, SmallDampingSelectsTheUndampedModelAndItsCurves) {
    MillardMuscleParameters p = studyBiceps();
    p.fiber_damping = 0.0005;
    const MillardMuscle muscle("biceps", p);
    EXPECT_EQ(muscle.getFormulation(), MillardFormulation::ElasticUndamped);
    const auto& resolved = muscle.getParameters();
    EXPECT_EQ(resolved.fiber_damping, 0.0);
    EXPECT_EQ(resolved.active_force_length.minimum_value, 0.1);
    EXPECT_EQ(resolved.force_velocity.concentric_slope_at_vmax, 0.125);
    EXPECT_DOUBLE_EQ(resolved.force_velocity.eccentric_slope_at_vmax, 0.075);
    // Damping and both end slopes changed (the floor 0.1 already met the rule).
    EXPECT_EQ(muscle.getConfigurationNotes().size(), 3u);
}

TEST(MillardConfiguration, RigidTendonTakesTheDampedBranch) {
    MillardMuscleParameters p = studyBiceps();
    p.ignore_tendon_compliance = true;
    p.fiber_damping = 0.0;
    const MillardMuscle muscle("biceps", p);
    EXPECT_EQ(muscle.getFormulation(), MillardFormulation::RigidTendon);
    EXPECT_EQ(muscle.getParameters().active_force_length.minimum_value, 0.0);
    EXPECT_FALSE(muscle.hasFiberLengthState());
}

TEST(MillardConfiguration, RefusesWhatOpenSimRefuses) {
    auto errorOf = [](const MillardMuscleParameters& p) {
        try {
            MillardMuscle muscle("biceps", p);
        } catch (const InvalidParameterError& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    MillardMuscleParameters p = studyBiceps();
    p.fiber_damping = 0.0;
    p.activation.minimum_activation = 0.005;
    EXPECT_EQ(errorOf(p), "biceps: minimum_activation = 0.005 is out of range; allowed: "
                          "minimum_activation >= 0.01 for the undamped elastic-tendon muscle "
                          "(fiber_damping < 0.001)");
    p = studyBiceps();
    p.min_control = 0.0;
    EXPECT_EQ(errorOf(p), "biceps: min_control = 0 is out of range; allowed: min_control >= "
                          "minimum_activation = 0.01");
    p = studyBiceps();
    p.max_isometric_force = -5.0;
    EXPECT_EQ(errorOf(p), "biceps: max_isometric_force = -5 is out of range; allowed: "
                          "max_isometric_force > 0 N");
    p = studyBiceps();
    p.optimal_fiber_length = 0.0;
    EXPECT_EQ(errorOf(p), "biceps: optimal_fiber_length = 0 is out of range; allowed: "
                          "optimal_fiber_length > 0 m");
    p = studyBiceps();
    p.pennation_angle_at_optimal = 1.6;
    EXPECT_EQ(errorOf(p), "biceps: pennation_angle_at_optimal = 1.6 is out of range; allowed: 0 "
                          "<= pennation_angle_at_optimal < pi/2 rad");
    p = studyBiceps();
    p.force_velocity.concentric_slope_near_vmax = 1e-9;
    EXPECT_EQ(errorOf(p), "biceps: ForceVelocityCurve.concentric_slope_near_vmax = 1e-09 is out "
                          "of range; allowed: concentric_slope_near_vmax >= 1.49e-8");
    // The damped model accepts a zero minimum activation (MODEL_SPEC §13).
    p = studyBiceps();
    p.activation.minimum_activation = 0.0;
    p.min_control = 0.0;
    EXPECT_EQ(errorOf(p), "(no error)");
}

// ---- The formulations ---------------------------------------------------------------------------

TEST(MillardFormulations, UndampedVelocityComesFromTheInverseCurve) {
    MillardMuscleParameters p = studyBiceps();
    p.fiber_damping = 0.0;
    const MillardMuscle muscle("biceps", p);
    for (double speed : {-0.5, -0.1, 0.0, 0.2}) {
        const MuscleOutputs out = muscle.calcOutputs({0.6, 0.2, 0.338, speed});
        // With default parameters f_V and its inverse are exact mutual inverses, so the velocity
        // reproduces the multiplier and the fiber balances the tendon (to the u-solves, 1e-12).
        EXPECT_NEAR(muscle.getForceVelocityCurve().calcValue(out.normalized_fiber_velocity),
                    out.force_velocity_multiplier, 1e-12);
        EXPECT_NEAR(out.equilibrium_residual_N, 0.0, 1e-10);
        EXPECT_EQ(out.passive_fiber_damping_force_N, 0.0);
    }
}

TEST(MillardFormulations, DampedVelocityBalancesFiberAndTendon) {
    const MillardMuscle muscle("biceps", studyBiceps());
    // A fiber shorter than its equilibrium: the tendon is stretched and the fiber must lengthen
    // (and vice versa); the solved velocity balances the forces within 1e-10 F_o.
    const MuscleOutputs lengthening = muscle.calcOutputs({0.3, 0.205, 0.338, 0.0});
    const MuscleOutputs shortening = muscle.calcOutputs({0.3, 0.215, 0.338, 0.0});
    EXPECT_GT(lengthening.fiber_velocity_mps, 0.0);
    EXPECT_LT(shortening.fiber_velocity_mps, 0.0);
    for (const MuscleOutputs& out : {lengthening, shortening}) {
        EXPECT_LE(std::abs(out.equilibrium_residual_N), 1e-10 * 109.0);
        EXPECT_DOUBLE_EQ(out.passive_fiber_damping_force_N,
                         109.0 * 0.1 * out.normalized_fiber_velocity);
        EXPECT_DOUBLE_EQ(out.fiber_length_derivative_mps, out.fiber_velocity_mps);
    }
}

TEST(MillardFormulations, RigidTendonSaturatesDampingSoTheFiberNeverPushes) {
    MillardMuscleParameters p = studyBiceps();
    p.ignore_tendon_compliance = true;
    const MillardMuscle muscle("biceps", p);
    // Path shortening at 20 optimal lengths per second, beyond v_max: f_V = 0 and damping would
    // make the fiber force negative.
    const MuscleOutputs out = muscle.calcOutputs({0.05, 0.0, 0.338, -20.0 * 0.34});
    EXPECT_EQ(out.fiber_force_N, 0.0);
    EXPECT_EQ(out.tendon_force_N, 0.0);
    EXPECT_DOUBLE_EQ(out.passive_fiber_damping_force_N,
                     -out.active_fiber_force_N - out.passive_fiber_elastic_force_N);
    EXPECT_DOUBLE_EQ(out.tendon_length_m, 0.125); // the tendon is at slack
    // A moderate speed: the tendon carries the fiber force along the tendon.
    const MuscleOutputs slow = muscle.calcOutputs({0.5, 0.0, 0.338, -0.1});
    EXPECT_GT(slow.fiber_force_N, 0.0);
    EXPECT_EQ(slow.tendon_force_N, slow.fiber_force_along_tendon_N);
    EXPECT_EQ(slow.tendon_stiffness_Npm, std::numeric_limits<double>::infinity());
}

TEST(MillardFormulations, FiberAtMinimumLengthAndShorteningIsClamped) {
    const MillardMuscle muscle("biceps", studyBiceps());
    const double l_min = muscle.getMinimumFiberLength();
    // A path so short the tendon is slack: the fiber state is below l_min and shortening.
    const MuscleOutputs out = muscle.calcOutputs({0.5, l_min * 0.9, l_min + 0.124, -0.1});
    EXPECT_TRUE(out.clamped);
    EXPECT_EQ(out.fiber_length_m, l_min); // the state below l_min is used as l_min
    EXPECT_EQ(out.fiber_velocity_mps, 0.0);
    EXPECT_EQ(out.fiber_length_derivative_mps, 0.0);
    EXPECT_EQ(out.force_velocity_multiplier, 1.0);
    EXPECT_EQ(out.fiber_force_N, 0.0);
    EXPECT_EQ(out.tendon_velocity_mps, -0.1);
    // The tendon force is not clamped (here the tendon is slack, so it is 0 anyway).
    EXPECT_EQ(out.tendon_force_N,
              109.0 * muscle.getTendonForceLengthCurve().calcValue(out.normalized_tendon_length));
}

TEST(MillardFormulations, PennatedFiberKeepsItsHeight) {
    MillardMuscleParameters p = studyBiceps();
    p.pennation_angle_at_optimal = 0.3;
    const MillardMuscle muscle("biceps", p);
    const double height = 0.34 * std::sin(0.3);
    for (double l : {0.2, 0.3, 0.4}) {
        const MuscleOutputs out = muscle.calcOutputs({0.5, l, 0.45, 0.0});
        EXPECT_NEAR(l * std::sin(out.pennation_angle_rad), height, 1e-15);
        EXPECT_NEAR(out.tendon_length_m, 0.45 - l * std::cos(out.pennation_angle_rad), 1e-15);
        EXPECT_LE(std::abs(out.equilibrium_residual_N), 1e-10 * 109.0);
    }
    // ∂φ/∂l against a central difference (h = 1e-7: error ~h² φ''' + ε/h ~ 1e-9 relative).
    const FixedWidthPennation& pennation = muscle.getPennation();
    const double l = 0.3, h = 1e-7;
    EXPECT_NEAR(pennation.calcPennationAngleLengthDerivative(l),
                (pennation.calcPennationAngle(l + h) - pennation.calcPennationAngle(l - h)) /
                    (2 * h),
                1e-7);
}

// ---- Initial equilibrium and energy -------------------------------------------------------------

TEST(MillardEquilibrium, ConvergesAcrossActivationsAndLengths) {
    const MillardMuscle muscle("biceps", studyBiceps());
    for (double a = 0.01; a <= 1.0; a += 0.09) {
        for (double L = 0.30; L <= 0.52; L += 0.02) {
            const EquilibriumResult r = muscle.calcInitialEquilibrium(a, L);
            ASSERT_EQ(r.status, EquilibriumResult::Status::Converged) << a << " " << L;
            EXPECT_LT(std::abs(r.residual_N), 1e-8 * 109.0);
        }
    }
}

TEST(MillardEquilibrium, TendonForceIsTheDerivativeOfStoredEnergy) {
    // With the fiber held (no pennation), stretching the path by dL stretches the tendon by dL,
    // so d(energy)/dL = tendon force (the potential-energy integral and the curve agree).
    const MillardMuscle muscle("biceps", studyBiceps());
    const double fiber = 0.21, h = 1e-7; // central difference: error ~h² T'' + ε E / h ~ 1e-8 N
    for (double L : {0.336, 0.338, 0.34}) {
        const double de_dL =
            (muscle.calcPotentialEnergy(fiber, L + h) - muscle.calcPotentialEnergy(fiber, L - h)) /
            (2 * h);
        EXPECT_NEAR(de_dL, muscle.calcOutputs({0.5, fiber, L, 0.0}).tendon_force_N, 1e-6) << L;
    }
}

} // namespace
} // namespace musclesim
