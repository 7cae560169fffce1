// What the reader refuses of the elements arm26 brought in, each with the file, the line and what
// is allowed: a CustomJoint of several coordinates or with parallel axes,
// a Thelen2003Muscle OpenSim's class cannot be (a rigid tendon) or with a property out of range,
// and a ConditionalPathPoint without a coordinate or with a reversed range. Nothing is written:
// these are reads.

#include "support/CsvTable.h"

#include "musclesim/io/OsimReader.h"

#include <gtest/gtest.h>

#include <string>

namespace musclesim::io {
namespace {

const std::string kArm26 = test::dataPath("arm26/arm26_nowrap.osim");

/// arm26's text with the first `from` after `after` replaced by `to`.
std::string arm26With(const std::string& after, const std::string& from, const std::string& to) {
    std::string text = readOsimFileText(kArm26);
    const auto at = text.find(from, text.find(after));
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
}

std::string errorOf(const std::string& text) {
    try {
        parseOsimText(text, "arm26.osim");
    } catch (const OsimError& e) {
        return e.what();
    }
    return "(no error)";
}

void expectRefused(const std::string& text, const std::string& message) {
    const std::string error = errorOf(text);
    EXPECT_EQ(error.rfind("arm26.osim:", 0), 0u) << error;
    EXPECT_NE(error.find(message), std::string::npos) << error;
}

const char kConstant[] = "<Constant name=\"function\">\n\t\t\t\t\t\t\t\t<value>0</value>";

TEST(Arm26Refusals, ACustomJointOfSeveralCoordinatesOrParallelAxesIsRefused) {
    // The elbow's rotation a function of both coordinates: one coordinate per joint is read.
    expectRefused(arm26With("<CustomJoint name=\"r_elbow\">",
                            "<coordinates>r_elbow_flex</coordinates>",
                            "<coordinates>r_elbow_flex r_shoulder_elev</coordinates>"),
                  "CustomJoint 'r_elbow': rotation1 is a function of 'r_elbow_flex' and more");
    // Two rotation axes parallel: OpenSim refuses the transform itself.
    expectRefused(arm26With("<TransformAxis name=\"rotation2\">", "<axis>0 1 0</axis>",
                            "<axis>0.99826135999999999 -0 0.058898020000000002</axis>"),
                  "CustomJoint 'r_shoulder': rotation2 and rotation3 are parallel");
    // A translation (the shoulder 1 cm off) or a scaled rotation is no pin: such joints are
    // read as Simbody's function-based mobilizer (tests/model/FunctionBasedJointTest.cpp).
    const ModelSpec offset = parseOsimText(
        arm26With("<TransformAxis name=\"translation1\">", kConstant,
                  "<Constant name=\"function\">\n\t\t\t\t\t\t\t\t<value>0.01</value>"),
        "arm26.osim");
    EXPECT_TRUE(offset.joints[0].isFunctionBased());
    EXPECT_FALSE(offset.joints[1].isFunctionBased());
}

TEST(Arm26Refusals, AThelenMuscleOpenSimsClassCannotBeIsRefused) {
    expectRefused(arm26With("<Thelen2003Muscle name=\"BRA\">", "<optimal_force>1</optimal_force>",
                            "<optimal_force>1</optimal_force><ignore_tendon_compliance>true"
                            "</ignore_tendon_compliance>"),
                  "Thelen2003Muscle 'BRA' has ignore_tendon_compliance true");
    expectRefused(
        arm26With("<Thelen2003Muscle name=\"BRA\">", "<Flen>1.8</Flen>", "<Flen>0.9</Flen>"),
        "BRA: Flen = 0.9 is out of range; allowed: Flen > 1");
}

TEST(Arm26Refusals, AConditionalPathPointNeedsACoordinateAndAnOrderedRange) {
    const std::string point = "<PathPoint name=\"BRA-P1\">";
    const std::string conditional = "<ConditionalPathPoint name=\"BRA-via\"><socket_parent_frame>"
                                    "/bodyset/r_humerus</socket_parent_frame><location>0.01 -0.2 "
                                    "0</location>";
    expectRefused(arm26With(point, point, conditional + "</ConditionalPathPoint>\n" + point),
                  "ConditionalPathPoint 'BRA-via' names no socket_coordinate");
    expectRefused(
        arm26With(point, point,
                  conditional +
                      "<socket_coordinate>/jointset/r_elbow/r_elbow_flex</socket_coordinate>"
                      "<range>2 1</range></ConditionalPathPoint>\n" +
                      point),
        "conditional path point 'BRA-via' has range 2 to 1 rad; allowed: a minimum at most its "
        "maximum");
}

} // namespace
} // namespace musclesim::io
