// The study arm written as plain equations (tests/support/ArmEquations.h: a pendulum with the
// muscle's closed-form path), integrated without Simbody, against OpenSim's reference run. It
// checks the physics independently of the Simbody model, and the Simbody model against it.

#include "support/CsvTable.h"

#include "support/ArmEquations.h"

#include <gtest/gtest.h>

#include <cmath>

namespace musclesim {
namespace {

TEST(ArmEquations, ReproduceOpenSimWithoutSimbody) {
    const bench::ArmEquations arm(studyArmParameters());
    const auto reference = test::CsvTable::read(test::dataPath("simulations/paper_sim1.csv"));
    const auto angle = reference.getColumn("elbow_angle"),
               force = reference.getColumn("fiber_force");
    std::size_t row = 0;
    double worst_angle = 0, worst_force = 0;
    arm.integrate(10.0, 0.01, 1e-9, [&](double t, const auto& y, const MuscleOutputs& out) {
        ASSERT_NEAR(t, reference.getRow(row)[0], 1e-9);
        worst_angle = std::max(worst_angle, std::abs(y[0] - angle[row]));
        worst_force = std::max(worst_force, std::abs(out.fiber_force_N - force[row]));
        ++row;
    });
    EXPECT_EQ(row, reference.getNumRows());
    std::cout << "[ measured ] plain equations vs OpenSim: angle " << worst_angle << " rad, force "
              << worst_force << " N\n";
    // Measured 1.1e-10 rad and 8.3e-7 N: the integrators' own errors at accuracy 1e-9, the size
    // of OpenSim's reproducibility. Bounds ~10x.
    EXPECT_LT(worst_angle, 1.5e-9);
    EXPECT_LT(worst_force, 1e-5);
}

TEST(ArmEquations, PathGeometryMatchesTheStudyArm) {
    const bench::ArmEquations arm(studyArmParameters());
    // At 90 degrees the path is the hypotenuse of 0.32 and 0.11 m (OpenSim: 0.3383784863137726).
    EXPECT_NEAR(arm.pathLength(0.5 * M_PI), 0.3383784863137726, 1e-15);
    EXPECT_NEAR(arm.momentArm(0.5 * M_PI), 0.32 * 0.11 / 0.3383784863137726, 1e-15);
}

} // namespace
} // namespace musclesim
