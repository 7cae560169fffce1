// Every integrator musclesim offers runs the study's first simulation to its end, sample for
// sample, and at a tight accuracy agrees with OpenSim's accuracy-1e-9 reference.

#include "support/CsvTable.h"

#include "musclesim/model/ArmModels.h"
#include "musclesim/simulation/Simulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace musclesim {
namespace {

class IntegratorChoice : public ::testing::TestWithParam<IntegratorKind> {};

TEST_P(IntegratorChoice, RunsToTheEndAndAgreesWithOpenSim) {
    const auto reference = test::CsvTable::read(test::dataPath("simulations/paper_sim1.csv"));
    const BuiltModel model(makeArmModel(studyArmParameters()));
    SimulationOptions options;
    options.integrator = GetParam();
    options.t_end_s = 2.0;
    options.accuracy = 1e-8;
    const SimulationResult result = simulate(model, options);
    ASSERT_TRUE(result.completed) << result.failure_message;
    const auto times = result.trajectory.getColumn("time");
    ASSERT_EQ(times.size(), 201u);
    for (std::size_t i = 0; i < times.size(); ++i) {
        ASSERT_NEAR(times[i], 0.01 * static_cast<double>(i), 1e-12)
            << "row " << i; // no row missing or repeated
    }
    const auto angle = result.trajectory.getColumn("elbow_angle");
    const auto reference_angle = reference.getColumn("elbow_angle");
    double worst = 0.0;
    for (std::size_t i = 0; i < angle.size(); ++i) {
        worst = std::max(worst, std::abs(angle[i] - reference_angle[i]));
    }
    std::cout << "[ measured ] " << toString(GetParam()) << " at 1e-8, first 2 s: " << worst
              << " rad\n";
    // Measured 1.9e-11 (bs23-rosw) to 1.5e-10 (rk-merson, rk3, auto) rad with the calibrated
    // setting and the welded shoulder (6.8e-8 for cpodes before the calibration); 1.5e-9 rad is
    // ~10x the worst and far below what a wrong sample time (0.01 s at up to 0.5 rad/s) would show.
    EXPECT_LT(worst, 1.5e-9);
}

std::string integratorName(const ::testing::TestParamInfo<IntegratorKind>& param_info) {
    std::string name = toString(param_info.param);
    name.erase(std::remove(name.begin(), name.end(), '-'), name.end());
    return name;
}

INSTANTIATE_TEST_SUITE_P(All, IntegratorChoice,
                         ::testing::Values(IntegratorKind::RungeKuttaMerson,
                                           IntegratorKind::RungeKuttaFeldberg,
                                           IntegratorKind::RungeKutta3, IntegratorKind::CPodes,
                                           IntegratorKind::BogackiShampine,
                                           IntegratorKind::BogackiShampineRosenbrock,
                                           IntegratorKind::Automatic),
                         integratorName);

} // namespace
} // namespace musclesim
