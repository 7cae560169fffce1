// The initial-equilibrium solve over a dense grid of muscles and states: every point must converge
// or end in the documented fiber-at-minimum-length outcome — never a throw, never NaN.
// (OpenSim's own initialization fails somewhere on such grids: opensim-core PR #2729.)

#include "musclesim/physics/MillardMuscle.h"

#include <gtest/gtest.h>

#include <cmath>

namespace musclesim {
namespace {

TEST(EquilibriumGrid, EveryPointConvergesOrRestsAtTheMinimumLength) {
    constexpr double kOptimalFiberLength_m = 0.1;
    int points = 0, converged = 0, at_minimum = 0, failed = 0, bracketed = 0;
    std::string first_failure;
    // 2 formulations x 10 pennations x 10 slack lengths x 10 activations x 12 path lengths =
    // 24,000 points.
    for (const double damping : {0.1, 0.0}) {
        for (int ip = 0; ip < 10; ++ip) {
            const double pennation_rad = 0.5 * ip / 9.0;
            for (int is = 0; is < 10; ++is) {
                const double slack_m = kOptimalFiberLength_m * (0.5 + 1.5 * is / 9.0);
                MillardMuscleParameters p;
                p.optimal_fiber_length = kOptimalFiberLength_m;
                p.tendon_slack_length = slack_m;
                p.pennation_angle_at_optimal = pennation_rad;
                p.fiber_damping = damping; // 0: the undamped elastic-tendon formulation
                const MillardMuscle muscle("grid", p);
                for (int ia = 0; ia < 10; ++ia) {
                    const double activation = 0.01 + 0.99 * ia / 9.0;
                    for (int il = 0; il < 12; ++il) {
                        // From a slack tendon with the shortest fiber to over-stretched: tendon
                        // slack plus 0.3 to 2 optimal fiber lengths along the tendon.
                        const double path_m =
                            slack_m + kOptimalFiberLength_m * (0.3 + 1.7 * il / 11.0);
                        ++points;
                        try {
                            const EquilibriumResult r =
                                muscle.calcInitialEquilibrium(activation, path_m);
                            ASSERT_TRUE(std::isfinite(r.fiber_length_m) &&
                                        std::isfinite(r.tendon_force_N))
                                << "NaN at pennation " << pennation_rad << ", slack " << slack_m
                                << ", activation " << activation << ", path " << path_m;
                            bracketed += r.bracketed ? 1 : 0;
                            if (r.status == EquilibriumResult::Status::Converged) {
                                ++converged;
                                ASSERT_LT(std::abs(r.residual_N), 1e-8 * p.max_isometric_force);
                            } else {
                                ASSERT_EQ(r.status,
                                          EquilibriumResult::Status::FiberAtMinimumLength);
                                ASSERT_EQ(r.fiber_length_m, muscle.getMinimumFiberLength());
                                ++at_minimum;
                            }
                        } catch (const std::exception& e) {
                            if (failed++ == 0) {
                                first_failure = e.what();
                            }
                        }
                    }
                }
            }
        }
    }
    std::cout << "[ measured ] " << points << " points: " << converged << " converged, "
              << at_minimum << " at the minimum fiber length (" << bracketed
              << " of them where OpenSim's Newton gives up), " << failed << " failed\n";
    EXPECT_GE(points, 10000);
    EXPECT_EQ(failed, 0) << "first: " << first_failure;
}

TEST(EquilibriumGrid, WhereOpenSimGivesUpTheFiberRestsAtItsMinimum) {
    // Undamped (active force-length floor 0.1, so an active fiber always pulls) with a path so
    // short that the tendon is slack at every allowed fiber length (0.08 m - 0.05 m of slack <
    // l_min = 0.04441 m): no equilibrium exists. OpenSim's Newton wanders to a long fiber and
    // throws MuscleCannotEquilibrate after 200 iterations.
    MillardMuscleParameters p;
    p.optimal_fiber_length = 0.1;
    p.tendon_slack_length = 0.05;
    p.fiber_damping = 0.0;
    const MillardMuscle muscle("grid", p);
    const EquilibriumResult r = muscle.calcInitialEquilibrium(0.01, 0.08);
    EXPECT_TRUE(r.bracketed);
    EXPECT_EQ(r.status, EquilibriumResult::Status::FiberAtMinimumLength);
    EXPECT_EQ(r.fiber_length_m, muscle.getMinimumFiberLength());
    EXPECT_GT(r.residual_N, 0.0); // the fiber out-pulls the tendon even at its minimum length
    EXPECT_THROW(muscle.calcInitialEquilibrium(NAN, 0.08), MuscleCannotEquilibrateError);
}

} // namespace
} // namespace musclesim
