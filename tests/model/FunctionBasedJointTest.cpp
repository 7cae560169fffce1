// CustomJoints that are not pins, built as Simbody's function-based mobilizer as OpenSim builds
// every CustomJoint: a rotation that is a function of the coordinate moves the body as a pin at
// that angle, a translation moves it along the parent frame's axis by its function, a passive arm
// on such a joint conserves its energy, the moment arm is still −dL/dq, and the .osim reader
// takes these joints and refuses what cannot drive one.

#include "support/CsvTable.h"
#include "support/ElbowArm.h"

#include "musclesim/io/OsimReader.h"
#include "musclesim/model/ArmModels.h"
#include "musclesim/model/BuiltModel.h"
#include "musclesim/physics/functions/ClosedFormFunctions.h"
#include "musclesim/physics/functions/SimmSpline.h"
#include "musclesim/simulation/Simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>

namespace musclesim {
namespace {

using Function = std::shared_ptr<const ExcitationSource>;

/// The study arm with its elbow a CustomJoint of `rotation` about z and `slide` along x (the
/// other rotations and translations constant 0).
ModelSpec armWithCustomElbow(Function rotation, Function slide) {
    ModelSpec spec = makeArmModel(studyArmParameters());
    PinJointSpec& elbow = spec.joints[1];
    const auto zero = std::make_shared<ConstantExcitation>(0.0);
    elbow.spatial_transform = {{{0, 0, 1}, std::move(rotation), true},
                               {{1, 0, 0}, zero, false},
                               {{0, 1, 0}, zero, false},
                               {{1, 0, 0}, slide ? slide : zero, slide != nullptr},
                               {{0, 1, 0}, zero, false},
                               {{0, 0, 1}, zero, false}};
    return spec;
}

const Function kIdentity = std::make_shared<LinearFunction>(std::vector<double>{1.0, 0.0});

TEST(FunctionBasedJoint, ARotationOfTheCoordinateMovesTheBodyAsAPinAtThatAngle) {
    // rotation = 2 q + 0.1: the forearm where the pin puts it at 2 q + 0.1.
    const test::ElbowArm geared(armWithCustomElbow(
        std::make_shared<LinearFunction>(std::vector<double>{2.0, 0.1}), nullptr));
    const test::ElbowArm pin(makeArmModel(studyArmParameters()));
    for (const double q : {0.0, 0.4, 1.1}) {
        const SimTK::Transform X_G_custom = geared.elbow.body.getBodyTransform(geared.at(q));
        const SimTK::Transform X_G_pin = pin.elbow.body.getBodyTransform(pin.at(2 * q + 0.1));
        EXPECT_LE((X_G_custom.p() - X_G_pin.p()).norm(), 5e-16) << q; // measured 3.9e-17 m
        EXPECT_LE(std::abs(X_G_custom.R().convertRotationToAngleAxis()[0] -
                           X_G_pin.R().convertRotationToAngleAxis()[0]),
                  1e-15) // rounding of the angle's conversion (measured 0)
            << q;
    }
}

TEST(FunctionBasedJoint, ATranslationMovesTheBodyAlongTheParentFramesAxis) {
    const SimmSpline slide_m({0.0, 1.0, 2.0, 3.0}, {0.0, 0.01, 0.015, 0.017});
    const test::ElbowArm sliding(
        armWithCustomElbow(kIdentity, std::make_shared<SimmSpline>(slide_m)));
    const test::ElbowArm pin(makeArmModel(studyArmParameters()));
    for (const double q : {0.3, 1.5, 2.5}) {
        // X_G,child = X_G,parent X_PF X_FM(q) X_BM^-1 with X_FM = (R(q, z), f(q) x): the
        // translation is along F's x, unrotated, so the whole body shifts by R_GF f(q) x.
        const SimTK::Transform X_Gs = sliding.elbow.body.getBodyTransform(sliding.at(q));
        const SimTK::Transform X_Gp = pin.elbow.body.getBodyTransform(pin.at(q));
        const SimTK::Rotation R_GF =
            pin.elbow.body.getParentMobilizedBody().getBodyRotation(pin.at(q)) *
            pin.elbow.body.getDefaultInboardFrame().R();
        const SimTK::Vec3 expected = X_Gp.p() + R_GF * SimTK::Vec3(slide_m.calcValue(q), 0, 0);
        EXPECT_LE((X_Gs.p() - expected).norm(), 6e-16) << q; // measured 5.6e-17 m
    }
}

TEST(FunctionBasedJoint, APassiveArmOnASlidingJointConservesItsEnergy) {
    // The forearm swings under gravity while its elbow slides 2 cm sin(q) along x: no muscle,
    // nothing dissipates, so kinetic + potential energy stays what it was.
    ModelSpec spec = armWithCustomElbow(
        kIdentity, std::make_shared<SineFunction>(SineFunction::Parameters{0.02, 1.0, 0.0, 0.0}));
    spec.muscles.clear();
    spec.joints[1].default_value_rad = 1.2;
    const BuiltModel model(spec);
    SimulationOptions options;
    options.t_end_s = 2.0;
    options.integrator = IntegratorKind::RungeKuttaMerson;
    options.accuracy = 1e-10;
    double e0 = NAN, worst = 0.0, swing = 0.0;
    options.record_state = [&](const SimTK::State& s) {
        model.getSystem().realize(s, SimTK::Stage::Dynamics);
        const double e = model.getSystem().calcEnergy(s);
        e0 = std::isnan(e0) ? e : e0;
        worst = std::max(worst, std::abs(e - e0));
        swing = std::max(swing, std::abs(model.getCoordinates()[1].getAngle(s) - 1.2));
    };
    const SimulationResult result = simulate(model, options);
    ASSERT_TRUE(result.completed) << result.failure_message;
    EXPECT_GT(swing, 0.5);  // it swings
    EXPECT_LE(worst, 1e-9); // J; measured 7.5e-11 J at accuracy 1e-10
    std::cout << "[ measured ] energy drift " << worst << " J over a swing of " << swing
              << " rad\n";
}

TEST(FunctionBasedJoint, TheMomentArmIsMinusTheLengthsDerivative) {
    const test::ElbowArm sliding(armWithCustomElbow(
        kIdentity, std::make_shared<SineFunction>(SineFunction::Parameters{0.02, 1.0, 0.0, 0.0})));
    for (const double q : {0.5, 1.2, 2.0}) {
        const double h = 1e-6;
        const double minus_dL_dq = -(sliding.length(q + h) - sliding.length(q - h)) / (2 * h);
        const double arm = sliding.biceps.calcMomentArm(sliding.at(q), sliding.elbow.body);
        EXPECT_NEAR(arm, minus_dL_dq, 3e-10) << q; // measured 3.2e-11 m (the differences' rounding)
    }
}

/// The study arm file with its elbow PinJoint replaced by a CustomJoint turning about z
/// (rotation3, as a pin) whose translation1 is `function_xml` of `coordinates`.
std::string studyArmWithCustomElbow(const std::string& function_xml,
                                    const std::string& coordinates = "elbow_coord_0") {
    std::ifstream in(test::modelPath("study_arm.osim"));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto start = text.find("<PinJoint name=\"elbow\">");
    const auto end = text.find("</PinJoint>", start);
    std::string joint = text.substr(start, end - start);
    joint.replace(0, std::string("<PinJoint").size(), "<CustomJoint");
    joint += "<SpatialTransform>"
             "<TransformAxis name=\"rotation3\"><coordinates>elbow_coord_0</coordinates>"
             "<axis>0 0 1</axis><LinearFunction name=\"function\"><coefficients>1 0"
             "</coefficients></LinearFunction></TransformAxis>"
             "<TransformAxis name=\"translation1\"><coordinates>" +
             coordinates + "</coordinates><axis>1 0 0</axis>" + function_xml +
             "</TransformAxis>"
             "</SpatialTransform></CustomJoint>";
    text.replace(start, end + std::string("</PinJoint>").size() - start, joint);
    return text;
}

TEST(FunctionBasedJoint, TheReaderTakesOneCoordinatesTransformsAndRefusesTheRest) {
    const ModelSpec spec =
        io::parseOsimText(studyArmWithCustomElbow("<SimmSpline name=\"function\"><x>0 1 2 3</x>"
                                                  "<y>0 0.01 0.015 0.017</y></SimmSpline>"),
                          "custom.osim");
    const PinJointSpec& elbow = spec.joints[1];
    ASSERT_TRUE(elbow.isFunctionBased());
    EXPECT_TRUE(elbow.spatial_transform[3].of_coordinate);
    EXPECT_FALSE(elbow.spatial_transform[4].of_coordinate);
    EXPECT_DOUBLE_EQ(elbow.spatial_transform[3].function->calcValue(1.0), 0.01);
    const BuiltModel model(spec); // and it builds
    SimulationOptions options;
    options.t_end_s = 0.2;
    EXPECT_TRUE(simulate(model, options).completed);

    auto errorOf = [](const std::string& text) {
        try {
            io::parseOsimText(text, "custom.osim");
        } catch (const std::exception& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    const std::string step = errorOf(studyArmWithCustomElbow(
        "<StepFunction name=\"function\"><transition_start_time>0</transition_start_time>"
        "<transition_end_time>1</transition_end_time></StepFunction>"));
    EXPECT_NE(step.find("StepFunction, which has no second derivative"), std::string::npos) << step;
    const std::string two = errorOf(studyArmWithCustomElbow(
        "<LinearFunction name=\"function\"><coefficients>1 0</coefficients></LinearFunction>",
        "shoulder_coord_0"));
    EXPECT_NE(two.find("one coordinate, the joint's own"), std::string::npos) << two;
}

} // namespace
} // namespace musclesim
