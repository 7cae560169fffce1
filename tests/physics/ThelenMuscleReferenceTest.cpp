// Thelen2003Muscle alone against OpenSim 4.5.2: at every kept row of OpenSim's 3 s run of arm26
// without wrapping (data/arm26/arm26_nowrap_steps.csv, one row per 10 ms), feed each muscle's
// state (activation, fiber length, path length and lengthening speed) to ThelenMuscle and
// compare every output OpenSim reported for that state; and the equilibrium OpenSim's run
// started from. No integrator and no path are involved, so the agreement is that of the same
// closed-form equations in a different order of operations.

#include "support/Arm26Muscles.h"
#include "support/CsvTable.h"

#include "musclesim/physics/thelen/ThelenMuscle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace musclesim {
namespace {

const test::CsvTable& run() {
    static const test::CsvTable table =
        test::CsvTable::read(test::dataPath("arm26/arm26_nowrap_steps.csv"));
    return table;
}

class ThelenMuscleReference : public ::testing::TestWithParam<test::Arm26Muscle> {};

TEST_P(ThelenMuscleReference, ReproducesOpenSimOutputsFromOpenSimStates) {
    const test::Arm26Muscle& m = GetParam();
    const ThelenMuscle muscle(m.name, test::arm26Parameters(m));
    const auto col = [&](const char* output) { return run().getColumn(m.name + "." + output); };
    const auto activation = col("activation"), fiber_length = col("fiber_length"),
               mtu_length = col("mtu_length"), mtu_speed = col("mtu_lengthening_speed");
    struct Compared {
        const char* column;
        double MuscleOutputs::*member;
        double scale; ///< relative to max(|value|, scale): what "0" means in the column's unit
    };
    const double force_scale_N = 1e-6 * m.max_isometric_force_N;
    const Compared compared[] = {
        {"fiber_velocity", &MuscleOutputs::fiber_velocity_mps, 1e-6},
        {"pennation_angle", &MuscleOutputs::pennation_angle_rad, 1e-6},
        {"tendon_length", &MuscleOutputs::tendon_length_m, 1e-6},
        {"active_fiber_force", &MuscleOutputs::active_fiber_force_N, force_scale_N},
        {"passive_fiber_force", &MuscleOutputs::passive_fiber_force_N, force_scale_N},
        {"fiber_force", &MuscleOutputs::fiber_force_N, force_scale_N},
        {"tendon_force", &MuscleOutputs::tendon_force_N, force_scale_N},
    };
    std::size_t rows = 0;
    for (const Compared& c : compared) {
        const auto expected = col(c.column);
        double worst = 0.0;
        for (std::size_t i = 0; i < expected.size(); ++i) {
            const MuscleOutputs out =
                muscle.calcOutputs({activation[i], fiber_length[i], mtu_length[i], mtu_speed[i]});
            const double relative =
                std::abs(out.*c.member - expected[i]) / std::max(c.scale, std::abs(expected[i]));
            worst = std::max(worst, relative);
        }
        // The same closed forms in OpenSim's order of operations: measured equal to the last
        // bit at every row; 1e-14 leaves room for another C library's last bits of exp and
        // asin.
        EXPECT_LT(worst, 1e-14) << m.name << "." << c.column;
        rows = expected.size();
    }
    EXPECT_EQ(rows, 301u); // 0 to 3 s, every 10 ms
}

TEST_P(ThelenMuscleReference, StartsFromOpenSimsEquilibrium) {
    // OpenSim's run equilibrated every muscle at t = 0 from its default activation, the joints
    // at rest: the first row's fiber length is that equilibrium.
    const test::Arm26Muscle& m = GetParam();
    const ThelenMuscle muscle(m.name, test::arm26Parameters(m));
    const auto first = [&](const char* output) {
        return run().getColumn(m.name + "." + output)[0];
    };
    ASSERT_EQ(first("activation"), muscle.getDefaultActivationState());
    ASSERT_EQ(first("mtu_lengthening_speed"), 0.0);
    const EquilibriumResult r =
        muscle.calcEquilibrium(first("activation"), first("mtu_length"), 0.0);
    ASSERT_EQ(r.status, EquilibriumResult::Status::Converged) << m.name;
    // The same Newton iterates in the same order: measured equal to the last bit; 1e-14 as
    // above.
    EXPECT_NEAR(r.fiber_length_m, first("fiber_length"), 1e-14 * first("fiber_length")) << m.name;
    EXPECT_NEAR(r.tendon_force_N, first("tendon_force"), 1e-14 * first("tendon_force")) << m.name;
}

INSTANTIATE_TEST_SUITE_P(Arm26, ThelenMuscleReference, ::testing::ValuesIn(test::arm26Muscles()),
                         [](const ::testing::TestParamInfo<test::Arm26Muscle>& muscle) {
                             return muscle.param.name;
                         });

} // namespace
} // namespace musclesim
