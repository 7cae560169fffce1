// The pendulum (drop) test: its measures on a known swing, an arm without muscles swinging as the
// rigid pendulum's exact solution says, and a spastic reflex braking and damping the swings.

#include "musclesim/simulation/PendulumDrop.h"
#include "musclesim/base/ParameterError.h"
#include "musclesim/io/OsimReader.h"

#include <gtest/gtest.h>

#include <cmath>

namespace musclesim {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kGravity_mps2 = 9.80665;
const std::string kStudyArm = std::string(MUSCLESIM_MODELS_DIR) + "/study_arm.osim";

/// The study's arm posed for the test: the upper arm held horizontal (shoulder at −90°), so the
/// forearm hangs at 90° of elbow flexion.
ModelSpec posedArm() {
    ModelSpec spec = io::readOsimFile(
        kStudyArm, {io::parsePropertySetting("/jointset/shoulder/shoulder_coord_0.default_value="
                                             "-1.5707963267948966")});
    return spec;
}

TEST(PendulumDrop, MeasuresAKnownSwing) {
    // A damped cosine about 90°: release at 120°, half-period 0.5 s, amplitude halving per swing.
    Trajectory t({"time", "elbow_angle"});
    for (int k = 0; k <= 4000; ++k) {
        const double time = k * 0.001;
        t.appendRow(
            {time, (90.0 + 30.0 * std::pow(0.5, time / 0.5) * std::cos(2 * M_PI * time)) * kDeg});
    }
    SimulationResult result;
    result.trajectory = t;
    const PendulumRun run = measurePendulumRun(result, "elbow", 120.0 * kDeg, 2.0 * kDeg);
    // The first reversal is near t = 0.5 s (the decay shifts it slightly early): 90 − 30·~0.5°.
    EXPECT_NEAR(run.first_reversal_angle_rad / kDeg, 90.0 - 15.0, 0.5);
    EXPECT_NEAR(run.first_swing_rad / kDeg, 45.0, 0.5);
    // Half-swings of 45, 22.5, 11.25, 5.6, 2.8 degrees are counted; 1.4 and smaller are not.
    EXPECT_EQ(run.num_swings, 5);
    EXPECT_NEAR(run.resting_angle_rad / kDeg, 90.0, 0.2); // the last 0.4 s, amplitude < 0.5°
}

TEST(PendulumDrop, AnArmWithoutMusclesSwingsAsTheRigidPendulum) {
    ModelSpec spec = posedArm();
    spec.muscles.clear();
    PendulumDropOptions options;
    options.release_rad = 120.0 * kDeg;
    options.duration_s = 2.0;
    options.simulation.output_interval_s = 0.001;
    options.simulation.accuracy = 1e-9;
    const PendulumDropResult result = runPendulumDrop(spec, options);
    const PendulumRun& run = result.passive;
    ASSERT_TRUE(run.result.completed);
    // Energy is conserved: it swings to the mirror of its release about the hanging 90°. Sampling
    // every 1 ms misses the true extremum by <= ω²·θ₀·Δt²/8 ≈ 1.3e-6 rad; bound ~10x.
    EXPECT_NEAR(run.first_reversal_angle_rad, 60.0 * kDeg, 1.5e-5);
    // Its half-period is the exact pendulum's: T/2 = 2 sqrt(I/(m g r)) K(sin(θ₀/2)) for the
    // forearm (mass m, its mass center r from the elbow, I about the elbow), θ₀ = 30°.
    const BodySpec& radius = spec.bodies[1];
    const PinJointSpec& elbow = spec.joints[1];
    const double r_m = std::hypot(radius.mass_center_m[0] - elbow.child_frame.translation_m[0],
                                  radius.mass_center_m[1] - elbow.child_frame.translation_m[1]);
    const double inertia_kgm2 = radius.inertia_kgm2[2] + radius.mass_kg * r_m * r_m;
    const double half_period_s = 2.0 *
                                 std::sqrt(inertia_kgm2 / (radius.mass_kg * kGravity_mps2 * r_m)) *
                                 std::comp_ellint_1(std::sin(15.0 * kDeg));
    const auto time = run.result.trajectory.getColumn("time");
    const auto angle = run.result.trajectory.getColumn("elbow_angle");
    std::size_t lowest = 0;
    for (std::size_t k = 0; k < time.size() && time[k] < 0.8; ++k) {
        lowest = angle[k] < angle[lowest] ? k : lowest;
    }
    EXPECT_NEAR(time[lowest], half_period_s, 0.001); // the 1 ms sampling
    EXPECT_EQ(run.num_swings, static_cast<int>(std::floor(2.0 / half_period_s)) + 1);
    // Without muscles, no reflex: the two runs are the same.
    EXPECT_EQ(result.reflex.first_reversal_angle_rad, run.first_reversal_angle_rad);
}

TEST(PendulumDrop, ASpasticReflexBrakesAndDampsTheSwings) {
    ModelSpec spec = posedArm();
    StretchThresholdLaw::Parameters p;
    p.coordinate = "elbow_coord_0";
    p.stretch_sign = -1.0;
    p.threshold_rad = 100.0 * kDeg;
    p.velocity_sensitivity_s = 0.25;
    p.gain = 1.0;
    spec.muscles[0].reflexes.push_back({"tsrt", std::make_shared<StretchThresholdLaw>(p), 0.03});
    PendulumDropOptions options;
    options.release_rad = 120.0 * kDeg;
    const PendulumDropResult result = runPendulumDrop(spec, options);
    ASSERT_TRUE(result.passive.result.completed && result.reflex.result.completed);
    // Measured: first swing 52.6° passive, 20.5° with the reflex; 10 and 3 half-swings; the
    // reflex's tone holds the arm at 96.9° instead of swinging about ~92°.
    EXPECT_GT(result.passive.first_swing_rad, 2.0 * result.reflex.first_swing_rad);
    EXPECT_GE(result.passive.num_swings, 2 * result.reflex.num_swings);
    EXPECT_GT(result.reflex.resting_angle_rad, result.passive.resting_angle_rad + 2.0 * kDeg);
}

TEST(PendulumDrop, RefusesBadInputByName) {
    PendulumDropOptions options;
    options.release_rad = 120.0 * kDeg;
    options.duration_s = 0.0;
    EXPECT_THROW(runPendulumDrop(posedArm(), options), InvalidParameterError);
    options.duration_s = 1.0;
    ModelSpec weightless = posedArm();
    weightless.gravity_mps2 = {0.0, 0.0, 0.0};
    try {
        runPendulumDrop(weightless, options);
        FAIL() << "accepted";
    } catch (const InvalidModelError& e) {
        EXPECT_NE(std::string(e.what()).find("has no gravity; a released limb would not swing"),
                  std::string::npos)
            << e.what();
    }
    options.coordinate = "shoulder_coord_0";
    EXPECT_THROW(runPendulumDrop(posedArm(), options), InvalidModelError);
}

} // namespace
} // namespace musclesim
