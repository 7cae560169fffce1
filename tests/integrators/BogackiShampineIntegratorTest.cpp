// musclesim's own Bogacki-Shampine 3(2) integrator: it reproduces OpenSim's reference run of the
// study, conserves the energy of the unactuated arm, converges at third order, keeps prescribed
// motion, rejects and retries steps whose evaluation throws, stops with time and state when it
// cannot go on, and refuses systems it cannot integrate.

#include "support/ConstrainedPendulum.h"
#include "support/Convergence.h"
#include "support/CsvTable.h"
#include "support/FailingExcitation.h"
#include "support/InterpolationRefusal.h"
#include "support/UnactuatedArm.h"

#include "musclesim/base/ParameterError.h"
#include "musclesim/integrators/BogackiShampineIntegrator.h"
#include "musclesim/integrators/StepControl.h"
#include "musclesim/model/ArmModels.h"
#include "musclesim/simulation/Simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace musclesim {
namespace {

using SimTK::Stage;

using test::worstDifference;

TEST(BogackiShampineIntegrator, ReproducesOpenSimsStudySimulation) {
    const auto reference = test::CsvTable::read(test::dataPath("simulations/paper_sim1.csv"));
    const BuiltModel model(makeArmModel(studyArmParameters()));
    SimulationOptions options;
    options.integrator = IntegratorKind::BogackiShampine;
    options.accuracy = 1e-10;
    options.calibrate_accuracy = false; // the integrator itself at this tolerance
    const SimulationResult result = simulate(model, options);
    ASSERT_TRUE(result.completed) << result.failure_message;
    ASSERT_EQ(result.trajectory.getNumRows(), reference.getNumRows());
    const double angle = worstDifference(result.trajectory.getColumn("elbow_angle"),
                                         reference.getColumn("elbow_angle"));
    const double force = worstDifference(result.trajectory.getColumn("fiber_force"),
                                         reference.getColumn("fiber_force"));
    const double activation = worstDifference(result.trajectory.getColumn("activation"),
                                              reference.getColumn("activation"));
    std::cout << "[ measured ] bs23 at 1e-10 vs OpenSim at 1e-9: angle " << angle << " rad, force "
              << force << " N, activation " << activation << "; "
              << result.statistics.derivative_evaluations << " evaluations\n";
    // Measured 1.7e-10 rad, 7.0e-7 N, 4.2e-9: the size of the reference's own integration error
    // at 1e-9 (ArmSimulationReferenceTest); bounds ~5-10x, well inside OpenSim's error at 1e-5.
    EXPECT_LT(angle, 2e-9);
    EXPECT_LT(force, 5e-6);
    EXPECT_LT(activation, 2e-8);
}

TEST(BogackiShampineIntegrator, ConservesTheEnergyOfTheUnactuatedArm) {
    const BuiltModel model(test::unactuatedArm(2.0, 1.5));
    const auto& system = model.getSystem();
    BogackiShampineIntegrator integrator(system);
    integrator.setAccuracy(1e-9);
    integrator.initialize(model.makeInitialState(false));
    const double energy0 = system.calcEnergy(integrator.getState());
    double worst_drift = 0.0;
    for (int k = 1; k <= 100; ++k) {
        while (integrator.getTime() < 0.1 * k) {
            integrator.step(0.1 * k);
        }
        worst_drift =
            std::max(worst_drift, std::abs(system.calcEnergy(integrator.getState()) - energy0));
    }
    std::cout << "[ measured ] energy drift " << worst_drift << " J of " << energy0 << " J\n";
    // Measured 7.5e-8 J of 5.5 J over 10 s (bound ~7x); a wrong stage weight drifts by orders more.
    EXPECT_LT(worst_drift, 1e-7 * std::abs(energy0));
}

/// The state after 1 s of study simulation 1, prescribing at every stage or only at the start.
SimTK::Vector stateAfterOneSecond(const BuiltModel& model, bool steady, int* steps) {
    BogackiShampineIntegrator integrator(model.getSystem());
    integrator.setAccuracy(1e-7);
    integrator.setPrescribedMotionIsSteady(steady);
    integrator.initialize(model.makeInitialState(true));
    while (integrator.getTime() < 1.0) {
        integrator.step(1.0);
    }
    *steps = integrator.getNumStepsTaken();
    return integrator.getState().getY();
}

TEST(BogackiShampineIntegrator, ASteadyLockNeedsPrescribingOnlyOnce) {
    // A shoulder locked by Motion::Steady (a coordinate limit reads it, so it stays a pin;
    // BuiltModel.h): skipping System::prescribe() at each stage must change nothing at all, bit
    // for bit, and the shoulder stays exactly where it was locked.
    ModelSpec spec = makeArmModel(studyArmParameters());
    CoordinateLimitParameters range; // -170..170 deg around the locked 0: never pushes
    range.lower_limit = -170.0;
    range.upper_limit = 170.0;
    spec.coordinate_limits.push_back({"shoulder_limit", "shoulder_coord_0", range});
    const BuiltModel model(spec);
    ASSERT_FALSE(model.getCoordinates().at(0).welded);
    int steps_every_stage = 0, steps_once = 0;
    const SimTK::Vector every_stage = stateAfterOneSecond(model, false, &steps_every_stage);
    const SimTK::Vector once = stateAfterOneSecond(model, true, &steps_once);
    EXPECT_EQ(steps_every_stage, steps_once);
    ASSERT_EQ(every_stage.size(), once.size());
    for (int i = 0; i < once.size(); ++i) {
        EXPECT_EQ(every_stage[i], once[i]) << "y[" << i << "]";
    }
    EXPECT_EQ(once[0], 0.0); // the shoulder's q
    EXPECT_EQ(once[2], 0.0); // and its u (y = q, u, z)
}

/// Elbow angle after 1 s of the unactuated arm, with every step forced to `step_s` (stop times
/// one step apart, a loose accuracy that never rejects).
double angleAfterOneSecond(const BuiltModel& model, double step_s) {
    BogackiShampineIntegrator integrator(model.getSystem());
    integrator.setAccuracy(0.5);
    integrator.setInitialStepSize(step_s);
    integrator.initialize(model.makeInitialState(false));
    const int steps = static_cast<int>(std::lround(1.0 / step_s));
    for (int k = 1; k <= steps; ++k) {
        integrator.step(k * step_s);
    }
    EXPECT_EQ(integrator.getNumStepsTaken(), steps);
    return model.getCoordinates().at(1).body.getOneQ(integrator.getState(), 0);
}

TEST(StepClipping, AClippedStepEndsAtTheStopTimeItself) {
    // Pairs (t, t_stop) for which t + (t_stop − t) rounds to the double below t_stop.
    const double pairs[][2] = {{0.2690570045897369, 2.3308445025757263},
                               {2.3709551613941326, 7.030407620656315},
                               {1.0243084344448552, 5.209384176131452}};
    for (const auto& pair : pairs) {
        const double t_s = pair[0], t_stop_s = pair[1];
        ASSERT_NE(t_s + (t_stop_s - t_s), t_stop_s); // the rounding this guards against
        const detail::ClippedStep step = detail::clipStep(t_s, 10.0, t_stop_s);
        EXPECT_TRUE(step.clipped);
        EXPECT_TRUE(step.advances);
        EXPECT_EQ(step.end_time_s, t_stop_s);
        EXPECT_EQ(step.step_s, t_stop_s - t_s);
    }
    // Within kStepStretch of the stop the step is stretched onto it; short of that it is kept.
    EXPECT_TRUE(detail::clipStep(0.0, 1.0 - 0.5e-3, 1.0).clipped);
    const detail::ClippedStep kept = detail::clipStep(0.0, 0.99, 1.0);
    EXPECT_FALSE(kept.clipped);
    EXPECT_EQ(kept.end_time_s, 0.99);
    // A step that rounds away does not advance (the integrators then stop with a message).
    EXPECT_FALSE(detail::clipStep(1.0, 1e-17, 2.0).advances);
    EXPECT_FALSE(detail::clipStep(1.0, 0.5, 1.0).advances);
}

TEST(BogackiShampineIntegrator, EndsExactlyAtEveryStopTime) {
    // The arm hanging at rest: no error, so steps grow ×5 and the step that reaches each stop
    // often starts below half of it, where t + (t_stop − t) can round away from t_stop.
    const BuiltModel model(test::unactuatedArm(0.0, 0.0));
    BogackiShampineIntegrator integrator(model.getSystem());
    integrator.initialize(model.makeInitialState(false));
    double t_stop_s = 0.01;
    for (int k = 1; k <= 100; ++k) {
        t_stop_s *= 2.3 + 0.9 * std::abs(std::sin(1.7 * k)); // irregular, >2x apart
        while (integrator.getTime() < t_stop_s) {
            integrator.step(t_stop_s);
            // Missing t_stop by an ulp leaves a sliver step of that ulp behind (or passes it).
            ASSERT_GT(integrator.getLastStepSize(), 1e-9 * t_stop_s) << "stop " << k;
        }
        ASSERT_EQ(integrator.getTime(), t_stop_s) << "stop " << k;
    }
}

TEST(BogackiShampineIntegrator, ConvergesAtThirdOrder) {
    const BuiltModel model(test::unactuatedArm(2.0, 0.0));
    const double order =
        test::observedOrder([&](double step_s) { return angleAfterOneSecond(model, step_s); });
    // Measured 3.01; a second-order slip (a wrong weight) gives 2, a fourth-order claim 4.
    EXPECT_NEAR(order, 3.0, 0.1);
}

TEST(BogackiShampineIntegrator, AThrowingTrialStageRejectsTheStepAndStopsWithTimeAndState) {
    ModelSpec spec = makeArmModel(studyArmParameters());
    spec.muscles[0].excitation = std::make_shared<test::FailingExcitation>(0.5);
    const BuiltModel model(spec);
    SimulationOptions options;
    options.integrator = IntegratorKind::BogackiShampine;
    options.t_end_s = 2.0;
    options.accuracy = 1e-6;
    const SimulationResult result = simulate(model, options);
    EXPECT_FALSE(result.completed);
    // Time cannot pass 0.5 s: each failed trial shrinks the step ×0.1 until it vanishes.
    EXPECT_LT(result.stopped_at_s, 0.5);
    EXPECT_GT(result.stopped_at_s, 0.5 - 1e-9);
    EXPECT_GT(result.statistics.steps_attempted, result.statistics.steps_taken + 10);
    EXPECT_EQ(result.trajectory.getNumRows(), 50u); // rows 0, 0.01, ..., 0.49 s kept
    EXPECT_NE(result.failure_message.find("cannot advance time at t = 0.4"), std::string::npos)
        << result.failure_message;
    EXPECT_NE(result.failure_message.find("biceps.activation = "), std::string::npos)
        << result.failure_message;
}

TEST(BogackiShampineIntegrator, RefusesConstraintsAndInterpolation) {
    const test::ConstrainedPendulum pendulum;
    const SimTK::MultibodySystem& system = pendulum.system;
    BogackiShampineIntegrator integrator(system);
    try {
        integrator.initialize(system.getDefaultState());
        FAIL() << "a constrained system was accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("nQErr = 0, nUErr = 1, nUDotErr = 1"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_THROW(integrator.setAccuracy(0.0), InvalidParameterError);
    EXPECT_THROW(integrator.setAccuracy(1.0), InvalidParameterError);
    try {
        integrator.setInitialStepSize(-0.01);
        FAIL() << "a negative step was accepted";
    } catch (const InvalidParameterError& e) {
        EXPECT_NE(std::string(e.what()).find("initial_step_size > 0 s"), std::string::npos)
            << e.what();
    }

    const std::string refusal = test::interpolationRefusal(IntegratorKind::BogackiShampine);
    EXPECT_NE(refusal.find("interpolate_outputs is not available with bs23"), std::string::npos)
        << refusal;
}

} // namespace
} // namespace musclesim
