// MillardMuscle on its own: OpenSim's configuration rules (and their logging), the three
// formulations' defining relations, the minimum-length clamp, pennation, and energy.

#include "musclesim/physics/MillardMuscle.h"
#include "musclesim/base/ParameterError.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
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

// ---- Configuration resolution (docs/PHYSICS.md §1.2)
// ------------------------------------------------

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
    // The damped model accepts a zero minimum activation (docs/PHYSICS.md §1.2).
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

TEST(MillardFormulations, DampedVelocityIsTheEquilibriumRootAtRandomStates) {
    // The solved ṽ against the root of the residual of docs/PHYSICS.md §5.2 found by bisection over
    // the force-velocity curve's calcValue (independent of the solve in the curve's parameter), at
    // random states from deep shortening to fast lengthening, with damping and pennation varied.
    std::mt19937 random(17);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    double largest_difference = 0.0;
    for (int trial = 0; trial < 2000; ++trial) {
        MillardMuscleParameters p = studyBiceps();
        p.fiber_damping = 0.001 + 0.5 * unit(random);
        p.pennation_angle_at_optimal = 0.6 * unit(random);
        const MillardMuscle muscle("biceps", p);
        // Fiber within ±10% of the study's equilibrium (~0.21 m at L = 0.338 m): the tendon from
        // slack to taut, ṽ from about −1 to far beyond +1.
        const MuscleInputs in{0.01 + unit(random), 0.19 + 0.04 * unit(random),
                              0.32 + 0.04 * unit(random), 0.0};
        const MuscleOutputs out = muscle.calcOutputs(in);
        if (out.clamped) {
            continue;
        }
        const ForceVelocityCurve& f_v = muscle.getForceVelocityCurve();
        const double F_o = p.max_isometric_force, cos_phi = out.cos_pennation_angle;
        const auto residual_N = [&](double v) {
            return F_o *
                       (out.activation * out.active_force_length_multiplier * f_v.calcValue(v) +
                        out.passive_force_multiplier + p.fiber_damping * v) *
                       cos_phi -
                   out.tendon_force_N;
        };
        double lo = -1e6, hi = 1e6; // small damping with pennation reaches ṽ ~ 5e4
        for (int it = 0; it < 200 && hi - lo > 0.0; ++it) {
            const double mid = 0.5 * (lo + hi);
            (residual_N(mid) < 0.0 ? lo : hi) = mid;
        }
        EXPECT_LE(std::abs(residual_N(out.normalized_fiber_velocity)), 1e-10 * F_o) << trial;
        // The residual's slope is at least F_o β cos φ: ṽ is within the tolerance over it.
        const double bound = 1e-10 / (p.fiber_damping * cos_phi) + 1e-14;
        EXPECT_NEAR(out.normalized_fiber_velocity, 0.5 * (lo + hi), bound) << trial;
        largest_difference =
            std::max(largest_difference, std::abs(out.normalized_fiber_velocity - 0.5 * (lo + hi)));
    }
    std::cout << "largest |ṽ − bisected root|: " << largest_difference << "\n";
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

// ---- Solve failures (MuscleSolveError: an integrator rejects the trial step) --------------------

/// The message of the MuscleSolveError `inputs` raise, or "" if none.
std::string solveErrorAt(const MillardMuscle& muscle, const MuscleInputs& inputs) {
    try {
        muscle.calcOutputs(inputs);
    } catch (const MuscleSolveError& e) {
        return e.what();
    }
    return "";
}

TEST(MillardSolveErrors, ANonFiniteStateStopsTheDampedNewtonWithItsResidual) {
    // A trial stage that diverged hands the muscle a non-finite fiber length. (A search of 2e6
    // random finite states, damping 0.001-0.5 and pennation 0-0.6, found none where the Newton
    // misses its tolerance in 20 iterations: its slope is at least F_o β cos φ.)
    const MillardMuscle muscle("biceps", studyBiceps());
    const std::string message = solveErrorAt(muscle, {0.5, std::nan(""), 0.338, 0.0});
    EXPECT_EQ(message, "biceps: fiber-velocity Newton cannot start from this state (residual nan "
                       "N, activation 0.5, fiber length nan m)");
    EXPECT_EQ(solveErrorAt(muscle, {0.5, 0.21, 0.338, 0.0}), ""); // the same muscle, a real state
}

TEST(MillardSolveErrors, TheUndampedVelocityIsUndefinedAtANonFiniteState) {
    MillardMuscleParameters p = studyBiceps();
    p.fiber_damping = 0.0;
    const MillardMuscle muscle("biceps", p);
    const std::string message = solveErrorAt(muscle, {0.5, std::nan(""), 0.338, 0.0});
    EXPECT_EQ(message, "biceps: the undamped fiber velocity is undefined (cos pennation 1, "
                       "activation 0.5, active force-length nan)");
    EXPECT_EQ(solveErrorAt(muscle, {0.5, 0.21, 0.338, 0.0}), "");
}

// ---- Stiffnesses and powers against differences -------------------------------------------------

TEST(MillardStiffness, FiberStiffnessIsTheForceLengthSlopeAtRest) {
    // A rigid tendon at rest (path speed 0): ṽ = 0 and f_V = 1, so the fiber's stiffness is the
    // slope of its force in its length, and along the tendon the slope of F cos φ in l cos φ.
    MillardMuscleParameters p = studyBiceps();
    p.ignore_tendon_compliance = true;
    p.pennation_angle_at_optimal = 0.3;
    const MillardMuscle muscle("biceps", p);
    const double h = 1e-6; // central difference: rounding ~ε F / h, ~1e-9 relative
    // Normalized fiber lengths 0.86, 1.09, 1.20: on both sides of l̃ = 1, not at it, where f_L
    // peaks and the stiffness nearly vanishes (a relative comparison there measures rounding).
    for (double L : {0.40, 0.48, 0.52}) {
        const MuscleOutputs at = muscle.calcOutputs({0.6, 0.0, L, 0.0});
        const MuscleOutputs longer = muscle.calcOutputs({0.6, 0.0, L + h, 0.0});
        const MuscleOutputs shorter = muscle.calcOutputs({0.6, 0.0, L - h, 0.0});
        const double k_fiber = (longer.fiber_force_N - shorter.fiber_force_N) /
                               (longer.fiber_length_m - shorter.fiber_length_m);
        const double k_along =
            (longer.fiber_force_along_tendon_N - shorter.fiber_force_along_tendon_N) /
            (longer.fiber_length_along_tendon_m - shorter.fiber_length_along_tendon_m);
        std::cout << "[ measured ] L " << L << ": fiber " << at.fiber_stiffness_Npm / k_fiber - 1
                  << ", along tendon " << at.fiber_stiffness_along_tendon_Npm / k_along - 1 << "\n";
        // Measured within 1.6e-9 relative; bound ~10x (a missing pennation term is ~10%).
        EXPECT_NEAR(at.fiber_stiffness_Npm, k_fiber, 2e-8 * std::abs(k_fiber)) << L;
        EXPECT_NEAR(at.fiber_stiffness_along_tendon_Npm, k_along, 2e-8 * std::abs(k_along)) << L;
        EXPECT_EQ(at.muscle_stiffness_Npm, at.fiber_stiffness_along_tendon_Npm);
    }
}

TEST(MillardStiffness, TendonStiffnessIsTheTendonForceSlopeAndMuscleStiffnessTheirSeriesSum) {
    const MillardMuscle muscle("biceps", studyBiceps());
    const double a = 0.6, h = 1e-7;
    for (double L : {0.33, 0.34, 0.36}) {
        // The tendon alone: the fiber state held, the path stretched.
        const double l = muscle.calcInitialEquilibrium(a, L).fiber_length_m;
        const MuscleOutputs at = muscle.calcOutputs({a, l, L, 0.0});
        const double k_tendon = (muscle.calcOutputs({a, l, L + h, 0.0}).tendon_force_N -
                                 muscle.calcOutputs({a, l, L - h, 0.0}).tendon_force_N) /
                                (2 * h);
        // Fiber and tendon together, kept in static equilibrium as the path stretches: the
        // tendon force's slope in the path length is the series stiffness k_F k_T / (k_F + k_T).
        const double k_muscle = (muscle.calcInitialEquilibrium(a, L + h).tendon_force_N -
                                 muscle.calcInitialEquilibrium(a, L - h).tendon_force_N) /
                                (2 * h);
        std::cout << "[ measured ] L " << L << ": tendon " << at.tendon_stiffness_Npm / k_tendon - 1
                  << ", muscle " << at.muscle_stiffness_Npm / k_muscle - 1 << "\n";
        // Measured within 1.2e-9 (tendon) and 5.2e-8 (muscle, through two equilibrium solves at
        // 1e-8 F_o) relative; bounds ~10x.
        EXPECT_NEAR(at.tendon_stiffness_Npm, k_tendon, 1e-8 * k_tendon) << L;
        EXPECT_NEAR(at.muscle_stiffness_Npm, k_muscle, 5e-7 * k_muscle) << L;
        EXPECT_LT(at.muscle_stiffness_Npm,
                  std::min(at.tendon_stiffness_Npm, at.fiber_stiffness_along_tendon_Npm));
    }
}

TEST(MillardPower, ThePowersBalanceAndTheElasticOnesDrainTheStoredEnergy) {
    MillardMuscleParameters p = studyBiceps();
    p.pennation_angle_at_optimal = 0.2;
    const MillardMuscle muscle("biceps", p);
    // Beyond optimal length (passive force ~2 N) with the fiber 1 mm longer than in static
    // equilibrium: the tendon is taut and the fiber shortens, so every term is at work.
    const double L = 0.5;
    const double l = muscle.calcInitialEquilibrium(0.5, L).fiber_length_m + 0.001;
    for (double speed : {-0.3, 0.0, 0.25}) {
        const MuscleOutputs out = muscle.calcOutputs({0.5, l, L, speed});
        // The path's power into the muscle is what the fiber (active and damping, passive) and
        // the tendon absorb: −T L̇ = −(F_act + F_d) v − F_PE v − T v_T, to the velocity solve.
        const double absorbed =
            out.fiber_active_power_W + out.fiber_passive_power_W + out.tendon_power_W;
        // The elastic powers are minus the rate of the stored energy along (l̇, L̇).
        const double dt = 1e-7;
        const double dE_dt =
            (muscle.calcPotentialEnergy(l + dt * out.fiber_velocity_mps, L + dt * speed) -
             muscle.calcPotentialEnergy(l - dt * out.fiber_velocity_mps, L - dt * speed)) /
            (2 * dt);
        std::cout << "[ measured ] speed " << speed << ": balance " << out.muscle_power_W - absorbed
                  << " W, elastic " << out.fiber_passive_power_W + out.tendon_power_W + dE_dt
                  << " W\n";
        // The balance holds to the velocity solve's force tolerance (1e-10 F_o) times the fiber
        // speed along the tendon (measured 4e-11 W).
        EXPECT_NEAR(out.muscle_power_W, absorbed,
                    1e-10 * 109.0 * std::abs(out.fiber_velocity_along_tendon_mps))
            << speed;
        // Measured within 4.7e-9 W of ~10 W; bound ~10x.
        EXPECT_NEAR(out.fiber_passive_power_W + out.tendon_power_W, -dE_dt, 5e-8) << speed;
    }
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
