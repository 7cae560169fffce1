// A run's budgets (simulation/Simulation.h): a table longer than kMaxSampleRows is refused before
// the run, and a model stiffer than any physiological one stops at its step budget with its rows
// so far, instead of running without end.

#include "musclesim/base/ParameterError.h"
#include "musclesim/model/ArmModels.h"
#include "musclesim/simulation/Simulation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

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

TEST(RunBudget, AModelFarStifferThanPhysiologicalStopsAtItsStepBudgetKeepingItsRows) {
    ArmParameters arm = studyArmParameters();
    arm.max_isometric_force_N = 1e30; // it ran without end
    const BuiltModel model(makeArmModel(arm));
    SimulationOptions options;
    options.integrator = IntegratorKind::BogackiShampineRosenbrock;
    options.t_end_s = 0.001;
    options.output_interval_s = 1e-4;
    const SimulationResult result = simulate(model, options);
    EXPECT_FALSE(result.completed);
    EXPECT_THAT(result.failure_message, HasSubstr("more than 1e+05 steps, the budget"));
    EXPECT_GE(result.trajectory.getNumRows(), 1u); // the initial row at least is kept
    EXPECT_LE(result.statistics.steps_taken, kStepBudgetBase + kStepBudgetPerSecond * 0.001 + 1);
}

} // namespace
} // namespace musclesim
