// The contract every integrator musclesim offers keeps, run through simulate() as a user runs
// it (in the manner of Drake's typed integrator tests: one suite, every integrator): samples at
// exactly the times asked, agreement with OpenSim's accuracy-1e-9 reference at a tight accuracy,
// a smaller error at a tighter accuracy, the unactuated arm's energy conserved, a failing
// evaluation stopping the run with its time and state and the rows so far, and results that do
// not depend on what the model ran before. What is particular to one integrator (its order, its
// switching) is in that integrator's own tests.

#include "support/CsvTable.h"
#include "support/FailingExcitation.h"
#include "support/UnactuatedArm.h"

#include "musclesim/model/ArmModels.h"
#include "musclesim/simulation/Simulation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

namespace musclesim {
namespace {

using ::testing::HasSubstr;

class IntegratorContract : public ::testing::TestWithParam<IntegratorKind> {
protected:
    SimulationOptions optionsAt(double accuracy, double t_end_s) const {
        SimulationOptions options;
        options.integrator = GetParam();
        options.accuracy = accuracy;
        options.t_end_s = t_end_s;
        return options;
    }
};

/// The largest |elbow angle - OpenSim's| [rad] of study simulation 1's first 2 s.
double worstAngleError(const SimulationResult& result) {
    static const auto reference =
        test::CsvTable::read(test::dataPath("simulations/paper_sim1.csv"));
    const auto angle = result.trajectory.getColumn("elbow_angle");
    const auto reference_angle = reference.getColumn("elbow_angle");
    double worst = 0.0;
    for (std::size_t i = 0; i < angle.size(); ++i) {
        worst = std::max(worst, std::abs(angle[i] - reference_angle[i]));
    }
    return worst;
}

TEST_P(IntegratorContract, SamplesAtExactlyTheTimesAsked) {
    const BuiltModel model(makeArmModel(studyArmParameters()));
    SimulationOptions options = optionsAt(1e-5, 1.005); // the last interval is half as long
    options.output_interval_s = 0.01;
    const SimulationResult result = simulate(model, options);
    ASSERT_TRUE(result.completed) << result.failure_message;
    const auto times = result.trajectory.getColumn("time");
    ASSERT_EQ(times.size(), 102u); // 0, 0.01, ..., 1.00 and the end 1.005
    for (std::size_t k = 0; k + 1 < times.size(); ++k) {
        ASSERT_EQ(times[k], 0.01 * static_cast<double>(k)) << "row " << k;
    }
    EXPECT_EQ(times.back(), 1.005);
}

TEST_P(IntegratorContract, AgreesWithOpenSimAtATightAccuracy) {
    const BuiltModel model(makeArmModel(studyArmParameters()));
    const SimulationResult result = simulate(model, optionsAt(1e-8, 2.0));
    ASSERT_TRUE(result.completed) << result.failure_message;
    ASSERT_EQ(result.trajectory.getNumRows(), 201u);
    const double worst = worstAngleError(result);
    std::cout << "[ measured ] " << toString(GetParam()) << " at 1e-8, first 2 s: " << worst
              << " rad\n";
    // Measured 1.9e-11 (bs23-rosw) to 1.5e-10 (rk-merson, rk3, auto) rad; 1.5e-9 rad is ~10x the
    // worst and far below what a wrong sample time (0.01 s at up to 0.5 rad/s) would show.
    EXPECT_LT(worst, 1.5e-9);
}

TEST_P(IntegratorContract, ATighterAccuracyGivesASmallerError) {
    const BuiltModel model(makeArmModel(studyArmParameters()));
    const double loose = worstAngleError(simulate(model, optionsAt(1e-3, 2.0)));
    const double tight = worstAngleError(simulate(model, optionsAt(1e-6, 2.0)));
    std::cout << "[ measured ] " << toString(GetParam()) << ": " << loose << " rad at 1e-3, "
              << tight << " rad at 1e-6\n";
    // Three decades of accuracy: the error must fall by at least one (an integrator ignoring
    // its accuracy would give the same error at both).
    EXPECT_LT(tight, loose / 10.0);
}

TEST_P(IntegratorContract, ConservesTheEnergyOfTheUnactuatedArm) {
    const BuiltModel model(test::unactuatedArm(2.0, 1.5));
    const SimulationResult result = simulate(model, optionsAt(1e-6, 5.0));
    ASSERT_TRUE(result.completed) << result.failure_message;
    // The energy of each sample: the state set to the sampled angle and speed.
    const BuiltCoordinate& elbow = model.getCoordinates()[1];
    const auto angle = result.trajectory.getColumn("elbow_angle");
    const auto speed = result.trajectory.getColumn("elbow_speed");
    SimTK::State state = model.makeInitialState(false);
    auto energyAt = [&](std::size_t row) {
        elbow.body.setOneQ(state, 0, angle[row]);
        elbow.body.setOneU(state, 0, speed[row]);
        model.getSystem().realize(state, SimTK::Stage::Velocity);
        return model.getSystem().calcEnergy(state);
    };
    const double energy0 = energyAt(0);
    double worst_drift = 0.0;
    for (std::size_t row = 1; row < angle.size(); ++row) {
        worst_drift = std::max(worst_drift, std::abs(energyAt(row) - energy0));
    }
    std::cout << "[ measured ] " << toString(GetParam()) << " at 1e-6 over 5 s: drift "
              << worst_drift << " J of " << energy0 << " J\n";
    // Measured 2.2e-7 J (cpodes) to 3.2e-6 J (rk3) of 5.5 J; the bound is ~10x the worst, and an
    // integrator whose error control were off by an order would exceed it.
    EXPECT_LT(worst_drift, 6e-6 * std::abs(energy0));
}

TEST_P(IntegratorContract, AFailingEvaluationStopsTheRunWithItsTimeAndState) {
    ModelSpec spec = makeArmModel(studyArmParameters());
    spec.muscles[0].excitation = std::make_shared<test::FailingExcitation>(0.5);
    const BuiltModel model(spec);
    const SimulationResult result = simulate(model, optionsAt(1e-6, 2.0));
    EXPECT_FALSE(result.completed);
    // No integrator can pass 0.5 s, where every evaluation throws; each gets close to it (and
    // stops: none retries without end).
    EXPECT_LT(result.stopped_at_s, 0.5);
    EXPECT_GT(result.stopped_at_s, 0.4);
    // The rows before the failure are kept: 0, 0.01, ..., up to the last sample reached.
    const auto times = result.trajectory.getColumn("time");
    ASSERT_FALSE(times.empty());
    EXPECT_LE(times.back(), result.stopped_at_s);
    EXPECT_GE(times.size(), 41u); // 0 ... 0.40 s at least
    EXPECT_THAT(result.failure_message, HasSubstr("integration stopped at t = "));
    EXPECT_THAT(result.failure_message, HasSubstr("biceps.activation = "));
}

TEST_P(IntegratorContract, AFailureOfTheFirstEvaluationStopsAtTheInitialState) {
    // Before the integrator has a state of its own, the run reports the one it started from.
    ModelSpec spec = makeArmModel(studyArmParameters());
    spec.muscles[0].excitation = std::make_shared<test::FailingExcitation>(0.0);
    const BuiltModel model(spec);
    const SimulationResult result =
        simulateFrom(model, model.makeInitialState(false), optionsAt(1e-5, 1.0));
    EXPECT_FALSE(result.completed);
    EXPECT_EQ(result.stopped_at_s, 0.0);
    EXPECT_EQ(result.trajectory.getNumRows(), 0u);
    EXPECT_THAT(result.failure_message, HasSubstr("integration stopped at t = 0 s"));
    EXPECT_THAT(result.failure_message, HasSubstr("last state: t = 0 s"));
}

TEST_P(IntegratorContract, ResultsDoNotDependOnWhatTheModelRanBefore) {
    const BuiltModel model(makeArmModel(studyArmParameters()));
    const SimulationOptions options = optionsAt(1e-5, 1.0);
    const SimulationResult first = simulate(model, options);
    SimulationOptions other = optionsAt(1e-3, 0.7);
    other.output_interval_s = 0.003;
    (void)simulate(model, other); // another run of the same model between the two
    const SimulationResult again = simulate(model, options);
    ASSERT_TRUE(first.completed && again.completed);
    EXPECT_EQ(first.trajectory.getValues(), again.trajectory.getValues()); // bit for bit
    EXPECT_EQ(first.statistics.steps_taken, again.statistics.steps_taken);
}

std::string integratorName(const ::testing::TestParamInfo<IntegratorKind>& param_info) {
    std::string name = toString(param_info.param);
    name.erase(std::remove(name.begin(), name.end(), '-'), name.end());
    return name;
}

INSTANTIATE_TEST_SUITE_P(All, IntegratorContract,
                         ::testing::Values(IntegratorKind::RungeKuttaMerson,
                                           IntegratorKind::RungeKuttaFeldberg,
                                           IntegratorKind::RungeKutta3, IntegratorKind::CPodes,
                                           IntegratorKind::BogackiShampine,
                                           IntegratorKind::BogackiShampineRosenbrock,
                                           IntegratorKind::Automatic),
                         integratorName);

} // namespace
} // namespace musclesim
