// What the reader refuses of the elements arm26 brought in, each with the file, the line and what
// is allowed: a CustomJoint that is not a pin (a translation, a coupled rotation, parallel axes),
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

TEST(Arm26Refusals, ACustomJointThatIsNotAPinIsRefusedNamingTheAxis) {
    // The elbow's first translation moves with a constant 0.01 m: not a pin.
    expectRefused(arm26With("<TransformAxis name=\"translation1\">", kConstant,
                            "<Constant name=\"function\">\n\t\t\t\t\t\t\t\t<value>0.01</value>"),
                  "CustomJoint 'r_shoulder': translation1 is Constant 0.01; musclesim reads a "
                  "CustomJoint that is a pin");
    // The coordinate scaled by 2: a coupled rotation.
    expectRefused(arm26With("<CustomJoint name=\"r_elbow\">", "<coefficients> 1 0</coefficients>",
                            "<coefficients> 2 0</coefficients>"),
                  "CustomJoint 'r_elbow': rotation1 is a LinearFunction of 'r_elbow_flex'");
    // Two rotation axes parallel: OpenSim refuses the transform itself.
    expectRefused(arm26With("<TransformAxis name=\"rotation2\">", "<axis>0 1 0</axis>",
                            "<axis>0.99826135999999999 -0 0.058898020000000002</axis>"),
                  "CustomJoint 'r_shoulder': rotation2 and rotation3 are parallel");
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
