// OpenSim's ConditionalPathPoint: a via point on the path only while a coordinate is in its range
// (widened by 1e-5 rad, as OpenSim's isActive). On the study arm with a via point on the humerus,
// active for elbow angles in [0.5, 1.5] rad: the length goes through it inside the range and
// straight outside, the moment arm is −dL/dq in each regime, the lengthening speed is −r u, the
// .osim reader takes the element and refuses a coordinate the model lacks, and a run goes through
// Simbody's realization (the plain-code dynamics does not do changing paths).

#include "support/ElbowArm.h"

#include "musclesim/io/OsimReader.h"
#include "musclesim/model/ArmModels.h"
#include "musclesim/model/BuiltModel.h"
#include "musclesim/model/PinTreeDynamics.h"
#include "musclesim/simulation/Simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace musclesim {
namespace {

constexpr double kRangeMin_rad = 0.5, kRangeMax_rad = 1.5;

ModelSpec armWithConditionalViaPoint() {
    ModelSpec spec = makeArmModel(studyArmParameters());
    PathPointSpec via;
    via.name = "via";
    via.body = "humerus";
    via.location_m = {0.08, 0.1, 0.0}; // in front of the humerus: the path bends over it
    via.condition_coordinate = spec.joints[1].coordinate_name;
    via.range_min_rad = kRangeMin_rad;
    via.range_max_rad = kRangeMax_rad;
    spec.muscles[0].path.insert(spec.muscles[0].path.begin() + 1, via);
    return spec;
}

struct Arm : test::ElbowArm {
    Arm() : ElbowArm(armWithConditionalViaPoint()) {}
    /// The length through the via point and straight, from the points themselves.
    double lengthThrough(double q, bool via) const {
        const SimTK::State s = at(q);
        const auto& points = biceps.getPath().getPoints();
        double total = 0.0;
        SimTK::Vec3 previous = points[0].body.findStationLocationInGround(s, points[0].p_BP);
        for (std::size_t i = 1; i < points.size(); ++i) {
            if (i == 1 && !via) {
                continue;
            }
            const SimTK::Vec3 p = points[i].body.findStationLocationInGround(s, points[i].p_BP);
            total += (p - previous).norm();
            previous = p;
        }
        return total;
    }
};

TEST(ConditionalPathPoint, ThePathGoesThroughThePointOnlyInsideItsWidenedRange) {
    const Arm arm;
    ASSERT_EQ(arm.biceps.getPath().getPoints().size(), 3u);
    for (const double q : {0.2, 0.5 - 2e-5, 1.5 + 2e-5, 2.0}) {
        EXPECT_EQ(arm.length(q), arm.lengthThrough(q, false)) << q;
    }
    for (const double q : {0.5 - 0.5e-5, 0.5, 1.0, 1.5, 1.5 + 0.5e-5}) {
        EXPECT_EQ(arm.length(q), arm.lengthThrough(q, true)) << q;
    }
    // The via point is off the straight line: it makes a difference.
    EXPECT_GT(arm.lengthThrough(1.0, true) - arm.lengthThrough(1.0, false), 1e-3);
}

TEST(ConditionalPathPoint, MomentArmAndSpeedAreTheLengthsDerivativesInEachRegime) {
    const Arm arm;
    for (const double q : {0.3, 1.0, 1.8}) {
        const double h = 1e-6; // central differences well inside one regime
        const double dL_dq = (arm.length(q + h) - arm.length(q - h)) / (2 * h);
        const SimTK::State s = arm.at(q, 2.0);
        // Truncation ~h² L''' and rounding ~1e-16 / h: below 1e-9 m.
        EXPECT_NEAR(arm.biceps.calcMomentArm(s, arm.elbow.body), -dL_dq, 1e-8) << q;
        EXPECT_NEAR(arm.biceps.getPath().calcKinematics(s).lengthening_speed_mps, 2.0 * dL_dq, 2e-8)
            << q;
    }
}

TEST(ConditionalPathPoint, ARunGoesThroughSimbodysRealization) {
    const Arm arm;
    EXPECT_EQ(PinTreeDynamics::make(arm.model), nullptr); // the path changes with the state
    SimulationOptions options;
    options.t_end_s = 1.0;
    options.integrator = IntegratorKind::BogackiShampineRosenbrock;
    const SimulationResult result = simulate(arm.model, options);
    ASSERT_TRUE(result.completed) << result.failure_message;
}

TEST(ConditionalPathPoint, TheReaderTakesItAndRefusesAnUnknownCoordinate) {
    const std::string path = std::string(MUSCLESIM_MODELS_DIR) + "/study_arm.osim";
    const std::string text = io::readOsimFileText(path);
    const std::string insertion = "<PathPoint name=\"insertion\">";
    const auto withPoint = [&](const std::string& coordinate) {
        std::string changed = text;
        changed.insert(changed.find(insertion),
                       "<ConditionalPathPoint name=\"via\"><socket_parent_frame>/bodyset/humerus"
                       "</socket_parent_frame><socket_coordinate>" +
                           coordinate +
                           "</socket_coordinate><location>0.04 0.1 0</location>"
                           "<range>0.5 1.5</range></ConditionalPathPoint>\n");
        return changed;
    };
    const ModelSpec model =
        io::parseOsimText(withPoint("/jointset/elbow/elbow_coord_0"), "arm.osim");
    const PathPointSpec& via = model.muscles.at(0).path.at(1);
    EXPECT_EQ(via.condition_coordinate, "elbow_coord_0");
    EXPECT_EQ(via.range_min_rad, 0.5);
    EXPECT_EQ(via.range_max_rad, 1.5);
    try {
        io::parseOsimText(withPoint("/jointset/elbow/wrist"), "arm.osim");
        ADD_FAILURE() << "an unknown coordinate was accepted";
    } catch (const io::OsimError& e) {
        EXPECT_NE(std::string(e.what()).find("reads coordinate 'wrist', which is not the "
                                             "coordinate of any pin joint"),
                  std::string::npos)
            << e.what();
    }
}

} // namespace
} // namespace musclesim
