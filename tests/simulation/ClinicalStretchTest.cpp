// The virtual stretch test measures what the reflex law implies: with a delayed TSRT law alone,
// the onset angles regressed against speed give back λ and μ; the reflex torque rises with speed;
// a reflex that never fires leaves the run bit for bit the passive one; with the motor's torque
// balanced against the muscle's in the holds. Bad input is refused by name.

#include "musclesim/simulation/ClinicalStretch.h"
#include "musclesim/base/ParameterError.h"
#include "musclesim/io/OsimReader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace musclesim {
namespace {

constexpr double kDeg = M_PI / 180.0;
const std::string kStudyArm = std::string(MUSCLESIM_MODELS_DIR) + "/study_arm.osim";

// A stroke-typical spastic biceps (Calota, Feldman and Levin 2008: TSRT 33-88°, μ 0.13-0.36 s).
constexpr double kThreshold_rad = 40.0 * kDeg;
constexpr double kSensitivity_s = 0.25;
constexpr double kGain_per_rad = 1.0;
constexpr double kDelay_s = 0.03;

ModelSpec armWithTsrt(double threshold_rad = kThreshold_rad) {
    ModelSpec spec = io::readOsimFile(kStudyArm);
    StretchThresholdLaw::Parameters p;
    p.coordinate = "elbow_coord_0";
    p.stretch_sign = -1.0; // extending the elbow stretches the biceps
    p.threshold_rad = threshold_rad;
    p.velocity_sensitivity_s = kSensitivity_s;
    p.gain = kGain_per_rad;
    spec.muscles[0].reflexes.push_back(
        {"tsrt", std::make_shared<StretchThresholdLaw>(p), kDelay_s});
    return spec;
}

ClinicalStretchOptions fastOptions(std::vector<double> speeds_degps) {
    ClinicalStretchOptions options;
    options.speeds_radps.clear();
    for (double speed : speeds_degps) {
        options.speeds_radps.push_back(speed * kDeg);
    }
    options.hold_after_s = 0.2;
    options.simulation.output_interval_s = 0.001;
    options.simulation.accuracy = 1e-7;
    options.simulation.integrator = IntegratorKind::BogackiShampineRosenbrock; // the app's
    return options;
}

TEST(ClinicalStretch, OnsetAnglesRegressedOnSpeedGiveBackTheThresholdAndTheVelocitySensitivity) {
    const ClinicalStretchOptions options = fastOptions({15, 30, 60, 90, 120, 180, 240});
    const ClinicalStretchResult result = runClinicalStretch(armWithTsrt(), options);
    ASSERT_TRUE(result.completed());
    for (const StretchTrial& trial : result.trials) {
        ASSERT_TRUE(trial.onset_in_constant_speed) << trial.speed_radps / kDeg << " deg/s";
        // q_on = λ + s·thr/g − s·(μ − d)·V with s = −1 (ClinicalStretch.h).
        const double expected_rad = kThreshold_rad - options.onset_threshold / kGain_per_rad +
                                    (kSensitivity_s - kDelay_s) * trial.speed_radps;
        // The sensed angle is linear in time over the constant-speed stretch, so neither the
        // delay line's linear interpolation of its history nor the onset's interpolation between
        // samples (thr/(g·V·Δt) >= 2.4 samples after the kink here) adds an error: rounding
        // only, measured <= 4.4e-16 rad; 5e-15 is ~10x that. (A kink inside the last interval
        // would cost up to V·Δt; a delay history interpolated across a corner, up to the
        // corner's curvature — neither happens in the constant-speed stretch.)
        EXPECT_NEAR(trial.onset_angle_rad, expected_rad, 5e-15) << trial.speed_radps / kDeg;
    }
    const OnsetRegression& regression = result.regression;
    EXPECT_EQ(regression.num_trials, 7);
    // Measured: intercept 1.1e-16 rad, slope 0 s, r² 3.3e-16 from exact; bounds ~10x.
    EXPECT_NEAR(regression.intercept_rad + options.onset_threshold / kGain_per_rad, kThreshold_rad,
                2e-15);
    EXPECT_NEAR(regression.slope_s + kDelay_s, kSensitivity_s, 2e-15);
    EXPECT_NEAR(regression.r_squared, 1.0, 4e-15);
}

TEST(ClinicalStretch, TheOnsetIsExactAtCoarseSampling) {
    // At 240°/s and 10 ms samples the reflex rises by g·V·Δt = 0.042 per sample, past the 0.01
    // threshold within one interval of its kink: the onset is read off the line through the
    // next two samples, exact for a signal rising linearly from its kink.
    ClinicalStretchOptions options = fastOptions({240, 237});
    options.simulation.output_interval_s = 0.01;
    const ClinicalStretchResult result = runClinicalStretch(armWithTsrt(), options);
    for (const StretchTrial& trial : result.trials) {
        const double expected_rad = kThreshold_rad - options.onset_threshold / kGain_per_rad +
                                    (kSensitivity_s - kDelay_s) * trial.speed_radps;
        EXPECT_NEAR(trial.onset_angle_rad, expected_rad, 5e-15) << trial.speed_radps / kDeg;
    }
}

TEST(ClinicalStretch, ReflexTorqueRisesWithSpeed) {
    const ClinicalStretchResult result =
        runClinicalStretch(armWithTsrt(), fastOptions({30, 90, 240}));
    ASSERT_TRUE(result.completed());
    double previous_Nm = 0.0;
    for (const StretchTrial& trial : result.trials) {
        EXPECT_GT(trial.peak_reflex_torque_Nm, 1.2 * previous_Nm) << trial.speed_radps / kDeg;
        previous_Nm = trial.peak_reflex_torque_Nm;
        // The reflex resists: its torque adds to the passive resistance, never subtracts (the
        // law only excites). Bound: 10x the most negative difference measured (−1.6e-4 N·m just
        // after the onset at 240°/s, where the two runs step differently across the reflex's
        // kink, at accuracy 1e-7).
        for (double torque_Nm : trial.reflex_torque_Nm) {
            ASSERT_GT(torque_Nm, -2e-3);
        }
    }
    EXPECT_GT(previous_Nm, 0.5); // at 240°/s a torque a clinician feels
}

TEST(ClinicalStretch, AReflexThatNeverFiresGivesThePassiveRunBitForBit) {
    // λ = −100°: s(q − λ) + μ·s·q̇ stays below 0 over 120°→20° at 240°/s (−120° + 60°).
    const ClinicalStretchResult result =
        runClinicalStretch(armWithTsrt(-100.0 * kDeg), fastOptions({60, 240}));
    ASSERT_TRUE(result.completed());
    for (const StretchTrial& trial : result.trials) {
        EXPECT_FALSE(trial.has_onset);
        const Trajectory& passive = trial.passive.trajectory;
        const Trajectory& reflex = trial.reflex.trajectory;
        ASSERT_EQ(passive.getNumRows(), reflex.getNumRows());
        for (std::size_t c = 0; c < passive.getNumColumns(); ++c) {
            const std::size_t same = reflex.findColumn(passive.getColumnNames()[c]);
            for (std::size_t r = 0; r < passive.getNumRows(); ++r) {
                ASSERT_EQ(passive.get(r, c), reflex.get(r, same))
                    << passive.getColumnNames()[c] << " row " << r;
            }
        }
        for (double torque_Nm : trial.reflex_torque_Nm) {
            ASSERT_EQ(torque_Nm, 0.0);
        }
    }
}

TEST(ClinicalStretch, InTheHoldsTheMotorBalancesTheMusclesTorque) {
    const ClinicalStretchResult result = runClinicalStretch(armWithTsrt(), fastOptions({90}));
    const StretchTrial& trial = result.trials[0];
    for (const SimulationResult* run : {&trial.passive, &trial.reflex}) {
        const Trajectory& t = run->trajectory;
        const auto time = t.getColumn("time");
        const auto moment_arm = t.getColumn("moment_arm");
        const auto tendon_force = t.getColumn("tendon_force");
        const auto& resistance =
            run == &trial.passive ? trial.passive_resistance_Nm : trial.reflex_resistance_Nm;
        for (std::size_t r = 0; r < time.size(); ++r) {
            if (time[r] <= 0.5 || time[r] >= trial.move_end_s) {
                // Held still, gravity off: the motor takes exactly the muscle's torque; the
                // stretch is an extension, so resisting it is the biceps' flexing torque.
                EXPECT_NEAR(resistance[r], moment_arm[r] * tendon_force[r], 1e-10) << time[r];
            }
        }
    }
    // The reflex's torque outlasts the move: activation decays with τ_deact after it ends.
    EXPECT_GT(trial.reflex_torque_Nm.back(), 0.0);
}

/// The study's arm with our Hidler-Schmit-like spindle reflex (a velocity drive of exponent 0.5,
/// 30 ms delay) and tendon-organ inhibition of gain `inhibition_gain` above 0.05 F_o.
ModelSpec armWithSpindle(double inhibition_gain) {
    ModelSpec spec = io::readOsimFile(kStudyArm);
    SpindleTendonOrganLaw::Parameters p;
    p.velocity_gain = 2.0;
    p.velocity_exponent = 0.5;
    p.force_gain = inhibition_gain;
    p.force_threshold = 0.05;
    spec.muscles[0].reflexes.push_back(
        {"spindle", std::make_shared<SpindleTendonOrganLaw>(p), kDelay_s});
    return spec;
}

std::vector<double> plateausOf(const ClinicalStretchResult& result) {
    std::vector<double> plateaus_Nm;
    for (const StretchTrial& trial : result.trials) {
        plateaus_Nm.push_back(trial.plateau_reflex_torque_Nm);
    }
    return plateaus_Nm;
}

TEST(ClinicalStretch, TendonOrganInhibitionFlattensTheTorqueAgainstSpeed) {
    // 120° -> 60°, where the biceps' moment arm changes little, at speeds where the inhibited
    // loop settles (at 240°/s its 30 ms delayed force feedback oscillates, a clonus).
    ClinicalStretchOptions options = fastOptions({15, 30, 60, 120});
    options.from_rad = 120.0 * kDeg;
    options.to_rad = 60.0 * kDeg;
    const auto spindle_only = plateausOf(runClinicalStretch(armWithSpindle(0.0), options));
    const auto inhibited = plateausOf(runClinicalStretch(armWithSpindle(4.0), options));
    for (std::size_t k = 1; k < spindle_only.size(); ++k) {
        // Both rise with speed (the plateau's magnitude grows with speed, as Hidler and Schmit
        // observed) ...
        EXPECT_GT(spindle_only[k], spindle_only[k - 1]);
        EXPECT_GT(inhibited[k], inhibited[k - 1]);
    }
    // ... but 8x the speed multiplies the spindle-only torque by 3.4 (measured) and the
    // inhibited one by 2.0 (measured): bounds between the two.
    EXPECT_GT(spindle_only.back() / spindle_only.front(), 3.0);
    EXPECT_LT(inhibited.back() / inhibited.front(), 2.5);
    // And the inhibition holds the torque down: below the spindle alone at every speed.
    for (std::size_t k = 0; k < spindle_only.size(); ++k) {
        EXPECT_LT(inhibited[k], 0.8 * spindle_only[k]);
    }
}

void expectRefused(const ModelSpec& spec, const ClinicalStretchOptions& options,
                   const std::string& expected) {
    try {
        runClinicalStretch(spec, options);
        ADD_FAILURE() << "accepted; expected: " << expected;
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
}

TEST(ClinicalStretch, OnATwoJointArmTheOtherJointIsHeld) {
    // OpenSim's arm26: stretching the elbow flexors, the examiner holds the shoulder still
    // (free, the stretch's reaction would swing the upper arm).
    const ModelSpec arm26 =
        io::readOsimFile(std::string(MUSCLESIM_MODELS_DIR) + "/arm26_nowrap_steps.osim");
    ClinicalStretchOptions options = fastOptions({120});
    options.coordinate = "r_elbow_flex";
    options.from_rad = 120.0 * kDeg;
    options.to_rad = 30.0 * kDeg;
    const ClinicalStretchResult result = runClinicalStretch(arm26, options);
    ASSERT_TRUE(result.completed());
    const Trajectory& run = result.trials.at(0).passive.trajectory;
    const auto& names = run.getColumnNames();
    if (std::find(names.begin(), names.end(), "r_shoulder_angle") != names.end()) {
        for (double q : run.getColumn("r_shoulder_angle")) {
            ASSERT_EQ(q, 0.0); // its default value, exactly
        }
    }
    const auto elbow = run.getColumn("r_elbow_angle");
    EXPECT_NEAR(elbow.front(), 120.0 * kDeg, 1e-9);
    EXPECT_NEAR(elbow.back(), 30.0 * kDeg, 1e-9);
}

TEST(ClinicalStretch, RefusesBadInputByName) {
    const ModelSpec spec = armWithTsrt();
    ClinicalStretchOptions options = fastOptions({0});
    expectRefused(spec, options,
                  "stretch test: speed [deg/s] = 0 is out of range; allowed: > 0 (a speed of "
                  "zero never stretches)");
    options = fastOptions({5000});
    expectRefused(spec, options, "the move's 100 deg over corners of 0.05 s each");
    options = fastOptions({60});
    options.coordinate = "knee";
    expectRefused(spec, options,
                  "model 'study_arm' has no coordinate 'knee'; it has: "
                  "shoulder_coord_0, elbow_coord_0");
    options.coordinate = "shoulder_coord_0";
    expectRefused(spec, options, "coordinate 'shoulder_coord_0' is locked");
    options = fastOptions({60});
    options.onset_threshold = 0.0;
    expectRefused(spec, options, "onset_threshold = 0");
    options = fastOptions({60});
    options.to_rad = options.from_rad;
    expectRefused(spec, options, "to [deg] = 120");
}

} // namespace
} // namespace musclesim
