// OpenSim 2.x-3.x documents upgraded in memory as OpenSim 4.5.2 upgrades them (io/OsimUpgrade.h):
// OpenSim's own arm26 in its 3.x form (Version 20303) and OpenSim 4.5.2's 4.x print of it, both
// with their wrap objects cut out, give the same model and run bit for bit alike; each rule
// (offset frames at six significant digits, the muscles' control range, isDisabled, ignored
// elements said once) on a small document; what is not upgraded is refused with its line.

#include "support/CsvTable.h"
#include "support/TempFolder.h"

#include "musclesim/io/ModelListing.h"
#include "musclesim/io/OsimReader.h"
#include "musclesim/io/OsimWriter.h"
#include "musclesim/model/BuiltModel.h"
#include "musclesim/simulation/Simulation.h"
#include "musclesim/support/Log.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace musclesim::io {
namespace {

const std::string kArm26_3x = test::dataPath("arm26/arm26_3x_nowrap.osim");
const std::string kArm26_4x = test::dataPath("arm26/arm26_nowrap.osim");

TEST(OsimUpgrade, Arm26sThreeXFileIsTheModelOfOpenSimsFourXPrint) {
    EXPECT_EQ(listModelProperties(readOsimFile(kArm26_3x)),
              listModelProperties(readOsimFile(kArm26_4x)));
}

TEST(OsimUpgrade, Arm26sThreeXFileAndOpenSimsFourXPrintRunBitForBitAlike) {
    SimulationOptions options;
    options.t_end_s = 1.0;
    const auto set = {parsePropertySetting("BIClong.default_activation=0.4"),
                      parsePropertySetting("TRIlat.default_activation=0.2")};
    const SimulationResult a = simulate(BuiltModel(readOsimFile(kArm26_3x, set)), options);
    const SimulationResult b = simulate(BuiltModel(readOsimFile(kArm26_4x, set)), options);
    ASSERT_TRUE(a.completed && b.completed);
    ASSERT_EQ(a.trajectory.getColumnNames(), b.trajectory.getColumnNames());
    for (const std::string& column : a.trajectory.getColumnNames()) {
        EXPECT_EQ(a.trajectory.getColumn(column), b.trajectory.getColumn(column)) << column;
    }
    // The arm moved: the comparison is of a motion, not of a rest.
    const auto elbow = a.trajectory.getColumn("r_elbow_angle");
    EXPECT_GT(std::abs(elbow.back() - elbow.front()), 0.1);
}

TEST(OsimUpgrade, TheWrittenUpgradeIsAFourXDocumentOfTheSameModel) {
    const test::TempFolder folder("upgrade_written");
    const std::string out = folder.file("arm26_upgraded.osim");
    writeOsimFile(kArm26_3x, {}, out);
    std::ifstream file(out);
    std::stringstream text;
    text << file.rdbuf();
    EXPECT_NE(text.str().find("<OpenSimDocument Version=\"40600\">"), std::string::npos);
    EXPECT_NE(text.str().find("<JointSet name=\"jointset\">"), std::string::npos);
    EXPECT_EQ(text.str().find("<parent_body>"), std::string::npos);
    EXPECT_EQ(listModelProperties(readOsimFile(out)), listModelProperties(readOsimFile(kArm26_4x)));
}

/// A 3.x document: ground, one body on a pin-like CustomJoint, one Thelen muscle.
std::string threeXDocument(const std::string& version, const std::string& location_in_parent,
                           const std::string& muscle_extra, const std::string& point_type) {
    return R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version=")" +
           version + R"(">
  <Model name="arm">
    <gravity> 0 -9.80665 0</gravity>
    <BodySet>
      <objects>
        <Body name="ground">
          <mass>0</mass>
          <Joint />
        </Body>
        <Body name="forearm">
          <mass>1.5</mass>
          <mass_center> 0 -0.18 0</mass_center>
          <inertia_xx>0.02</inertia_xx>
          <inertia_yy>0.002</inertia_yy>
          <inertia_zz>0.02</inertia_zz>
          <inertia_xy>0</inertia_xy>
          <inertia_xz>0</inertia_xz>
          <inertia_yz>0</inertia_yz>
          <Joint>
            <CustomJoint name="elbow">
              <SpatialTransform>
                <TransformAxis name="rotation3">
                  <coordinates>elbow_flex</coordinates>
                  <axis>0 0 1</axis>
                  <function><LinearFunction><coefficients> 1 0</coefficients></LinearFunction></function>
                </TransformAxis>
              </SpatialTransform>
              <parent_body>ground</parent_body>
              <location_in_parent>)" +
           location_in_parent + R"(</location_in_parent>
              <orientation_in_parent> 0 0 0</orientation_in_parent>
              <location> 0 0 0</location>
              <orientation> 0 0 0</orientation>
              <CoordinateSet>
                <objects>
                  <Coordinate name="elbow_flex">
                    <motion_type>rotational</motion_type>
                    <default_value>1</default_value>
                    <initial_value>1</initial_value>
                  </Coordinate>
                </objects>
              </CoordinateSet>
              <reverse>false</reverse>
            </CustomJoint>
          </Joint>
        </Body>
      </objects>
    </BodySet>
    <ForceSet>
      <objects>
        <Thelen2003Muscle name="biceps">
          <isDisabled>false</isDisabled>
          <min_control>0</min_control>
          <max_control>1</max_control>)" +
           muscle_extra + R"(
          <GeometryPath>
            <PathPointSet>
              <objects>
                <)" +
           point_type + R"( name="origin"><location> 0 0.3 0</location><body>ground</body></)" +
           point_type +
           R"(>
                <PathPoint name="insertion"><location> 0 -0.05 0</location><body>forearm</body></PathPoint>
              </objects>
            </PathPointSet>
          </GeometryPath>
          <max_isometric_force>600</max_isometric_force>
          <optimal_fiber_length>0.12</optimal_fiber_length>
          <tendon_slack_length>0.25</tendon_slack_length>
        </Thelen2003Muscle>
      </objects>
    </ForceSet>
  </Model>
</OpenSimDocument>
)";
}

TEST(OsimUpgrade, EachRuleAsOpenSimAppliesIt) {
    std::vector<std::string> log;
    const LogSink previous =
        setLogSink([&](LogLevel, const std::string& message) { log.push_back(message); });
    const ModelSpec model =
        parseOsimText(threeXDocument("30000", " 0.123456789 -0.29 0",
                                     "<Vmax>10</Vmax><Vmax0>5</Vmax0>", "PathPoint"),
                      "arm.osim");
    setLogSink(previous);
    // The joint's frame as OpenSim's upgrade writes it: six significant digits.
    ASSERT_EQ(model.joints.size(), 1u);
    EXPECT_EQ(model.joints[0].parent_body, "ground");
    EXPECT_EQ(model.joints[0].parent_frame.translation_m[0], 0.123457);
    EXPECT_EQ(model.joints[0].child_body, "forearm");
    EXPECT_EQ(model.joints[0].default_value_rad, 1.0);
    EXPECT_EQ(model.bodies.at(0).inertia_kgm2[1], 0.002);
    // min_control 0 removed: Thelen's own 0.01 applies (0 would be refused).
    EXPECT_EQ(model.muscles.at(0).thelen.min_control, 0.01);
    EXPECT_EQ(model.muscles.at(0).path.at(0).body, "ground");
    // What OpenSim ignores is ignored, and said once each.
    int said = 0;
    for (const std::string& line : log) {
        said += line.find("Thelen2003Muscle <Vmax>") != std::string::npos;
        said += line.find("Coordinate <initial_value>") != std::string::npos;
    }
    EXPECT_EQ(said, 2);
}

TEST(OsimUpgrade, AControlRangeThatIsNotTheDefaultIsKept) {
    const std::string text = threeXDocument("30000", " 0 0 0", "", "PathPoint");
    std::string changed = text;
    changed.replace(changed.find("<min_control>0</min_control>"),
                    std::string("<min_control>0</min_control>").size(),
                    "<min_control>0.02</min_control>");
    EXPECT_EQ(parseOsimText(changed, "arm.osim").muscles.at(0).thelen.min_control, 0.02);
}

TEST(OsimUpgrade, AMuscleViaPointIsReadAsTheConditionalPathPointItBecame) {
    std::string text = threeXDocument("30000", " 0 0 0", "", "PathPoint");
    const std::string insertion = "<PathPoint name=\"insertion\">";
    text.insert(text.find(insertion),
                "<MuscleViaPoint name=\"via\"><location> 0.05 0.1 0</location><body>ground</body>"
                "<coordinate>elbow_flex</coordinate><range> 0.5 1.5</range></MuscleViaPoint>\n");
    const ModelSpec model = parseOsimText(text, "arm.osim");
    const PathPointSpec& via = model.muscles.at(0).path.at(1);
    EXPECT_EQ(via.name, "via");
    EXPECT_EQ(via.body, "ground");
    EXPECT_EQ(via.condition_coordinate, "elbow_flex");
    EXPECT_EQ(via.range_min_rad, 0.5);
    EXPECT_EQ(via.range_max_rad, 1.5);
}

std::string errorOf(const std::string& text) {
    try {
        parseOsimText(text, "arm.osim");
    } catch (const OsimError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(OsimUpgrade, WhatIsNotUpgradedIsRefusedWithItsLine) {
    EXPECT_EQ(errorOf(threeXDocument("10500", " 0 0 0", "", "PathPoint")),
              "arm.osim:2: written by OpenSim 1.x (Version=\"10500\"); musclesim upgrades "
              "OpenSim 2.x and 3.x documents (Version 20000 and newer): open and save the model "
              "in OpenSim 4");
    const std::string moving = errorOf(threeXDocument("30000", " 0 0 0", "", "MovingMusclePoint"));
    EXPECT_NE(moving.find("arm.osim:"), std::string::npos) << moving;
    EXPECT_NE(moving.find("a MovingPathPoint is not upgraded"), std::string::npos) << moving;
}

} // namespace
} // namespace musclesim::io
