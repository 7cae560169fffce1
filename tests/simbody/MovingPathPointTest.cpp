// OpenSim's MovingPathPoint: a path point whose location in its body is a function of a
// coordinate, (f_x, f_y, f_z)(q) with q clamped to the coordinate's range, while its velocity and
// ∂p/∂q use the unclamped q (OpenSim's getVelocity, getdPointdQ). On the study arm with the
// biceps' insertion sliding along the forearm as the elbow turns: the location follows the
// functions, the moment arm (through the system Jacobian and about the pin alone, both with the
// point's generalized force) is −dL/dq by central differences, the lengthening speed is dL/dq u,
// the .osim reader takes the element and refuses what OpenSim refuses, and a run goes through
// Simbody's realization.

#include "support/CsvTable.h"
#include "support/ElbowArm.h"

#include "musclesim/io/OsimReader.h"
#include "musclesim/model/ArmModels.h"
#include "musclesim/model/BuiltModel.h"
#include "musclesim/model/PinTreeDynamics.h"
#include "musclesim/physics/functions/ClosedFormFunctions.h"
#include "musclesim/simulation/Simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>

namespace musclesim {
namespace {

constexpr double kRangeMin_rad = 0.2, kRangeMax_rad = 2.4;

ModelSpec armWithMovingInsertion() {
    ModelSpec spec = makeArmModel(studyArmParameters());
    spec.joints[1].range_min_rad = kRangeMin_rad;
    spec.joints[1].range_max_rad = kRangeMax_rad;
    PathPointSpec& insertion = spec.muscles[0].path.back();
    const double y0_m = insertion.location_m[1];
    insertion.moving_coordinate = spec.joints[1].coordinate_name;
    insertion.moving_location = {
        std::make_shared<SineFunction>(SineFunction::Parameters{0.01, 2.0, 0.0, 0.015}), // x [m]
        std::make_shared<LinearFunction>(std::vector<double>{0.005, y0_m}),              // y [m]
        std::make_shared<ConstantExcitation>(0.002)};                                    // z [m]
    return spec;
}

struct Arm : test::ElbowArm {
    Arm() : ElbowArm(armWithMovingInsertion()) {}
    const PathPoint& insertion() const { return biceps.getPath().getPoints().back(); }
};

TEST(MovingPathPoint, ItsLocationFollowsItsFunctionsOfTheClampedCoordinate) {
    const Arm arm;
    ASSERT_TRUE(arm.insertion().isMoving());
    for (const double q : {0.3, 1.0, 2.0}) {
        const SimTK::Vec3 p = arm.insertion().calcLocation(arm.at(q));
        EXPECT_EQ(p[0], 0.01 * std::sin(2.0 * q) + 0.015) << q;
        EXPECT_EQ(p[2], 0.002);
    }
    // Beyond the range the location stays where the range ends; its derivative does not (OpenSim
    // takes it at the unclamped q).
    EXPECT_EQ(arm.insertion().calcLocation(arm.at(2.9)), arm.insertion().calcLocation(arm.at(2.4)));
    EXPECT_EQ(arm.insertion().calcLocationDerivative(arm.at(2.9))[0], 0.02 * std::cos(2.0 * 2.9));
}

TEST(MovingPathPoint, TheMomentArmIsMinusTheLengthsDerivativeIncludingThePointsOwnMotion) {
    const Arm arm;
    const auto& elbow_pin = static_cast<const SimTK::MobilizedBody::Pin&>(arm.elbow.body);
    const SimTK::UIndex u = arm.elbow.body.getFirstUIndex(arm.at(1.0));
    for (const double q : {0.4, 1.0, 1.6, 2.2}) {
        // Central differences of L: error h^2 L'''/6 ~ 1e-13 m, rounding 1e-16 / h ~ 1e-10 m;
        // the bounds are ~10x what is measured.
        const double h = 1e-6;
        const double minus_dL_dq = -(arm.length(q + h) - arm.length(q - h)) / (2 * h);
        const SimTK::State s = arm.at(q);
        const double through_jacobian =
            arm.biceps.getPath().calcMomentArms(s, arm.model.getMatter())[u];
        const double about_pin = arm.biceps.getPath().calcMomentArmAboutPin(s, elbow_pin);
        EXPECT_NEAR(through_jacobian, minus_dL_dq, 3e-10) << q; // measured 3.2e-11 m
        EXPECT_NEAR(about_pin, through_jacobian, 3e-16) << q;   // one sum, two orders: 2.8e-17
        // The point's own motion is part of it: without it the arm would be off by its sliding
        // along the last segment, far more than the bounds above.
        const auto& points = arm.biceps.getPath().getPoints();
        const SimTK::Vec3 origin_G =
            points.front().body.findStationLocationInGround(s, points.front().calcLocation(s));
        const SimTK::Vec3 insertion_G =
            arm.insertion().body.findStationLocationInGround(s, arm.insertion().calcLocation(s));
        const SimTK::Vec3 e = (insertion_G - origin_G).normalize();
        const double sliding =
            ~(arm.insertion().body.getBodyRotation(s) * arm.insertion().calcLocationDerivative(s)) *
            e;
        EXPECT_GT(std::abs(sliding), 1e-4) << q;
    }
}

TEST(MovingPathPoint, TheLengtheningSpeedIsTheLengthsRateOfChange) {
    const Arm arm;
    for (const double q : {0.5, 1.3, 2.1}) {
        const double u = 1.7; // rad/s
        const double h = 1e-6;
        const double dL_dq = (arm.length(q + h) - arm.length(q - h)) / (2 * h);
        const double speed =
            arm.biceps.getPath().calcKinematics(arm.at(q, u)).lengthening_speed_mps;
        EXPECT_NEAR(speed, dL_dq * u, 4e-10) << q; // measured 3.7e-11 m/s, the difference's
    }
}

/// models/study_arm.osim with its insertion a MovingPathPoint sliding along the forearm.
std::string studyArmWithMovingInsertionText(const std::string& y_socket) {
    std::ifstream in(test::modelPath("study_arm.osim"));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string begin = "<PathPoint name=\"insertion\">";
    const auto start = text.find(begin);
    const auto end = text.find("</PathPoint>", start) + std::string("</PathPoint>").size();
    const std::string moving =
        "<MovingPathPoint name=\"insertion\">"
        "<socket_parent_frame>/bodyset/radius</socket_parent_frame>"
        "<socket_x_coordinate>/jointset/elbow/elbow_coord_0</socket_x_coordinate>"
        "<socket_y_coordinate>" +
        y_socket +
        "</socket_y_coordinate>"
        "<socket_z_coordinate>/jointset/elbow/elbow_coord_0</socket_z_coordinate>"
        "<x_location><SimmSpline name=\"x\"><x>0 1 2 3</x><y>0.01 0.015 0.018 0.02</y>"
        "</SimmSpline></x_location>"
        "<y_location><LinearFunction name=\"y\"><coefficients>0.005 0.14</coefficients>"
        "</LinearFunction></y_location>"
        "</MovingPathPoint>";
    text.replace(start, end - start, moving);
    return text;
}

TEST(MovingPathPoint, TheReaderTakesItAndARunGoesThroughSimbody) {
    const ModelSpec spec = io::parseOsimText(
        studyArmWithMovingInsertionText("/jointset/elbow/elbow_coord_0"), "moving.osim");
    const PathPointSpec& insertion = spec.muscles[0].path.back();
    ASSERT_TRUE(insertion.isMoving());
    EXPECT_EQ(insertion.moving_coordinate, "elbow_coord_0");
    EXPECT_EQ(insertion.moving_location[2]->calcValue(1.0), 0.0); // OpenSim's default Constant 0
    EXPECT_DOUBLE_EQ(insertion.moving_location[1]->calcValue(1.0), 0.145);
    const BuiltModel model(spec);
    EXPECT_EQ(PinTreeDynamics::make(model), nullptr); // the path changes with q
    SimulationOptions options;
    options.t_end_s = 0.5;
    options.integrator = IntegratorKind::BogackiShampineRosenbrock;
    const SimulationResult result = simulate(model, options);
    EXPECT_TRUE(result.completed) << result.failure_message;
}

TEST(MovingPathPoint, TheReaderRefusesWhatOpenSimRefuses) {
    auto errorOf = [](const std::string& text) {
        try {
            io::parseOsimText(text, "moving.osim");
        } catch (const std::exception& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    // Its three coordinates must be one (OpenSim throws at connect); an empty socket differs.
    EXPECT_NE(errorOf(studyArmWithMovingInsertionText("")).find("one coordinate for all three"),
              std::string::npos);
    EXPECT_NE(errorOf(studyArmWithMovingInsertionText("/jointset/shoulder/shoulder_coord_0"))
                  .find("one coordinate for all three"),
              std::string::npos);
    std::string absent = studyArmWithMovingInsertionText("/jointset/elbow/elbow_coord_0");
    for (std::size_t at;
         (at = absent.find("/jointset/elbow/elbow_coord_0</socket")) != std::string::npos;) {
        absent.replace(at, std::string("/jointset/elbow/elbow_coord_0").size(), "knee_angle");
    }
    EXPECT_NE(errorOf(absent).find("follows coordinate 'knee_angle'"), std::string::npos)
        << errorOf(absent);
}

} // namespace
} // namespace musclesim
