// A run's limits (simulation/Simulation.h): a table longer than kMaxSampleRows is refused before
// the run; a model stiffer than any physiological one stops at its step budget with its rows so
// far, instead of running without end; and an input beyond what the model can take stops the run
// at the first non-finite state or output, instead of writing inf and NaN with success.

#include "musclesim/base/ParameterError.h"
#include "musclesim/base/PhysicalRange.h"
#include "musclesim/model/ArmModels.h"
#include "musclesim/physics/Excitation.h"
#include "musclesim/physics/functions/ClosedFormFunctions.h"
#include "musclesim/physics/reflexes/ReflexLaw.h"
#include "musclesim/simulation/Simulation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

namespace musclesim {
namespace {

using ::testing::HasSubstr;

std::string refusalOf(const SimulationOptions& options) {
    const BuiltModel model(makeArmModel(studyArmParameters()));
    try {
        simulate(model, options);
    } catch (const InvalidParameterError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(RunBudget, ATableLongerThanTheRowLimitIsRefusedBeforeTheRun) {
    SimulationOptions options;
    options.t_end_s = 1e20; // its row count overflowed a long before
    EXPECT_THAT(refusalOf(options), HasSubstr("1e+20 s sampled every 0.01 s is 1e+22 rows"));
    options.t_end_s = 10.0;
    options.output_interval_s = 1e-9;
    EXPECT_THAT(refusalOf(options), HasSubstr("is 10000000001 rows; a run keeps at most 10000000"));
    // One row past the limit: 10,000,001 rows (100,000 s every 0.01 s, and t = 0).
    options.output_interval_s = 0.01;
    options.t_end_s = 1e5;
    EXPECT_THAT(refusalOf(options), HasSubstr("is 10000001 rows"));
}

/// The stiffest arm the physical ranges allow (base/PhysicalRange.h): the largest muscle force on
/// the lightest forearm. It takes about 1.6 million steps a simulated second.
ArmParameters stiffestArm() {
    ArmParameters arm = studyArmParameters();
    arm.max_isometric_force_N = kMuscleForceRange.max;
    arm.radius_mass_kg = kBodyMassRange.min;
    arm.radius_inertia_kgm2 = 1e-9;
    return arm;
}

TEST(RunBudget, AModelFarStifferThanPhysiologicalStopsAtItsStepBudgetKeepingItsRows) {
    const BuiltModel model(makeArmModel(stiffestArm()));
    SimulationOptions options;
    options.integrator = IntegratorKind::BogackiShampineRosenbrock;
    options.t_end_s = 0.1;
    options.output_interval_s = 1e-3;
    const SimulationResult result = simulate(model, options);
    EXPECT_FALSE(result.completed);
    EXPECT_THAT(result.failure_message, HasSubstr("more than 1.1e+05 steps, the budget"));
    EXPECT_GE(result.trajectory.getNumRows(), 1u); // the initial row at least is kept
    EXPECT_LE(result.statistics.steps_taken, kStepBudgetBase + kStepBudgetPerSecond * 0.1 + 1);
}

TEST(RunBudget, AStiffModelWithADelayedReflexStopsAtItsBudgetWithinOneDelay) {
    // Each delay line keeps every step of the last delay and each copy of the State copies it:
    // with tiny steps every step copied all the steps before it, and the run slowed without end
    // (105,000 steps, each copying up to 105,000 entries).
    ModelSpec spec = makeArmModel(stiffestArm());
    spec.muscles[0].reflexes.push_back(
        {"toy", std::make_shared<ToyReflexLaw>(ToyReflexLaw::Parameters{1.0}), 0.02});
    SimulationOptions options;
    options.integrator = IntegratorKind::BogackiShampineRosenbrock;
    options.t_end_s = 0.05;
    const SimulationResult result = simulate(BuiltModel(spec), options);
    EXPECT_FALSE(result.completed);
    EXPECT_THAT(result.failure_message,
                HasSubstr("more than 2000 steps within one reflex delay (20 ms)"));
    EXPECT_LE(result.statistics.steps_taken, kMaxStepsPerReflexDelay + 1);
}

/// Every value of every row is finite.
bool everyValueFinite(const Trajectory& trajectory) {
    for (double value : trajectory.getValues()) {
        if (!std::isfinite(value)) {
            return false;
        }
    }
    return true;
}

/// The study arm driven by `excitation` for 0.05 s with bs23-rosw.
SimulationResult runBrieflyWith(const std::shared_ptr<const ExcitationSource>& excitation) {
    ModelSpec spec = makeArmModel(studyArmParameters());
    spec.setEveryExcitation(excitation);
    SimulationOptions options;
    options.integrator = IntegratorKind::BogackiShampineRosenbrock;
    options.t_end_s = 0.05;
    return simulate(BuiltModel(spec), options);
}

TEST(RunLimits, AnExcitationBeyondTheModelStopsAtTheFirstNonFiniteOutput) {
    // A constant excitation of 1e308: the activation's derivative overflows at t = 0 (its column
    // was inf in every row of a run that ended with success).
    const SimulationResult result =
        runBrieflyWith(std::make_shared<const ConstantExcitation>(1e308));
    EXPECT_FALSE(result.completed);
    EXPECT_EQ(result.stopped_at_s, 0.0);
    EXPECT_THAT(result.failure_message, HasSubstr("the output activation_derivative is inf"));
    EXPECT_TRUE(everyValueFinite(result.trajectory)); // what is kept is numbers
}

TEST(RunLimits, AStateThatStopsBeingANumberStopsTheRunAtThatStep) {
    // A sine of amplitude and frequency 1e308: the fiber's state overflows within microseconds.
    const SimulationResult result = runBrieflyWith(
        std::make_shared<const SineFunction>(SineFunction::Parameters{1e308, 1e308, 0.0, 0.0}));
    EXPECT_FALSE(result.completed);
    EXPECT_LT(result.stopped_at_s, 0.01);
    EXPECT_THAT(result.failure_message, HasSubstr("of the system is inf"));
    EXPECT_TRUE(everyValueFinite(result.trajectory));
}

} // namespace
} // namespace musclesim
