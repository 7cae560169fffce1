// Whole runs with reflexes: a 30 ms delayed stretch reflex gives the same run whatever the
// integrator and output interval (within what the delay's interpolated history allows); a reflex
// that adds nothing leaves the run bit for bit as without it; a delay as long as the run is
// refused.

#include "musclesim/io/OsimReader.h"
#include "musclesim/model/BuiltModel.h"
#include "musclesim/simulation/Simulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace musclesim {
namespace {

const std::string kStudyArm = std::string(MUSCLESIM_MODELS_DIR) + "/study_arm.osim";

/// The study's arm with a TSRT reflex on the biceps (threshold 100°, μ 0.25 s, gain 2 per rad;
/// the arm starts at 90°, in the reflex's range) delayed by `delay_s`.
ModelSpec armWithStretchReflex(double delay_s, double gain = 2.0) {
    ModelSpec spec = io::readOsimFile(kStudyArm);
    StretchThresholdLaw::Parameters p;
    p.coordinate = "elbow_coord_0";
    p.stretch_sign = -1.0; // extending the elbow stretches the biceps
    p.threshold_rad = 100.0 * M_PI / 180.0;
    p.velocity_sensitivity_s = 0.25;
    p.gain = gain;
    spec.muscles[0].reflexes.push_back({"tsrt", std::make_shared<StretchThresholdLaw>(p), delay_s});
    return spec;
}

SimulationResult runWith(const ModelSpec& spec, IntegratorKind integrator, double interval_s) {
    SimulationOptions options;
    options.integrator = integrator;
    // Each integrator at tolerance 1e-9: tight enough for what these tests compare, and cheap
    // (calibrated, bs23-rosw's 1e-9 is a tolerance of 4e-13: minutes with delayed sensors).
    options.accuracy = 1e-9;
    options.calibrate_accuracy = false;
    options.output_interval_s = interval_s;
    const SimulationResult result = simulate(BuiltModel(spec), options);
    EXPECT_TRUE(result.completed) << result.failure_message;
    return result;
}

TEST(ReflexSimulation, ADelayedReflexRunDoesNotDependOnTheIntegratorOrTheOutputInterval) {
    const ModelSpec spec = armWithStretchReflex(0.03);
    const SimulationResult reference = runWith(spec, IntegratorKind::RungeKuttaMerson, 0.01);
    const auto angle = reference.trajectory.getColumn("elbow_angle");
    const auto force = reference.trajectory.getColumn("fiber_force");
    const auto reflex = reference.trajectory.getColumn("reflex_tsrt");
    // Before 30 ms the reflex reads the initial state: 10° below λ, at rest.
    EXPECT_NEAR(reflex[0], 2.0 * 10.0 * M_PI / 180.0, 1e-12);
    EXPECT_EQ(reflex[1], reflex[0]);
    EXPECT_EQ(reflex[2], reflex[0]);
    EXPECT_NE(reflex[4], reflex[0]); // at 40 ms it reads the moving arm of 10 ms
    struct Variant {
        const char* name;
        IntegratorKind integrator;
        double interval_s;
    };
    for (const Variant& v :
         {Variant{"bs23-rosw", IntegratorKind::BogackiShampineRosenbrock, 0.01},
          Variant{"bs23", IntegratorKind::BogackiShampine, 0.01},
          Variant{"bs23-rosw every ms", IntegratorKind::BogackiShampineRosenbrock, 0.001}}) {
        const SimulationResult other = runWith(spec, v.integrator, v.interval_s);
        const std::size_t stride = static_cast<std::size_t>(std::lround(0.01 / v.interval_s));
        const auto other_angle = other.trajectory.getColumn("elbow_angle");
        const auto other_force = other.trajectory.getColumn("fiber_force");
        double worst_angle = 0.0, worst_force = 0.0;
        for (std::size_t i = 0; i < angle.size(); ++i) {
            worst_angle = std::max(worst_angle, std::fabs(other_angle[i * stride] - angle[i]));
            worst_force = std::max(worst_force, std::fabs(other_force[i * stride] - force[i]));
        }
        std::cout << "[ measured ] " << v.name << " vs rk-merson: angle " << worst_angle
                  << " rad, fiber force " << worst_force << " N\n";
        // Measured 3.2e-6 rad and 1.0e-3 N: the history is linear between accepted steps
        // (at most 7.5 ms apart), and each integrator steps differently; bounds ~10x.
        EXPECT_LT(worst_angle, 3e-5) << v.name;
        EXPECT_LT(worst_force, 1e-2) << v.name;
    }
}

TEST(ReflexSimulation, AReflexThatAddsNothingLeavesTheRunBitForBit) {
    ModelSpec passive = io::readOsimFile(kStudyArm);
    const SimulationResult without =
        runWith(passive, IntegratorKind::BogackiShampineRosenbrock, 0.01);
    const SimulationResult with =
        runWith(armWithStretchReflex(0.0, 0.0), IntegratorKind::BogackiShampineRosenbrock, 0.01);
    const auto& names = without.trajectory.getColumnNames();
    ASSERT_EQ(with.trajectory.getNumRows(), without.trajectory.getNumRows());
    for (std::size_t c = 0; c < names.size(); ++c) {
        const auto a = without.trajectory.getColumn(names[c]);
        const auto b = with.trajectory.getColumn(names[c]);
        for (std::size_t r = 0; r < a.size(); ++r) {
            ASSERT_EQ(a[r], b[r]) << names[c] << " row " << r;
        }
    }
}

/// Local maxima of the elbow angle between 0.2 and 1.4 s (before the step's rise).
int swingsBeforeTheStep(const SimulationResult& result) {
    const auto t = result.trajectory.getColumn("time");
    const auto q = result.trajectory.getColumn("elbow_angle");
    int peaks = 0;
    for (std::size_t i = 1; i + 1 < q.size(); ++i) {
        if (t[i] > 0.2 && t[i] < 1.4 && q[i] > q[i - 1] && q[i] > q[i + 1]) {
            ++peaks;
        }
    }
    return peaks;
}

TEST(ReflexSimulation, ATransmissionDelayMakesTheStretchReflexLoopOscillate) {
    // The README's figures (docs/figures/make_reflex_figures.sh): the same reflex settles
    // without a delay and swings with 30 ms (measured: 0 and 5 swings in 1.2 s, ~4 Hz; clonus
    // is this kind of delayed-loop oscillation).
    const int undelayed = swingsBeforeTheStep(
        runWith(armWithStretchReflex(0.0), IntegratorKind::BogackiShampineRosenbrock, 0.01));
    const int delayed = swingsBeforeTheStep(
        runWith(armWithStretchReflex(0.03), IntegratorKind::BogackiShampineRosenbrock, 0.01));
    std::cout << "[ measured ] swings in 0.2-1.4 s: " << undelayed << " undelayed, " << delayed
              << " with 30 ms\n";
    EXPECT_LE(undelayed, 1);
    EXPECT_GE(delayed, 4);
}

TEST(ReflexSimulation, ALaggedReflexIsTheFirstOrderLagOfItsLaw) {
    // Falisse's force feedback (gain 0.5, threshold 0) through a 30 ms lag on the study's
    // simulation 1: the reflex column e must solve de/dt = (law − e)/τ for the law's value from
    // the run's own tendon force, integrated here independently (trapezoidal, 1 ms samples).
    ModelSpec spec = io::readOsimFile(kStudyArm);
    ForceFeedbackLaw::Parameters p;
    p.force_gain = 0.5;
    spec.muscles[0].reflexes.push_back(
        {"falisse", std::make_shared<ForceFeedbackLaw>(p), 0.0, 0.03});
    const SimulationResult run = runWith(spec, IntegratorKind::BogackiShampineRosenbrock, 0.001);
    const auto t = run.trajectory.getColumn("time");
    const auto force = run.trajectory.getColumn("tendon_force");
    const auto lagged = run.trajectory.getColumn("reflex_falisse");
    const double tau_s = 0.03;
    auto law = [&](std::size_t i) {
        const double f = force[i] / 109.0;
        return 0.5 * f * (0.5 * std::tanh(100.0 * f) + 0.5);
    };
    EXPECT_NEAR(lagged[0], law(0), 1e-15); // started at its steady state
    double e = lagged[0], worst = 0.0;
    for (std::size_t i = 1; i < t.size(); ++i) {
        const double a = (t[i] - t[i - 1]) / (2.0 * tau_s);
        e = (e * (1.0 - a) + a * (law(i - 1) + law(i))) / (1.0 + a);
        worst = std::max(worst, std::fabs(e - lagged[i]));
    }
    const double peak = *std::max_element(lagged.begin(), lagged.end());
    std::cout << "[ measured ] lag state vs independent integration: " << worst << " (peak " << peak
              << ")\n";
    // Measured 1.6e-5 (the trapezoid's own error at 1 ms on a force that rises in ~20 ms);
    // bound ~10x.
    EXPECT_LT(worst, 2e-4);
    EXPECT_GT(peak, 0.1); // it did act
}

TEST(ReflexSimulation, DelayedSensorsDeliverEachSignalToItsLaw) {
    // The elbow locked, the muscle is at rest seconds after simulation 1's step, so each delayed
    // signal equals the present one: every reflex must then equal its law on the last row.
    ModelSpec spec = io::readOsimFile(kStudyArm);
    spec.joints[1].locked = true;
    MuscleReflexLaw::Parameters scone;
    scone.C0 = 0.01;
    scone.KL = 0.2;  // L − 1, may be negative
    scone.KV = 0.1;  // V, clipped at 0
    scone.KF = 0.05; // F̃
    ForceFeedbackLaw::Parameters falisse;
    falisse.force_gain = 0.1;
    falisse.rate_gain = 1.0; // dF̃/dt: 0 at rest
    spec.muscles[0].reflexes.push_back({"scone", std::make_shared<MuscleReflexLaw>(scone), 0.02});
    spec.muscles[0].reflexes.push_back(
        {"falisse", std::make_shared<ForceFeedbackLaw>(falisse), 0.03});
    spec.muscles[0].reflexes.push_back(
        {"toy", std::make_shared<ToyReflexLaw>(ToyReflexLaw::Parameters{3.0}), 0.025});
    const SimulationResult run = runWith(spec, IntegratorKind::BogackiShampineRosenbrock, 0.01);
    const Trajectory& t = run.trajectory;
    const std::size_t last = t.getNumRows() - 1;
    auto at = [&](const char* column) { return t.get(last, t.findColumn(column)); };
    const double L = at("fiber_length") / 0.34;
    const double F = at("tendon_force") / 109.0;
    const double V = at("fiber_velocity") / 0.34;
    // 1e-6: what is left of the fiber's motion 7 s after the step.
    EXPECT_NEAR(at("reflex_scone"), 0.01 + 0.2 * (L - 1.0) + 0.1 * std::max(0.0, V) + 0.05 * F,
                1e-6);
    EXPECT_NEAR(at("reflex_falisse"), 0.1 * F * (0.5 * std::tanh(100.0 * F) + 0.5), 1e-6);
    EXPECT_EQ(at("mtu_lengthening_speed"), 0.0);
    EXPECT_EQ(at("reflex_toy"), 0.0);
    EXPECT_LT(at("reflex_scone"), 0.0); // the length term (L − 1 < 0 at 90°) outweighs the rest
    EXPECT_GT(at("reflex_falisse"), 0.0);
}

TEST(ReflexSimulation, ADelayAsLongAsTheRunIsRefused) {
    SimulationOptions options;
    options.t_end_s = 0.5;
    try {
        simulate(BuiltModel(armWithStretchReflex(0.5)), options);
        FAIL() << "ran with a delay as long as the run";
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()),
                  "biceps reflex 'tsrt': its delay 0.5 s is not shorter than the run (0.5 s); it "
                  "would only read the initial state");
    }
    ModelSpec negative = armWithStretchReflex(-0.01);
    EXPECT_THROW(negative.validate(), InvalidModelError);
    ModelSpec negative_lag = armWithStretchReflex(0.0);
    negative_lag.muscles[0].reflexes[0].lag_s = -0.02;
    EXPECT_THROW(negative_lag.validate(), InvalidModelError);
}

} // namespace
} // namespace musclesim
