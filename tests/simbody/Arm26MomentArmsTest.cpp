// OpenSim's arm26 without its wrap objects: every muscle's path length and its moment arms about
// both coordinates over OpenSim's 13 x 13 posture grid (data/arm26/moment_arms_nowrap.csv,
// OpenSim 4.5.2's GeometryPath length and computeMomentArm), through the CustomJoints read as
// pins about their axes and multi-point paths across ground, humerus and forearm.

#include "support/CsvTable.h"

#include "musclesim/io/OsimReader.h"
#include "musclesim/model/BuiltModel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

namespace musclesim {
namespace {

TEST(Arm26MomentArms, PathLengthsAndMomentArmsMatchOpenSimOverThePostureGrid) {
    const auto grid = test::CsvTable::read(test::dataPath("arm26/moment_arms_nowrap.csv"));
    ASSERT_EQ(grid.getNumRows(), 169u); // 13 x 13 postures
    const BuiltModel model(io::readOsimFile(test::dataPath("arm26/arm26_nowrap.osim")));
    const auto& coordinates = model.getCoordinates();
    ASSERT_EQ(coordinates.size(), 2u);
    const auto shoulder = grid.getColumn("r_shoulder_elev");
    const auto elbow = grid.getColumn("r_elbow_flex");
    double worst_length_m = 0.0, worst_arm_m = 0.0;
    for (const MuscleForce& muscle : model.getMuscles()) {
        const std::string m = muscle.getName();
        const auto length = grid.getColumn(m + ".length");
        const auto arm_shoulder = grid.getColumn(m + ".moment_arm.r_shoulder_elev");
        const auto arm_elbow = grid.getColumn(m + ".moment_arm.r_elbow_flex");
        for (std::size_t i = 0; i < grid.getNumRows(); ++i) {
            SimTK::State state = model.getSystem().getDefaultState();
            coordinates[0].body.setOneQ(state, 0, shoulder[i]);
            coordinates[1].body.setOneQ(state, 0, elbow[i]);
            model.getSystem().realize(state, SimTK::Stage::Position);
            worst_length_m =
                std::max(worst_length_m, std::abs(muscle.getPath().calcLength(state) - length[i]));
            worst_arm_m = std::max(
                {worst_arm_m,
                 std::abs(muscle.calcMomentArm(state, coordinates[0].body) - arm_shoulder[i]),
                 std::abs(muscle.calcMomentArm(state, coordinates[1].body) - arm_elbow[i])});
        }
    }
    // The same geometry rounded differently (a pin about a rotated z against OpenSim's
    // quaternion rotation about the axis): measured 3.3e-16 m in length and 9.2e-17 m in moment
    // arm; the bounds are ~10x. A wrong axis or frame is off by millimetres.
    std::cout << "[ measured ] arm26 path lengths " << worst_length_m << " m, moment arms "
              << worst_arm_m << " m\n";
    EXPECT_LT(worst_length_m, 4e-15);
    EXPECT_LT(worst_arm_m, 1e-15);
}

} // namespace
} // namespace musclesim
