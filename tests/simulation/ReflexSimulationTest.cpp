// Whole runs with reflexes: a 30 ms delayed stretch reflex gives the same run whatever the
// integrator and output interval (within what the delay's interpolated history allows); a reflex
// that adds nothing leaves the run bit for bit as without it; a delay as long as the run is
// refused.

#include "musclesim/io/OsimReader.h"
#include "musclesim/model/BuiltModel.h"
#include "musclesim/simulation/Simulation.h"

#include <gtest/gtest.h>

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
    options.accuracy = 1e-9;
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
}

} // namespace
} // namespace musclesim
