// The muscle physics alone against OpenSim 4.5.2: at every kept row of OpenSim's four whole
// simulations, feed its state (activation, fiber length, path length and speed) to MillardMuscle
// and compare every output OpenSim reported for that state. No integrator is involved, so
// agreement is to the solvers' tolerances, not to integration error.

#include "support/CsvTable.h"

#include "musclesim/physics/MillardMuscle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace musclesim {
namespace {

struct ReferenceCase {
    std::string file;
    double max_isometric_force_N;
    double optimal_fiber_length_m;
    double tendon_slack_length_m;
};

MillardMuscle makeMuscle(const ReferenceCase& c) {
    MillardMuscleParameters p;
    p.max_isometric_force = c.max_isometric_force_N;
    p.optimal_fiber_length = c.optimal_fiber_length_m;
    p.tendon_slack_length = c.tendon_slack_length_m;
    return MillardMuscle("biceps", p);
}

class MillardMuscleReference : public ::testing::TestWithParam<ReferenceCase> {};

TEST_P(MillardMuscleReference, ReproducesOpenSimOutputsFromOpenSimStates) {
    const ReferenceCase& c = GetParam();
    const auto table = test::CsvTable::read(test::dataPath("simulations/" + c.file + ".csv"));
    const MillardMuscle muscle = makeMuscle(c);
    ASSERT_EQ(muscle.getFormulation(), MillardFormulation::ElasticDamped);

    const auto col = [&](const char* name) { return table.getColumn(name); };
    const auto activation = col("activation"), fiber_length = col("fiber_length"),
               mtu_length = col("mtu_length"), mtu_speed = col("mtu_lengthening_speed");
    struct Compared {
        const char* column;
        double MuscleOutputs::*member;
        double tolerance; // absolute, in the column's units
    };
    // Measured worst over the four simulations: forces 6.8e-11 N, fiber velocity 5.4e-12 m/s,
    // f_V 2.8e-12, f_L 8.4e-14 (the curves' u-solve tolerance, 2.2e-14 in x, times their slopes
    // and F_o = 200 N). Tolerances are ~10x those; geometry is identical algebra (1e-13).
    const Compared compared[] = {
        {"normalized_fiber_length", &MuscleOutputs::normalized_fiber_length, 1e-13},
        {"tendon_length", &MuscleOutputs::tendon_length_m, 1e-13},
        {"tendon_strain", &MuscleOutputs::tendon_strain, 1e-12},
        {"pennation_angle", &MuscleOutputs::pennation_angle_rad, 1e-15},
        {"active_force_length_multiplier", &MuscleOutputs::active_force_length_multiplier, 1e-12},
        {"passive_force_multiplier", &MuscleOutputs::passive_force_multiplier, 1e-12},
        {"force_velocity_multiplier", &MuscleOutputs::force_velocity_multiplier, 3e-11},
        {"fiber_velocity", &MuscleOutputs::fiber_velocity_mps, 6e-11},
        {"normalized_fiber_velocity", &MuscleOutputs::normalized_fiber_velocity, 1e-11},
        {"active_fiber_force", &MuscleOutputs::active_fiber_force_N, 7e-10},
        {"passive_fiber_force", &MuscleOutputs::passive_fiber_force_N, 2e-10},
        {"passive_fiber_elastic_force", &MuscleOutputs::passive_fiber_elastic_force_N, 1e-12},
        {"passive_fiber_damping_force", &MuscleOutputs::passive_fiber_damping_force_N, 2e-10},
        {"fiber_force", &MuscleOutputs::fiber_force_N, 7e-10},
        {"fiber_force_along_tendon", &MuscleOutputs::fiber_force_along_tendon_N, 7e-10},
        {"tendon_force", &MuscleOutputs::tendon_force_N, 7e-10},
    };
    std::size_t columns[std::size(compared)];
    for (std::size_t k = 0; k < std::size(compared); ++k) {
        const auto& names = table.getColumnNames();
        columns[k] = static_cast<std::size_t>(
            std::find(names.begin(), names.end(), compared[k].column) - names.begin());
        ASSERT_LT(columns[k], names.size()) << compared[k].column;
    }
    double worst[std::size(compared)] = {};
    for (std::size_t i = 0; i < table.getNumRows(); ++i) {
        const MuscleOutputs out =
            muscle.calcOutputs({activation[i], fiber_length[i], mtu_length[i], mtu_speed[i]});
        for (std::size_t k = 0; k < std::size(compared); ++k) {
            const double expected = table.getRow(i)[columns[k]];
            const double actual = out.*(compared[k].member);
            EXPECT_NEAR(actual, expected, compared[k].tolerance)
                << compared[k].column << " at row " << i;
            worst[k] = std::max(worst[k], std::abs(actual - expected));
        }
        // The equilibrium holds at every row to the velocity solve's tolerance, 1e-10 F_o.
        EXPECT_LE(std::abs(out.equilibrium_residual_N), 1e-10 * c.max_isometric_force_N);
    }
    for (std::size_t k = 0; k < std::size(compared); ++k) {
        std::cout << "[ measured ] " << c.file << " " << compared[k].column << ": max |error| "
                  << worst[k] << "\n";
    }
}

TEST_P(MillardMuscleReference, InitialEquilibriumMatchesOpenSim) {
    const ReferenceCase& c = GetParam();
    const auto table = test::CsvTable::read(test::dataPath("simulations/" + c.file + ".csv"));
    const MillardMuscle muscle = makeMuscle(c);
    // Row 0 is OpenSim's state after equilibrateMuscles at default_activation 0.05.
    const double mtu_length = table.getColumn("mtu_length")[0];
    const EquilibriumResult result = muscle.calcInitialEquilibrium(0.05, mtu_length);
    ASSERT_EQ(result.status, EquilibriumResult::Status::Converged);
    // Both stop at |residual| < 1e-8 F_o; over the series stiffness (~1e3-1e4 N/m here) that is
    // at most ~1e-9 m apart.
    EXPECT_NEAR(result.fiber_length_m, table.getColumn("fiber_length")[0], 1e-9);
    EXPECT_NEAR(result.tendon_force_N, table.getColumn("tendon_force")[0], 1e-6);
    EXPECT_LT(std::abs(result.residual_N), 1e-8 * c.max_isometric_force_N);
}

INSTANTIATE_TEST_SUITE_P(OpenSim452, MillardMuscleReference,
                         ::testing::Values(ReferenceCase{"readme_arm", 200.0, 0.6, 0.55},
                                           ReferenceCase{"paper_sim1", 109.0, 0.34, 0.125},
                                           ReferenceCase{"paper_sim2", 109.0, 0.34, 0.125},
                                           ReferenceCase{"paper_sim3", 109.0, 0.34, 0.125}),
                         [](const ::testing::TestParamInfo<ReferenceCase>& param_info) {
                             return param_info.param.file;
                         });

} // namespace
} // namespace musclesim
