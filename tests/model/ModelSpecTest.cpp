// ModelSpec validation as a whole, and the builder's frames and inertias against OpenSim's
// conventions.

#include "musclesim/base/PhysicalRange.h"
#include "musclesim/model/ArmModels.h"
#include "musclesim/model/BuiltModel.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <string>
#include <utility>

namespace musclesim {
namespace {

using ::testing::HasSubstr;

std::string errorOf(const std::function<void(ModelSpec&)>& mutate) {
    ModelSpec spec = makeArmModel(studyArmParameters());
    mutate(spec);
    try {
        spec.validate();
    } catch (const InvalidModelError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(ModelSpecValidation, TheArmsAreValid) {
    EXPECT_NO_THROW(makeArmModel(studyArmParameters()).validate());
    EXPECT_NO_THROW(makeArmModel(readmeArmParameters()).validate());
}

TEST(ModelSpecValidation, NamesTheElementAndField) {
    EXPECT_EQ(errorOf([](ModelSpec& m) { m.bodies[0].mass_kg = 0.0; }),
              "body 'humerus': mass = 0 kg; allowed: mass > 0 kg");
    EXPECT_EQ(errorOf([](ModelSpec& m) { m.bodies[1].inertia_kgm2 = {-1, 1, 1, 0, 0, 0}; }),
              "body 'radius': inertia Ixx = -1 kg m^2; allowed: >= 0");
    EXPECT_EQ(errorOf([](ModelSpec& m) { m.bodies[1].inertia_kgm2 = {3, 1, 1, 0, 0, 0}; }),
              "body 'radius': inertia moments (3, 1, 1) kg m^2 violate the triangle inequality "
              "(each must be at most the sum of the other two)");
    EXPECT_EQ(errorOf([](ModelSpec& m) { m.joints[1].parent_body = "scapula"; }),
              "joint 'elbow': parent body 'scapula' does not exist");
    EXPECT_EQ(errorOf([](ModelSpec& m) { m.joints[1].child_body = "humerus"; }),
              "joint 'elbow': body 'humerus' is already the child of another joint");
    EXPECT_EQ(errorOf([](ModelSpec& m) { m.joints.pop_back(); }),
              "body 'radius': no joint connects it (each body needs one pin joint)");
    EXPECT_EQ(errorOf([](ModelSpec& m) { m.muscles[0].path.pop_back(); }),
              "muscle 'biceps': its path has 1 point(s); it needs at least an origin and an "
              "insertion");
    EXPECT_EQ(errorOf([](ModelSpec& m) { m.muscles[0].path[1].body = "ulna"; }),
              "muscle 'biceps': path point 'insertion' is on body 'ulna', which does not exist");
    EXPECT_EQ(errorOf([](ModelSpec& m) { m.muscles[0].parameters.tendon_slack_length = -0.1; }),
              "muscle 'biceps': biceps: tendon_slack_length = -0.1 is out of range; allowed: "
              "tendon_slack_length > 0 m");
    // Zero inertia is allowed (OpenSim's README arm has point masses).
    EXPECT_EQ(errorOf([](ModelSpec& m) { m.bodies[0].inertia_kgm2 = {0, 0, 0, 0, 0, 0}; }),
              "(no error)");
}

TEST(ModelSpecValidation, RefusesWhatNoAnimalHasWithTheRangeNamed) {
    // Each value here ran: to a crash (a fiber of 1e-300 m), without end (1e30 N), or to
    // garbage with success (an angle of 1e300 rad). The ranges: base/PhysicalRange.h.
    EXPECT_EQ(errorOf([](ModelSpec& m) { m.muscles[0].parameters.optimal_fiber_length = 1e-300; }),
              "muscle 'biceps': biceps: optimal_fiber_length = 1e-300 is out of range; allowed: "
              "0.0001 m to 10 m (a muscle's or tendon's length)");
    EXPECT_EQ(errorOf([](ModelSpec& m) { m.muscles[0].parameters.max_isometric_force = 1e30; }),
              "muscle 'biceps': biceps: max_isometric_force = 1e+30 is out of range; allowed: "
              "0.001 N to 1e+06 N (a muscle's force)");
    EXPECT_EQ(errorOf([](ModelSpec& m) { m.muscles[0].parameters.tendon_slack_length = 20.0; }),
              "muscle 'biceps': biceps: tendon_slack_length = 20 is out of range; allowed: "
              "0.0001 m to 10 m (a muscle's or tendon's length)");
    EXPECT_EQ(errorOf([](ModelSpec& m) { m.joints[1].default_value_rad = 1e300; }),
              "joint 'elbow': elbow_coord_0.default_value = 1e+300 rad is out of range; allowed: "
              "-1000 rad to 1000 rad (an angle)");
    EXPECT_EQ(errorOf([](ModelSpec& m) { m.bodies[1].mass_kg = 1e-9; }),
              "body 'radius': mass = 1e-09 kg is out of range; allowed: 1e-06 kg to 10000 kg (a "
              "body's mass)");
    EXPECT_EQ(errorOf([](ModelSpec& m) { m.bodies[1].mass_center_m[1] = 1e3; }),
              "body 'radius': mass_center = (0, 1000, 0) m is out of range; allowed: each "
              "component -100 m to 100 m (a position)");
    EXPECT_EQ(errorOf([](ModelSpec& m) { m.gravity_mps2[1] = -1e9; }),
              "model 'bicep_curl': gravity = (0, -1e+09, 0) m/s^2 is out of range; allowed: each "
              "component -1000 m/s^2 to 1000 m/s^2 (gravity)");
    EXPECT_EQ(errorOf([](ModelSpec& m) { m.muscles[0].path[0].location_m[0] = -500.0; }),
              "muscle 'biceps': path point 'origin' location = (-500, 0.32, 0) m is out of "
              "range; allowed: each component -100 m to 100 m (a position)");
    const auto law = std::make_shared<ToyReflexLaw>(ToyReflexLaw::Parameters{});
    EXPECT_EQ(errorOf([&](ModelSpec& m) {
                  m.muscles[0].reflexes.push_back({"r", law, 0.0, 1e-300});
              }),
              "muscle 'biceps': reflex 'r': lag = 1e-300 s; allowed: 0 (none) or 0.0001 s to "
              "1000 s (a time constant)");
    EXPECT_EQ(errorOf([&](ModelSpec& m) {
                  m.muscles[0].reflexes.push_back({"r", law, 1e4, 0.0});
              }),
              "muscle 'biceps': reflex 'r': delay = 10000 s; allowed: 0 (none) or 0.0001 s to "
              "1000 s (a transmission delay)");
    // Both ends of a range are in it.
    EXPECT_EQ(errorOf([](ModelSpec& m) {
                  m.muscles[0].parameters.max_isometric_force = kMuscleForceRange.max;
                  m.bodies[1].mass_kg = kBodyMassRange.min;
              }),
              "(no error)");
}

TEST(ModelSpecValidation, RefusesANameTheTablesCannotCarry) {
    // A muscle named tri,ceps broke the CSV header, the sweep summary and the .sto.
    EXPECT_EQ(errorOf([](ModelSpec& m) { m.muscles[0].name = "tri,ceps"; }),
              "muscle 'tri,ceps': its name has ',', which the tables' headers cannot carry; "
              "allowed: any character but , \" | / \\ * + and control characters (tab, newline)");
    EXPECT_THAT(errorOf([](ModelSpec& m) { m.bodies[1].name = "radius\nulna"; }),
                HasSubstr("body 'radius\nulna': its name has a control character (code 10),"));
    EXPECT_THAT(errorOf([](ModelSpec& m) { m.joints[1].coordinate_name = "elbow|flexion"; }),
                HasSubstr("joint 'elbow': its coordinate's name has '|', which"));
    const auto law = std::make_shared<ToyReflexLaw>(ToyReflexLaw::Parameters{});
    EXPECT_THAT(
        errorOf([&](ModelSpec& m) {
            m.muscles[0].reflexes.push_back({"a\tb", law});
        }),
        HasSubstr("muscle 'biceps': reflex 'a\tb': its name has a control character (code 9),"));
    // Spaces, dots, dashes and letters of any script are names OpenSim takes; so does musclesim.
    EXPECT_EQ(errorOf([](ModelSpec& m) { m.muscles[0].name = "biceps brachii-long.head_é"; }),
              "(no error)");
}

/// The kind and name the error carries as fields (what a file reader points at its element by).
std::pair<ModelElementKind, std::string> elementOf(const std::function<void(ModelSpec&)>& mutate) {
    ModelSpec spec = makeArmModel(studyArmParameters());
    mutate(spec);
    try {
        spec.validate();
    } catch (const InvalidModelError& e) {
        return {e.getElementKind(), e.getElementName()};
    }
    return {ModelElementKind::Model, "(no error)"};
}

TEST(ModelSpecValidation, TheErrorCarriesTheElementsKindAndName) {
    using Kind = ModelElementKind;
    EXPECT_EQ(elementOf([](ModelSpec& m) { m.bodies[1].mass_kg = -1.0; }),
              std::make_pair(Kind::Body, std::string("radius")));
    EXPECT_EQ(elementOf([](ModelSpec& m) { m.joints[1].parent_body = "scapula"; }),
              std::make_pair(Kind::Joint, std::string("elbow")));
    EXPECT_EQ(elementOf([](ModelSpec& m) { m.muscles[0].path.pop_back(); }),
              std::make_pair(Kind::Muscle, std::string("biceps")));
    EXPECT_EQ(elementOf([](ModelSpec& m) {
                  m.coordinate_limits.push_back({"limit", "no_such_coordinate", {}});
              }),
              std::make_pair(Kind::CoordinateLimit, std::string("limit")));
    EXPECT_EQ(elementOf([](ModelSpec& m) { m.gravity_mps2[1] = NAN; }),
              std::make_pair(Kind::Model, std::string("bicep_curl")));
}

TEST(ModelSpecValidation, RefusesTwoReflexesOfAMuscleWithOneName) {
    // Their outputs are named after them: two columns of one name.
    EXPECT_EQ(errorOf([](ModelSpec& m) {
                  const auto law = std::make_shared<ToyReflexLaw>(ToyReflexLaw::Parameters{});
                  m.muscles[0].reflexes.push_back({"r", law, 0.0, 0.0});
                  m.muscles[0].reflexes.push_back({"r", law, 0.0, 0.0});
              }),
              "muscle 'biceps': reflex 'r' is the name of another of its reflexes; each needs its "
              "own (its outputs are named after it)");
}

TEST(ModelSpecValidation, RefusesAJointLoopNotConnectedToGround) {
    EXPECT_EQ(errorOf([](ModelSpec& m) {
                  m.joints[0].parent_body = "radius"; // humerus <- radius <- humerus
              }),
              "joint 'shoulder': is part of a loop not connected to ground");
}

TEST(ModelBuilder, InertiaIsShiftedFromTheMassCenterToTheBodyOrigin) {
    const BuiltModel model(makeArmModel(studyArmParameters()));
    const auto& mass_properties =
        model.getBody("radius").getBodyMassProperties(model.makeInitialState(false));
    // Izz about the origin = Izz about the mass center + m d², d = 0.08 m (OpenSim's convention).
    EXPECT_NEAR(mass_properties.getInertia().getMoments()[2], 0.0187 + 1.32 * 0.08 * 0.08, 1e-15);
    EXPECT_NEAR(mass_properties.getInertia().getMoments()[1], 0.0187, 1e-15); // along the offset
    EXPECT_EQ(mass_properties.getMass(), 1.32);
}

TEST(ModelBuilder, JointOffsetFramesPlaceTheBodies) {
    const BuiltModel model(makeArmModel(studyArmParameters()));
    const SimTK::State state = model.makeInitialState(false);
    // Shoulder at Ground's origin, humerus origin (its distal end, the elbow) 0.32 m below it.
    EXPECT_NEAR(
        (model.getBody("humerus").getBodyOriginLocation(state) - SimTK::Vec3(0, -0.32, 0)).norm(),
        0.0, 1e-15);
    // At 90 degrees of flexion the radius points horizontally from the elbow: its origin (distal
    // end) is 0.25 m from the elbow, at the elbow's height.
    const SimTK::Vec3 radius_origin = model.getBody("radius").getBodyOriginLocation(state);
    EXPECT_NEAR(radius_origin[1], -0.32, 1e-15);
    EXPECT_NEAR(std::abs(radius_origin[0]), 0.25, 1e-15);
}

TEST(ModelBuilder, ABodyOrientationOffsetRotatesAboutXThenYThenZ) {
    ModelSpec spec = makeArmModel(studyArmParameters());
    spec.joints[0].parent_frame.orientation_rad = {0.0, 0.0, 0.5 * M_PI}; // shoulder frame turned
    const BuiltModel model(spec);
    const SimTK::State state = model.makeInitialState(false);
    // The humerus hangs along the frame's -y, which a +90 degree z rotation turns to +x.
    EXPECT_NEAR(
        (model.getBody("humerus").getBodyOriginLocation(state) - SimTK::Vec3(0.32, 0, 0)).norm(),
        0.0, 1e-15);
}

/// The study arm with the shoulder locked at 0.7 rad; with `limit_on_shoulder` a coordinate
/// limit reads the shoulder (its range holds 0.7 rad: no torque), which keeps it a pin held by
/// Motion::Steady rather than a weld.
ModelSpec armLockedAtAnAngle(bool limit_on_shoulder) {
    ModelSpec spec = makeArmModel(studyArmParameters());
    spec.joints[0].default_value_rad = 0.7;
    if (limit_on_shoulder) {
        CoordinateLimitParameters range;
        range.lower_limit = -170.0;
        range.upper_limit = 170.0;
        spec.coordinate_limits.push_back({"shoulder_limit", "shoulder_coord_0", range});
    }
    return spec;
}

TEST(ModelBuilder, ALockedCoordinateIsAWeldWithThePinsKinematicsAndDynamics) {
    const BuiltModel welded(armLockedAtAnAngle(false)), pinned(armLockedAtAnAngle(true));
    ASSERT_TRUE(welded.getCoordinates().at(0).welded);
    ASSERT_FALSE(pinned.getCoordinates().at(0).welded);
    SimTK::State w = welded.makeInitialState(true), p = pinned.makeInitialState(true);
    // Nothing of the shoulder left to integrate: the elbow's q and u and the muscle's states.
    EXPECT_EQ(w.getNY(), p.getNY() - 2);
    EXPECT_EQ(welded.getCoordinates().at(0).getAngle(w), 0.7);
    EXPECT_EQ(welded.getCoordinates().at(0).getSpeed(w), 0.0);
    welded.getSystem().realize(w, SimTK::Stage::Acceleration);
    pinned.getSystem().realize(p, SimTK::Stage::Acceleration);
    // The same bodies where the pin puts them (measured: identical; 1e-15 is ~10 ulps of 0.3 m).
    for (const char* body : {"humerus", "radius"}) {
        const SimTK::Transform X_w = welded.getBody(body).getBodyTransform(w);
        const SimTK::Transform X_p = pinned.getBody(body).getBodyTransform(p);
        std::cout << "[ measured ] " << body << " " << (X_w.p() - X_p.p()).norm() << " m, "
                  << (X_w.R().asMat33() - X_p.R().asMat33()).norm() << "\n";
        EXPECT_LT((X_w.p() - X_p.p()).norm(), 1e-15) << body;
        EXPECT_LT((X_w.R().asMat33() - X_p.R().asMat33()).norm(), 1e-15) << body;
    }
    // The same equilibrium and the same elbow acceleration (measured: identical; 1e-13 rad/s²
    // is ~10 ulps of its 24 rad/s², for forward dynamics of different size).
    EXPECT_EQ(welded.getMuscles().at(0).getFiberLength(w),
              pinned.getMuscles().at(0).getFiberLength(p));
    const double udot_w = welded.getCoordinates().at(1).body.getOneUDot(w, 0);
    const double udot_p = pinned.getCoordinates().at(1).body.getOneUDot(p, 0);
    std::cout << "[ measured ] elbow udot " << udot_w << " vs " << udot_p << ", difference "
              << udot_w - udot_p << "\n";
    EXPECT_NEAR(udot_w, udot_p, 1e-13);
    EXPECT_GT(std::abs(udot_p), 1.0); // the arm at 0.7 rad is not in balance: a real check
}

} // namespace
} // namespace musclesim
