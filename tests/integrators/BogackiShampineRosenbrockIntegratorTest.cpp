// musclesim's stiffness-switching integrator (bs23 + ROS34PW2): it reproduces OpenSim's reference
// run of the study within OpenSim's own error at fewer evaluations than bs23, switches to the
// W-method once the arm settles and back for a fast transient, its W-method converges at third
// order and conserves the unactuated arm's energy, a throwing stage stops it with time and
// state, an interpolated report is realized only as far as asked, and it refuses what it cannot
// do.

#include "support/ConstrainedPendulum.h"
#include "support/Convergence.h"
#include "support/CsvTable.h"
#include "support/FailingExcitation.h"
#include "support/InterpolationRefusal.h"
#include "support/UnactuatedArm.h"

#include "musclesim/base/ParameterError.h"
#include "musclesim/integrators/BogackiShampineRosenbrockIntegrator.h"
#include "musclesim/model/ArmModels.h"
#include "musclesim/simulation/Simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace musclesim {
namespace {

using Mode = BogackiShampineRosenbrockIntegrator::Mode;

using test::worstDifference;

struct Errors {
    double angle_rad, force_N, activation;
};

Errors errorsAgainstOpenSim(const SimulationResult& result) {
    const auto reference = test::CsvTable::read(test::dataPath("simulations/paper_sim1.csv"));
    EXPECT_EQ(result.trajectory.getNumRows(), reference.getNumRows());
    return {worstDifference(result.trajectory.getColumn("elbow_angle"),
                            reference.getColumn("elbow_angle")),
            worstDifference(result.trajectory.getColumn("fiber_force"),
                            reference.getColumn("fiber_force")),
            worstDifference(result.trajectory.getColumn("activation"),
                            reference.getColumn("activation"))};
}

/// The integrator itself at `tolerance` (the accuracy setting's calibration off).
SimulationResult simulateStudy(IntegratorKind kind, double tolerance) {
    const BuiltModel model(makeArmModel(studyArmParameters()));
    SimulationOptions options;
    options.integrator = kind;
    options.accuracy = tolerance;
    options.calibrate_accuracy = false;
    SimulationResult result = simulate(model, options);
    EXPECT_TRUE(result.completed) << result.failure_message;
    return result;
}

TEST(BogackiShampineRosenbrockIntegrator, MatchesOpenSimWithinItsOwnErrorAtFewerEvaluations) {
    const SimulationResult fast = simulateStudy(IntegratorKind::BogackiShampineRosenbrock, 1e-7);
    const SimulationResult bs23 = simulateStudy(IntegratorKind::BogackiShampine, 1e-7);
    const Errors e = errorsAgainstOpenSim(fast);
    const int evaluations = fast.statistics.derivative_evaluations;
    std::cout << "[ measured ] bs23-rosw at 1e-7 vs OpenSim at 1e-9: angle " << e.angle_rad
              << " rad, force " << e.force_N << " N, activation " << e.activation << "; "
              << evaluations << " evaluations (bs23: " << bs23.statistics.derivative_evaluations
              << ")\n";
    // Measured 5.9e-8 rad, 7.5e-5 N, 4.0e-7 (bs23 alone at 1e-7: 7.1e-8 rad, 6.9e-5 N, 5.0e-7).
    // Bounds ~10x; the angle's is OpenSim's own error at its 1e-5 (1.06e-7 rad, computed from
    // data/ in AppCli.TheDefaultRunStaysWithinOpenSimsOwnError), which is tighter.
    EXPECT_LT(e.angle_rad, 1.06e-7);
    EXPECT_LT(e.force_N, 7.5e-4);
    EXPECT_LT(e.activation, 4e-6);
    // Measured 5149 vs 7600: the settled arm from ~3 s on costs bs23 half its evaluations.
    EXPECT_LT(evaluations, 0.8 * bs23.statistics.derivative_evaluations);
}

TEST(BogackiShampineRosenbrockIntegrator, ReproducesOpenSimAtATightAccuracy) {
    const Errors e =
        errorsAgainstOpenSim(simulateStudy(IntegratorKind::BogackiShampineRosenbrock, 1e-10));
    std::cout << "[ measured ] bs23-rosw at 1e-10 vs OpenSim at 1e-9: angle " << e.angle_rad
              << " rad, force " << e.force_N << " N, activation " << e.activation << "\n";
    // As bs23's bounds at 1e-10 (BogackiShampineIntegratorTest): the reference's own error.
    EXPECT_LT(e.angle_rad, 2e-9);
    EXPECT_LT(e.force_N, 5e-6);
    EXPECT_LT(e.activation, 2e-8);
}

/// Samples the elbow angle every 10 ms to `t_end_s`; reports when the W phase was first entered.
struct SampledRun {
    std::vector<double> angle_rad;
    std::vector<bool> in_rosenbrock; // per sample
    double first_stiff_s = -1.0;
    int switches = 0, rosenbrock_steps = 0, jacobians = 0, realizations = 0;
};

SampledRun sampleElbow(const BuiltModel& model, Mode mode, double accuracy, double t_end_s) {
    BogackiShampineRosenbrockIntegrator integrator(model.getSystem());
    integrator.setAccuracy(accuracy);
    integrator.setPrescribedMotionIsSteady(true);
    integrator.setMode(mode);
    integrator.setFinalTime(t_end_s);
    integrator.initialize(model.makeInitialState(true));
    SampledRun run;
    const auto& elbow = model.getCoordinates().at(1).body;
    run.angle_rad.push_back(elbow.getOneQ(integrator.getState(), 0));
    const int samples = static_cast<int>(std::lround(t_end_s / 0.01));
    for (int k = 1; k <= samples; ++k) {
        const SimTK::State& state = integrator.advanceTo(0.01 * k);
        EXPECT_DOUBLE_EQ(state.getTime(), 0.01 * k);
        run.angle_rad.push_back(elbow.getOneQ(state, 0));
        run.in_rosenbrock.push_back(integrator.isInRosenbrockPhase());
        if (run.first_stiff_s < 0.0 && integrator.isInRosenbrockPhase()) {
            run.first_stiff_s = 0.01 * k;
        }
    }
    run.switches = integrator.getNumSwitches();
    run.rosenbrock_steps = integrator.getNumRosenbrockSteps();
    run.jacobians = integrator.getNumJacobians();
    run.realizations = integrator.getNumRealizations();
    return run;
}

/// How many samples with index in [from, to) were (`in_w`) or were not in the W phase.
int countSamples(const SampledRun& run, std::size_t from, std::size_t to, bool in_w) {
    int count = 0;
    for (std::size_t k = from; k < to && k < run.in_rosenbrock.size(); ++k) {
        count += run.in_rosenbrock[k] == in_w ? 1 : 0;
    }
    return count;
}

TEST(BogackiShampineRosenbrockIntegrator, SpendsTheSettledArmInTheWMethod) {
    const BuiltModel model(makeArmModel(studyArmParameters()));
    const SampledRun run = sampleElbow(model, Mode::Switching, 1e-7, 10.0);
    std::cout << "[ measured ] first W sample at " << run.first_stiff_s << " s; " << run.switches
              << " switches, " << run.rosenbrock_steps << " W steps, " << run.jacobians
              << " Jacobians; " << countSamples(run, 0, 300, true) << " of the first 300 samples "
              << "in W\n";
    // The excitation ramps until 3 s and the arm has settled by 4 s: from there on W throughout.
    // (in_rosenbrock[k] is the phase after sample k + 1.)
    EXPECT_EQ(countSamples(run, 399, 1000, false), 0);
    // Before, the explicit pair is held to its stability limit too, but the moving arm keeps
    // the W steps short: the tries there end after kCostlyRun steps, each try waiting twice as
    // long as the last. Measured 9 switches (4 tries back, the 5th for good); a storm of
    // switches (no back-off) would be dozens.
    EXPECT_LE(run.switches, 11);
    EXPECT_EQ(run.switches % 2, 1); // ends in W
    EXPECT_GT(countSamples(run, 0, 300, false), 200);
}

TEST(BogackiShampineRosenbrockIntegrator, ExplicitOnlyIsBs23BitForBit) {
    const BuiltModel model(makeArmModel(studyArmParameters()));
    const SampledRun run = sampleElbow(model, Mode::ExplicitOnly, 1e-7, 1.0);
    BogackiShampineIntegrator bs23(model.getSystem());
    bs23.setAccuracy(1e-7);
    bs23.setPrescribedMotionIsSteady(true);
    bs23.initialize(model.makeInitialState(true));
    const auto& elbow = model.getCoordinates().at(1).body;
    for (int k = 1; k <= 100; ++k) {
        while (bs23.getTime() < 0.01 * k) {
            bs23.step(0.01 * k);
        }
        ASSERT_EQ(elbow.getOneQ(bs23.getState(), 0), run.angle_rad[k]) << "sample " << k;
    }
    EXPECT_EQ(run.switches, 0);
}

TEST(BogackiShampineRosenbrockIntegrator, SwitchesBackForAFastTransientAndStaysAccurate) {
    // The study arm at rest under excitation 0.3 until a sharp step to 1 at 4 s: stiff rest, a
    // fast flexion, stiff rest again (the arm settles slowly under full excitation: W from ~7 s).
    ModelSpec spec = makeArmModel(studyArmParameters());
    spec.muscles[0].excitation =
        std::make_shared<StepExcitation>(StepExcitation::Parameters{4.0, 4.05, 0.3, 1.0});
    const BuiltModel model(spec);
    const SampledRun fast = sampleElbow(model, Mode::Switching, 1e-7, 8.0);
    const SampledRun explicit_only = sampleElbow(model, Mode::ExplicitOnly, 1e-7, 8.0);
    const SampledRun tight = sampleElbow(model, Mode::ExplicitOnly, 1e-11, 8.0);
    const double error = worstDifference(fast.angle_rad, tight.angle_rad);
    const double explicit_error = worstDifference(explicit_only.angle_rad, tight.angle_rad);
    std::cout << "[ measured ] " << fast.switches << " switches; angle error " << error
              << " rad (bs23 alone: " << explicit_error << ") against bs23 at 1e-11; "
              << fast.realizations << " evaluations (bs23 alone: " << explicit_only.realizations
              << ")\n";
    // At rest before 4 s: W. The flexion right after the step: explicit again. At rest: W.
    EXPECT_TRUE(fast.in_rosenbrock.at(390)); // after the sample at 3.91 s
    EXPECT_GT(countSamples(fast, 400, 430, false), 0);
    EXPECT_TRUE(fast.in_rosenbrock.back());
    // Both methods control the same error norm to the same accuracy: measured 1.23e-7 vs
    // 1.28e-7 rad; the bound allows 30% for the different step sequence.
    EXPECT_LT(error, 1.3 * explicit_error);
    // Measured 9054 vs 9405: the tries during the flexion cost about what the two rests save.
    EXPECT_LT(fast.realizations, explicit_only.realizations);
}

/// Elbow angle after 1 s of the unactuated arm with the W-method at fixed steps (the final time
/// moved one step at a time, a loose accuracy that never rejects).
double rosenbrockAngleAfterOneSecond(const BuiltModel& model, double step_s) {
    BogackiShampineRosenbrockIntegrator integrator(model.getSystem());
    integrator.setMode(Mode::RosenbrockOnly);
    integrator.setJacobianRefreshInterval(1); // a Rosenbrock method proper: third order
    integrator.setAccuracy(0.5);
    integrator.setInitialStepSize(step_s);
    integrator.initialize(model.makeInitialState(false));
    const int steps = static_cast<int>(std::lround(1.0 / step_s));
    for (int k = 1; k <= steps; ++k) {
        integrator.setFinalTime(k * step_s);
        integrator.advanceTo(k * step_s);
    }
    EXPECT_EQ(integrator.getNumStepsTaken(), steps);
    return model.getCoordinates().at(1).body.getOneQ(integrator.getState(), 0);
}

TEST(BogackiShampineRosenbrockIntegrator, ItsWMethodConvergesAtThirdOrder) {
    const BuiltModel model(test::unactuatedArm(2.0, 0.0));
    const double order = test::observedOrder(
        [&](double step_s) { return rosenbrockAngleAfterOneSecond(model, step_s); });
    // Measured 2.90; a wrong coefficient drops it to 2 or 1 (with the Jacobian at every step the
    // finite difference is exact to ~1e-8, not an excuse).
    EXPECT_NEAR(order, 3.0, 0.15);
}

TEST(BogackiShampineRosenbrockIntegrator, ItsWMethodConservesTheEnergyOfTheUnactuatedArm) {
    const BuiltModel model(test::unactuatedArm(2.0, 1.5));
    const auto& system = model.getSystem();
    BogackiShampineRosenbrockIntegrator integrator(system);
    integrator.setMode(Mode::RosenbrockOnly);
    integrator.setAccuracy(1e-9);
    integrator.initialize(model.makeInitialState(false));
    const double energy0 = system.calcEnergy(integrator.getState());
    double worst_drift = 0.0;
    for (int k = 1; k <= 100; ++k) {
        const SimTK::State& state = integrator.advanceTo(0.1 * k);
        worst_drift = std::max(worst_drift, std::abs(system.calcEnergy(state) - energy0));
    }
    std::cout << "[ measured ] energy drift " << worst_drift << " J of " << energy0 << " J\n";
    // Measured 1.1e-7 J of 5.5 J over 10 s, interpolated samples included (bound ~5x); a wrong
    // stage weight drifts by orders more.
    EXPECT_LT(worst_drift, 1e-7 * std::abs(energy0));
}

TEST(BogackiShampineRosenbrockIntegrator, AThrowingStageStopsItWithTimeAndState) {
    ModelSpec spec = makeArmModel(studyArmParameters());
    spec.muscles[0].excitation = std::make_shared<test::FailingExcitation>(0.5);
    const BuiltModel model(spec);
    BogackiShampineRosenbrockIntegrator integrator(model.getSystem());
    integrator.setMode(Mode::RosenbrockOnly);
    integrator.setAccuracy(1e-6);
    integrator.initialize(model.makeInitialState(true));
    double reached_s = 0.0;
    try {
        for (int k = 1; k <= 100; ++k) {
            reached_s = integrator.advanceTo(0.01 * k).getTime();
        }
        FAIL() << "the integrator passed the failing time";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("Rosenbrock-W integrator cannot advance time at t = "),
                  std::string::npos)
            << e.what();
    }
    // Samples up to 0.49 s came out; the state left behind is the last accepted one, just
    // before the failing time (each failed trial shrinks the step ×0.1 until it vanishes).
    EXPECT_NEAR(reached_s, 0.49, 1e-12);
    EXPECT_LT(integrator.getState().getTime(), 0.5);
    EXPECT_GT(integrator.getState().getTime(), 0.5 - 1e-9);
    EXPECT_GT(integrator.getNumStepsAttempted(), integrator.getNumStepsTaken() + 10);
}

TEST(BogackiShampineRosenbrockIntegrator, AnInterpolatedReportIsRealizedOnlyThroughTheReportStage) {
    // The same W steps reported twice: through Acceleration (the default) and through Dynamics.
    // A sample inside a step (1 s in, the W steps run freely) reaches only the report stage,
    // and every value realized by then is the same to the bit.
    const BuiltModel model(makeArmModel(studyArmParameters()));
    auto runTo = [&](BogackiShampineRosenbrockIntegrator& integrator, SimTK::Stage stage) {
        integrator.setAccuracy(1e-6);
        integrator.setPrescribedMotionIsSteady(true);
        integrator.setMode(Mode::RosenbrockOnly);
        integrator.setReportStage(stage);
        integrator.initialize(model.makeInitialState(true));
        for (int k = 1; k < 100; ++k) {
            integrator.advanceTo(0.01 * k);
        }
        return &integrator.advanceTo(1.0);
    };
    BogackiShampineRosenbrockIntegrator full(model.getSystem()), dynamics(model.getSystem());
    const SimTK::State& at_acceleration = *runTo(full, SimTK::Stage::Acceleration);
    const SimTK::State& at_dynamics = *runTo(dynamics, SimTK::Stage::Dynamics);
    EXPECT_EQ(at_acceleration.getSystemStage(), SimTK::Stage::Acceleration);
    EXPECT_EQ(at_dynamics.getSystemStage(), SimTK::Stage::Dynamics); // an interpolated sample
    const MuscleForce& muscle = model.getMuscles().at(0);
    EXPECT_EQ(muscle.getOutputs(at_dynamics).fiber_force_N,
              muscle.getOutputs(at_acceleration).fiber_force_N);
    EXPECT_EQ(muscle.getActivationDerivative(at_dynamics),
              muscle.getActivationDerivative(at_acceleration));
    for (int i = 0; i < at_dynamics.getNY(); ++i) {
        EXPECT_EQ(at_dynamics.getY()[i], at_acceleration.getY()[i]) << "y[" << i << "]";
    }
    EXPECT_EQ(dynamics.getNumRealizations(), full.getNumRealizations());
}

TEST(BogackiShampineRosenbrockIntegrator, RefusesWhatItCannotDo) {
    const test::ConstrainedPendulum pendulum;
    const SimTK::MultibodySystem& system = pendulum.system;
    BogackiShampineRosenbrockIntegrator integrator(system);
    EXPECT_THROW(integrator.initialize(system.getDefaultState()), std::invalid_argument);
    EXPECT_THROW(integrator.setAccuracy(1.0), InvalidParameterError);
    EXPECT_THROW(integrator.setFinalTime(std::nan("")), InvalidParameterError);
    EXPECT_THROW(integrator.setReportStage(SimTK::Stage::Report), InvalidParameterError);
    EXPECT_THROW(integrator.setReportStage(SimTK::Stage::Model), InvalidParameterError);

    const std::string refusal =
        test::interpolationRefusal(IntegratorKind::BogackiShampineRosenbrock);
    EXPECT_NE(refusal.find("interpolate_outputs is not available with bs23-rosw"),
              std::string::npos)
        << refusal;
}

} // namespace
} // namespace musclesim
