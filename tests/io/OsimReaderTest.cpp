// The .osim reader: what it reads equals the model built inline, OpenSim's defaults fill what a
// file leaves out, --set settings, and every refusal names the file, the line and the element.

#include "support/CsvTable.h"
#include "support/TempFolder.h"

#include "musclesim/io/OsimReader.h"
#include "musclesim/model/ArmModels.h"

#include "musclesim/physics/reflexes/ReflexLaw.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

namespace musclesim {
namespace {

std::string studyOsimText() {
    std::ifstream file(test::modelPath("study_arm.osim"));
    std::ostringstream text;
    text << file.rdbuf();
    return text.str();
}

/// The study file with `from` replaced by `to` (which must occur).
std::string studyOsimWith(const std::string& from, const std::string& to) {
    std::string text = studyOsimText();
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

std::string errorOf(const std::string& text,
                    const std::vector<io::PropertySetting>& settings = {}) {
    try {
        io::parseOsimText(text, "arm.osim", settings);
    } catch (const io::OsimError& e) {
        return e.what();
    }
    return "(no error)";
}

int lineOf(const std::string& text, const std::string& needle) {
    const auto at = text.find(needle);
    return 1 +
           static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

TEST(OsimReader, ReadsTheStudyFileAsTheInlineModel) {
    const ModelSpec read = io::readOsimFile(test::modelPath("study_arm.osim"));
    const ModelSpec built = makeArmModel(studyArmParameters());
    ASSERT_EQ(read.bodies.size(), 2u);
    for (std::size_t b = 0; b < 2; ++b) {
        EXPECT_EQ(read.bodies[b].name, built.bodies[b].name);
        EXPECT_EQ(read.bodies[b].mass_kg, built.bodies[b].mass_kg);
        for (int k = 0; k < 3; ++k) {
            // OpenSim wrote 0.32 - 0.14 as 0.17999999999999999: the same double.
            EXPECT_NEAR(read.bodies[b].mass_center_m[k], built.bodies[b].mass_center_m[k], 1e-16);
        }
        EXPECT_EQ(read.bodies[b].inertia_kgm2, built.bodies[b].inertia_kgm2);
    }
    ASSERT_EQ(read.joints.size(), 2u);
    EXPECT_TRUE(read.joints[0].locked);
    EXPECT_EQ(read.joints[1].coordinate_name, "elbow_coord_0");
    EXPECT_EQ(read.joints[1].parent_body, "humerus");
    EXPECT_EQ(read.joints[1].child_frame.translation_m, built.joints[1].child_frame.translation_m);
    EXPECT_EQ(read.joints[1].default_value_rad, built.joints[1].default_value_rad);
    ASSERT_EQ(read.muscles.size(), 1u);
    const auto& m = read.muscles[0];
    EXPECT_EQ(m.parameters.max_isometric_force, 109.0);
    EXPECT_EQ(m.parameters.tendon_slack_length, 0.125);
    EXPECT_EQ(m.parameters.fiber_damping, 0.1);                     // absent: OpenSim's default
    EXPECT_EQ(m.parameters.active_force_length.minimum_value, 0.0); // written resolved
    EXPECT_EQ(m.path[1].body, "radius");
    EXPECT_EQ(m.excitation->describe(), "step 0.3 -> 1 over [0.5, 3] s");
    EXPECT_EQ(read.gravity_mps2, (Vec3d{0, -9.80665, 0}));
}

TEST(OsimReader, AbsentPropertiesTakeOpenSimDefaults) {
    // Remove the whole ForceVelocityCurve and the step's times: all defaults.
    std::string text = studyOsimWith("<transition_start_time>0.5</transition_start_time>", "");
    const auto start = text.find("<ForceVelocityCurve");
    const auto end =
        text.find("</ForceVelocityCurve>") + std::string("</ForceVelocityCurve>").size();
    text.erase(start, end - start);
    const ModelSpec model = io::parseOsimText(text, "arm.osim");
    const auto& fv = model.muscles[0].parameters.force_velocity;
    EXPECT_EQ(fv.isometric_slope, 5.0);
    EXPECT_EQ(fv.concentric_curviness, 0.6);
    EXPECT_EQ(model.muscles[0].excitation->describe(), "step 0.3 -> 1 over [0.99, 3] s");
}

TEST(OsimReader, ReadsOlderActuatorListsAndConstantControls) {
    const std::string text = studyOsimWith("<socket_actuators>/forceset/biceps</socket_actuators>",
                                           "<actuator_list>biceps</actuator_list>");
    std::string with_constant = text;
    const auto start = with_constant.find("<StepFunction>");
    const auto end = with_constant.find("</StepFunction>") + std::string("</StepFunction>").size();
    with_constant.replace(start, end - start, "<Constant><value>0.7</value></Constant>");
    EXPECT_EQ(io::parseOsimText(text, "arm.osim").muscles[0].excitation->describe(),
              "step 0.3 -> 1 over [0.5, 3] s");
    EXPECT_EQ(io::parseOsimText(with_constant, "arm.osim").muscles[0].excitation->calcValue(4.0),
              0.7);
}

TEST(OsimReader, RecordsWhichMusclePropertiesTheFileSets) {
    const ModelSpec model = io::readOsimFile(test::modelPath("study_arm.osim"));
    const auto& explicit_set = model.muscles[0].parameters.explicitly_set;
    EXPECT_NE(
        std::find(explicit_set.begin(), explicit_set.end(), "ActiveForceLengthCurve.minimum_value"),
        explicit_set.end());
    EXPECT_EQ(std::find(explicit_set.begin(), explicit_set.end(), "fiber_damping"),
              explicit_set.end());
}

// ---- --set
// ---------------------------------------------------------------------------------------

ModelSpec withSettings(const std::vector<std::string>& settings) {
    std::vector<io::PropertySetting> parsed;
    for (const auto& s : settings) {
        parsed.push_back(io::parsePropertySetting(s));
    }
    return io::parseOsimText(studyOsimText(), "arm.osim", parsed);
}

TEST(OsimSettings, SetPropertiesByNameAndByPath) {
    const ModelSpec model = withSettings(
        {"biceps.max_isometric_force=250", "biceps.ActiveForceLengthCurve.minimum_value=0.1",
         "biceps.fiber_damping=0.2", "/jointset/elbow/elbow_coord_0.default_value=1.2",
         "radius.mass_center=0 0.08 0.01"});
    EXPECT_EQ(model.muscles[0].parameters.max_isometric_force, 250.0);
    EXPECT_EQ(model.muscles[0].parameters.active_force_length.minimum_value, 0.1);
    EXPECT_EQ(model.muscles[0].parameters.fiber_damping, 0.2); // created: absent from the file
    EXPECT_EQ(model.joints[1].default_value_rad, 1.2);
    EXPECT_EQ(model.bodies[1].mass_center_m, (Vec3d{0, 0.08, 0.01}));
}

TEST(OsimSettings, UnknownNamesAreErrorsNeverIgnored) {
    EXPECT_EQ(errorOf(studyOsimText(), {io::parsePropertySetting("triceps.max_isometric_force=1")}),
              "--set triceps.max_isometric_force=1: the model has no component named 'triceps'");
    EXPECT_EQ(errorOf(studyOsimText(), {io::parsePropertySetting("biceps.max_isometrc_force=1")}),
              "--set biceps.max_isometrc_force=1: unknown property <max_isometrc_force> in "
              "Millard2012EquilibriumMuscle 'biceps'");
    EXPECT_EQ(
        errorOf(studyOsimText(), {io::parsePropertySetting("biceps.max_isometric_force=abc")}),
        "--set biceps.max_isometric_force=abc: <max_isometric_force> of "
        "Millard2012EquilibriumMuscle 'biceps' is 'abc', not a number");
    EXPECT_EQ(errorOf(studyOsimText(), {io::parsePropertySetting("radius.mass_center=0 1")}),
              "--set radius.mass_center=0 1: <mass_center> of Body 'radius' has 2 numbers ('0 "
              "1'); expected 3, space-separated");
    EXPECT_EQ(
        errorOf(studyOsimText(),
                {io::parsePropertySetting("/jointset/knee/knee_coord.default_value=1")}),
        "--set /jointset/knee/knee_coord.default_value=1: no component 'knee' in '/jointset'");
    EXPECT_EQ(errorOf(studyOsimText(), {io::parsePropertySetting("biceps.GeometryPath=1")}),
              "--set biceps.GeometryPath=1: <GeometryPath> is an object, not a value; name one of "
              "its properties");
    // A name shared by two components (each joint has a frame called humerus_offset) needs a path.
    EXPECT_EQ(
        errorOf(studyOsimText(), {io::parsePropertySetting("humerus_offset.translation=0 0 0")}),
        "--set humerus_offset.translation=0 0 0: 'humerus_offset' names several components; "
        "use a path: /jointset/shoulder/humerus_offset /jointset/elbow/humerus_offset");
    // A value out of range is caught by the model's validation, naming the setting's target.
    EXPECT_EQ(
        errorOf(studyOsimText(), {io::parsePropertySetting("biceps.tendon_slack_length=-1")}),
        "arm.osim:" + std::to_string(lineOf(studyOsimText(), "<Millard2012EquilibriumMuscle")) +
            ": muscle 'biceps': biceps: tendon_slack_length = -1 is out of range; allowed: "
            "tendon_slack_length > 0 m");
}

TEST(OsimSettings, MalformedSettingsExplainTheForm) {
    try {
        io::parsePropertySetting("biceps=3");
        FAIL();
    } catch (const io::OsimError& e) {
        EXPECT_STREQ(e.what(), "--set biceps=3: expected COMPONENT.PROPERTY=VALUE, e.g. "
                               "biceps.max_isometric_force=109 or "
                               "/jointset/elbow/elbow_coord_0.default_value=1.2");
    }
    const auto path = io::parsePropertySetting("/jointset/elbow/elbow_coord_0.default_value=1.2");
    EXPECT_EQ(path.component, "/jointset/elbow/elbow_coord_0");
    EXPECT_EQ(path.property_path, std::vector<std::string>{"default_value"});
    EXPECT_EQ(path.value, "1.2");
}

// ---- Refusals
// ------------------------------------------------------------------------------------

TEST(OsimRefusals, MalformedXmlGivesTheLine) {
    // tinyxml2 reports a mismatched closing tag at the line of the element it closes badly.
    const std::string text = studyOsimWith("</BodySet>", "</BodySe>");
    EXPECT_EQ(errorOf(text), "arm.osim:" + std::to_string(lineOf(text, "<BodySet")) +
                                 ": malformed XML (XML_ERROR_MISMATCHED_ELEMENT): XMLElement "
                                 "name=BodySet");
}

TEST(OsimRefusals, UnsupportedElementsAreNamedWithTheirLine) {
    std::string text = studyOsimWith("<PinJoint name=\"elbow\">", "<WeldJoint name=\"elbow\">");
    text.replace(text.find("</PinJoint>", text.find("<WeldJoint")), 11, "</WeldJoint>");
    EXPECT_EQ(
        errorOf(text),
        "arm.osim:" + std::to_string(lineOf(text, "<WeldJoint")) +
            ": unsupported joint WeldJoint 'elbow' (musclesim reads PinJoint and CustomJoint)");

    text = studyOsimWith("<ForceSet name=\"forceset\">\n\t\t\t<objects>",
                         "<ForceSet name=\"forceset\">\n\t\t\t<objects><PathSpring "
                         "name=\"spring\"/>");
    EXPECT_EQ(errorOf(text), "arm.osim:" + std::to_string(lineOf(text, "<PathSpring")) +
                                 ": unsupported force PathSpring 'spring' (musclesim reads "
                                 "Millard2012EquilibriumMuscle, Thelen2003Muscle and "
                                 "CoordinateLimitForce)");
    // A CoordinateLimitForce is read, every property required.
    text = studyOsimWith("<ForceSet name=\"forceset\">\n\t\t\t<objects>",
                         "<ForceSet name=\"forceset\">\n\t\t\t<objects><CoordinateLimitForce "
                         "name=\"limit\"><coordinate>elbow_coord_0</coordinate>"
                         "<upper_limit>105</upper_limit></CoordinateLimitForce>");
    EXPECT_EQ(errorOf(text), "arm.osim:" + std::to_string(lineOf(text, "<CoordinateLimitForce")) +
                                 ": CoordinateLimitForce 'limit' has no <upper_stiffness>; "
                                 "musclesim needs every CoordinateLimitForce property given");

    text = studyOsimWith(
        "<max_isometric_force>109</max_isometric_force>",
        "<max_isometric_force>109</max_isometric_force><spindle_gain>2</spindle_gain>");
    EXPECT_EQ(errorOf(text), "arm.osim:" + std::to_string(lineOf(text, "<spindle_gain>")) +
                                 ": unsupported element <spindle_gain> in "
                                 "Millard2012EquilibriumMuscle 'biceps' (it would change the "
                                 "dynamics, and musclesim does not model it)");

    text = studyOsimWith("</JointSet>", "</JointSet><ConstraintSet name=\"constraintset\"><objects>"
                                        "<WeldConstraint name=\"w\"/></objects></ConstraintSet>");
    EXPECT_EQ(errorOf(text),
              "arm.osim:" + std::to_string(lineOf(text, "<WeldConstraint")) +
                  ": unsupported WeldConstraint 'w' in ConstraintSet 'constraintset' "
                  "(it would change the dynamics, and musclesim does not model it)");
}

TEST(OsimReader, IgnoresReportersButNotOtherComponents) {
    std::string text = studyOsimWith("</ForceSet>", "</ForceSet><components><TableReporter "
                                                    "name=\"reporter\"><report_time_interval>0.01"
                                                    "</report_time_interval></TableReporter>"
                                                    "</components>");
    EXPECT_EQ(io::parseOsimText(text, "arm.osim").muscles.size(), 1u);
    text = studyOsimWith("</ForceSet>", "</ForceSet><components><PointActuator name=\"push\"/>"
                                        "</components>");
    EXPECT_EQ(errorOf(text), "arm.osim:" + std::to_string(lineOf(text, "<PointActuator")) +
                                 ": unsupported PointActuator 'push' in <components> (it would "
                                 "change the dynamics, and musclesim does not model it)");
}

TEST(OsimRefusals, BadValuesNameTheFieldAndLine) {
    std::string text = studyOsimWith("<mass>1.6799999999999999</mass>", "<mass>heavy</mass>");
    EXPECT_EQ(errorOf(text), "arm.osim:" + std::to_string(lineOf(text, "<mass>heavy")) +
                                 ": <mass> of Body 'humerus' is 'heavy', not a number");
    text = studyOsimWith("<locked>true</locked>", "<locked>yes</locked>");
    EXPECT_EQ(errorOf(text),
              "arm.osim:" + std::to_string(lineOf(text, "<locked>yes")) +
                  ": <locked> of Coordinate 'shoulder_coord_0' is 'yes'; allowed: true "
                  "or false");
    text = studyOsimWith("<mass>1.6799999999999999</mass>", "<mass>-1</mass>");
    EXPECT_EQ(errorOf(text), "arm.osim:" + std::to_string(lineOf(text, "<Body name=\"humerus\">")) +
                                 ": body 'humerus': mass = -1 kg; allowed: mass > 0 kg");
    text = studyOsimWith("<socket_parent_frame>/bodyset/radius</socket_parent_frame>",
                         "<socket_parent_frame>/bodyset/ulna</socket_parent_frame>");
    EXPECT_EQ(errorOf(text),
              "arm.osim:" + std::to_string(lineOf(text, "<PathPoint name=\"insertion\">")) +
                  ": PathPoint 'insertion': socket_parent_frame '/bodyset/ulna' is "
                  "not ground or a body of the model");
}

TEST(OsimRefusals, NotAModelAndOldVersions) {
    EXPECT_EQ(
        errorOf("<?xml version=\"1.0\"?>\n<Scene/>"),
        "arm.osim:2: not an OpenSim model: the root element is <Scene>, not <OpenSimDocument>");
    // 2.x and 3.x documents are upgraded (OsimUpgradeTest); older ones are refused.
    EXPECT_EQ(errorOf("<OpenSimDocument Version=\"10500\"><Model/></OpenSimDocument>"),
              "arm.osim:1: written by OpenSim 1.x (Version=\"10500\"); musclesim upgrades "
              "OpenSim 2.x and 3.x documents (Version 20000 and newer): open and save the model "
              "in OpenSim 4");
    try {
        io::readOsimFile("/nonexistent/arm.osim");
        FAIL();
    } catch (const io::OsimError& e) {
        EXPECT_STREQ(e.what(), "/nonexistent/arm.osim: cannot open the model file");
    }
}

TEST(OsimRefusals, ControllerMismatches) {
    std::string text = studyOsimWith("<socket_actuators>/forceset/biceps</socket_actuators>",
                                     "<socket_actuators>/forceset/triceps</socket_actuators>");
    EXPECT_EQ(errorOf(text), "arm.osim:" + std::to_string(lineOf(text, "<PrescribedController")) +
                                 ": the controller names actuator 'triceps', which is not a muscle "
                                 "of the model");
    text = studyOsimWith("<socket_actuators>/forceset/biceps</socket_actuators>",
                         "<socket_actuators>/forceset/biceps /forceset/biceps2</socket_actuators>");
    EXPECT_EQ(errorOf(text),
              "arm.osim:" + std::to_string(lineOf(text, "<socket_actuators>")) +
                  ": PrescribedController 'prescribedcontroller' names 2 actuator(s) "
                  "but has 1 control function(s); it needs one per actuator");
}

// ---- Excitation functions and controls files ---------------------------------------------------

/// The study file with its StepFunction replaced by `function` (one XML element).
std::string studyOsimDrivenBy(const std::string& function) {
    std::string text = studyOsimText();
    const auto begin = text.find("<StepFunction>");
    const auto end = text.find("</StepFunction>") + std::string("</StepFunction>").size();
    return text.replace(begin, end - begin, function);
}

std::shared_ptr<const ExcitationSource> excitationOf(const std::string& text) {
    return io::parseOsimText(text, "arm.osim").muscles.at(0).excitation;
}

TEST(OsimFunctions, EachFunctionTypeDrivesTheMuscle) {
    const auto sine = excitationOf(studyOsimDrivenBy(
        "<Sine><amplitude>0.2</amplitude><omega>3</omega><offset>0.5</offset></Sine>"));
    EXPECT_EQ(sine->calcValue(0.7), 0.2 * std::sin(3 * 0.7 + 0.0) + 0.5); // phase default 0
    const auto linear =
        excitationOf(studyOsimDrivenBy("<PiecewiseLinearFunction><x> 0 1 2</x><y> 0.1 0.9 0.5</y>"
                                       "</PiecewiseLinearFunction>"));
    EXPECT_DOUBLE_EQ(linear->calcValue(1.5), 0.7);
    EXPECT_DOUBLE_EQ(linear->calcValue(3.0), 0.1); // extrapolated with the last slope
    const auto old_name = excitationOf(studyOsimDrivenBy(
        "<NaturalCubicSpline><x> 0 1 2</x><y> 0.1 0.9 0.5</y></NaturalCubicSpline>"));
    EXPECT_DOUBLE_EQ(old_name->calcValue(1.0), 0.9); // read as SimmSpline, as OpenSim renames it
    const auto scaled = excitationOf(studyOsimDrivenBy(
        "<MultiplierFunction><function><Constant><value>0.4</value></Constant></function>"
        "<scale>0.5</scale></MultiplierFunction>"));
    EXPECT_EQ(scaled->calcValue(2.0), 0.2);
    const auto polynomial =
        excitationOf(studyOsimDrivenBy("<PolynomialFunction><coefficients> 0.1 0.2</coefficients>"
                                       "</PolynomialFunction>"));
    EXPECT_DOUBLE_EQ(polynomial->calcValue(2.0), 0.4);
}

TEST(OsimFunctions, BadFunctionDataIsRefusedWithTheLineAndProperty) {
    auto refusal = [](const std::string& function) {
        const std::string text = studyOsimDrivenBy(function);
        const std::string error = errorOf(text);
        const std::string where = "arm.osim:" + std::to_string(lineOf(text, function)) + ": ";
        EXPECT_EQ(error.rfind(where, 0), 0u) << error;
        return error.substr(std::min(error.size(), where.size()));
    };
    EXPECT_EQ(refusal("<PiecewiseLinearFunction><x> 0 2 1</x><y> 0 1 0</y>"
                      "</PiecewiseLinearFunction>"),
              "PiecewiseLinearFunction: x[2] = 1 is out of range; allowed: x strictly "
              "increasing: greater than x[1] = 2");
    EXPECT_EQ(refusal("<SimmSpline><x> 0 1 1</x><y> 0 1 0</y></SimmSpline>"),
              "SimmSpline: x[2] = 1 is out of range; allowed: x strictly increasing: greater "
              "than x[1] = 1");
    EXPECT_EQ(refusal("<PiecewiseConstantFunction><x> 0 1 2</x><y> 0 1</y>"
                      "</PiecewiseConstantFunction>"),
              "PiecewiseConstantFunction: x has 3 values and y has 2; they must have the same "
              "number");
    EXPECT_EQ(refusal("<GCVSpline><half_order>3</half_order><x> 0 1 2 3 4</x>"
                      "<y> 0 1 0 1 0</y></GCVSpline>"),
              "GCVSpline: 5 points; it needs at least 6 (a degree-5 spline needs 2 x 3 points)");
    EXPECT_EQ(refusal("<PiecewiseLinearFunction><x> 0 1</x><y> 0 nan</y>"
                      "</PiecewiseLinearFunction>"),
              "PiecewiseLinearFunction: y[1] = nan is out of range; allowed: a finite value");
    EXPECT_EQ(refusal("<GCVSpline><x> 0 1 2 3</x><y> 0 1 0 1</y></GCVSpline>"),
              "<GCVSpline>: half_order = 0 (OpenSim's default when absent) is out of range; "
              "allowed: 1 (linear), 2 (cubic), 3 (quintic), 4 (heptic)");
    EXPECT_EQ(refusal("<GCVSpline><half_order>1</half_order><x> 0 1</x><y> 0 1</y>"
                      "<weights> 1 2</weights></GCVSpline>"),
              "<GCVSpline> has weight 2; OpenSim fits GCV splines with unit weights whatever "
              "this says, so musclesim takes only 1s here");
    EXPECT_EQ(refusal("<LinearFunction><coefficients> 1 2 3</coefficients></LinearFunction>"),
              "LinearFunction: coefficients has 3 values ('1 2 3'); it takes exactly two, slope "
              "and intercept");
    const std::string unknown = refusal("<ExpressionBasedFunction/>");
    EXPECT_EQ(unknown.rfind("unsupported control function <ExpressionBasedFunction> (musclesim "
                            "reads Constant, GCVSpline, LinearFunction",
                            0),
              0u)
        << unknown;
}

/// The study file with its controller reading `controls` (a controls file name) instead.
std::string studyOsimWithControlsFile(const std::string& controls, const std::string& extra = "") {
    std::string text = studyOsimText();
    const auto begin = text.find("<PrescribedController");
    const auto end =
        text.find("</PrescribedController>") + std::string("</PrescribedController>").size();
    return text.replace(begin, end - begin,
                        "<PrescribedController name=\"pc\"><controls_file>" + controls +
                            "</controls_file>" + extra + "</PrescribedController>");
}

TEST(OsimControls, AControlsFileDrivesTheMuscleAsOpenSimReadsIt) {
    const test::TempFolder folder("musclesim-controls");
    const std::string sto = (folder.getPath() / "c.sto").string();
    std::ofstream(sto) << "c\nendheader\ntime\tbiceps\n0\t0.2\n1\t0.6\n2\t0.4\n3\t0.8\n";
    // interpolation_method 1 (the default): linear inside, the end values held outside.
    const auto linear = excitationOf(studyOsimWithControlsFile(sto));
    EXPECT_DOUBLE_EQ(linear->calcValue(0.5), 0.4);
    EXPECT_DOUBLE_EQ(linear->calcValue(5.0), 0.8);
    EXPECT_DOUBLE_EQ(linear->calcValue(-1.0), 0.2);
    EXPECT_NE(linear->describe().find("column 'biceps' of " + sto), std::string::npos)
        << linear->describe();
    // 0: the left row's value held.
    const auto held = excitationOf(
        studyOsimWithControlsFile(sto, "<interpolation_method>0</interpolation_method>"));
    EXPECT_EQ(held->calcValue(1.5), 0.6);
    // A ControlSetController extrapolates linearly beyond the last row.
    std::string text = studyOsimText();
    const auto begin = text.find("<PrescribedController");
    const auto end =
        text.find("</PrescribedController>") + std::string("</PrescribedController>").size();
    text.replace(begin, end - begin,
                 "<ControlSetController><controls_file>" + sto +
                     "</controls_file></ControlSetController>");
    const auto extrapolated = excitationOf(text);
    EXPECT_DOUBLE_EQ(extrapolated->calcValue(4.0), 1.2);
}

TEST(OsimControls, BadControlsFilesAreRefusedWithTheFileAndLine) {
    const test::TempFolder folder("musclesim-controls");
    auto refusal = [&](const std::string& table, const std::string& extra = "") {
        const std::string sto = (folder.getPath() / "c.sto").string();
        std::ofstream(sto) << table;
        const std::string text = studyOsimWithControlsFile(sto, extra);
        const std::string error = errorOf(text);
        const std::string where =
            "arm.osim:" + std::to_string(lineOf(text, "<controls_file>")) + ": ";
        EXPECT_EQ(error.rfind(where, 0), 0u) << error;
        return error.substr(std::min(error.size(), where.size()));
    };
    const std::string sto = (folder.getPath() / "c.sto").string();
    EXPECT_EQ(refusal("c\nendheader\nseconds\tbiceps\n0\t0.2\n1\t0.3\n"),
              "controls file " + sto + ":3: the first column label is 'seconds', expected 'time'");
    EXPECT_EQ(refusal("c\nendheader\ntime\tbiceps\n0\t0.2\n1\tnan\n"),
              sto + ": column 'biceps' (x = time, y = its values): GCVSpline: y[1] = nan is out "
                    "of range; allowed: a finite value");
    EXPECT_EQ(refusal("c\nendheader\ntime\tbiceps\n0\t0.2\n1\t0.3\n1\t0.4\n"),
              sto + ": column 'biceps' (x = time, y = its values): GCVSpline: x[2] = 1 is out "
                    "of range; allowed: x strictly increasing: greater than x[1] = 1");
    EXPECT_EQ(refusal("c\nendheader\ntime\tbiceps\n0\t0.2\n1\t0.3\n2\t0.2\n",
                      "<interpolation_method>5</interpolation_method>"),
              sto + ": column 'biceps' (x = time, y = its values): GCVSpline: 3 points; it "
                    "needs at least 6 (a degree-5 spline needs 2 x 3 points)");
    EXPECT_EQ(refusal("c\nendheader\ntime\tbiceps\n0\t0.2\n1\t0.3\n",
                      "<interpolation_method>-1</interpolation_method>"),
              sto + ": interpolation_method = -1 is out of range; allowed: 0 (piecewise "
                    "constant), 1 (linear, OpenSim's default), 3 (cubic), 5 (quintic) (2, 4, 6, "
                    "7: splines of half order (method + 1) / 2)");
    // A column for an actuator the model does not have.
    EXPECT_EQ(refusal("c\nendheader\ntime\ttriceps\n0\t0.2\n1\t0.3\n"),
              "the controller names actuator 'triceps' (a column of " + sto +
                  "), which is not a muscle of the model");
    // A file that is not there: both places named.
    const std::string text = studyOsimWithControlsFile("missing.sto");
    EXPECT_NE(errorOf(text).find("controls file 'missing.sto' is neither in the working folder"),
              std::string::npos)
        << errorOf(text);
}

TEST(OsimReader, TheModelsFolderFilesLoad) {
    for (const char* file : {"readme_arm.osim", "study_arm.osim"}) {
        const ModelSpec model = io::readOsimFile(std::string(MUSCLESIM_MODELS_DIR) + "/" + file);
        EXPECT_EQ(model.muscles.size(), 1u) << file;
    }
    const ModelSpec two =
        io::readOsimFile(std::string(MUSCLESIM_MODELS_DIR) + "/flexor_extensor_arm.osim");
    ASSERT_EQ(two.muscles.size(), 2u);
    EXPECT_EQ(two.muscles[1].name, "triceps");
    ASSERT_EQ(two.coordinate_limits.size(), 1u);
    EXPECT_EQ(two.coordinate_limits[0].coordinate, "elbow_coord_0");
}

/// The study file with another force after its biceps.
std::string studyOsimWithSecondForce(const std::string& force) {
    return studyOsimWith("</Millard2012EquilibriumMuscle>",
                         "</Millard2012EquilibriumMuscle>" + force);
}

TEST(OsimRefusals, AMuscleNamedTwiceAndALimitWithLowerAboveUpper) {
    const std::string text = studyOsimText();
    const auto begin = text.find("<Millard2012EquilibriumMuscle");
    const auto end = text.find("</Millard2012EquilibriumMuscle>") +
                     std::string("</Millard2012EquilibriumMuscle>").size();
    const std::string twice = studyOsimWithSecondForce(text.substr(begin, end - begin));
    // Pointed at the second one: the first is a valid muscle until another takes its name.
    const int second_line =
        1 +
        static_cast<int>(std::count(
            twice.begin(), twice.begin() + static_cast<long>(twice.rfind("<Millard2012")), '\n'));
    EXPECT_EQ(errorOf(twice), "arm.osim:" + std::to_string(second_line) +
                                  ": muscle 'biceps': muscle names must be non-empty and unique");
    const std::string limit = studyOsimWithSecondForce(
        "<CoordinateLimitForce name=\"range\"><coordinate>elbow_coord_0</coordinate>"
        "<upper_stiffness>1</upper_stiffness><upper_limit>20</upper_limit>"
        "<lower_stiffness>1</lower_stiffness><lower_limit>130</lower_limit>"
        "<damping>0.01</damping><transition>2</transition></CoordinateLimitForce>");
    const std::string message = errorOf(limit);
    EXPECT_EQ(message.rfind(
                  "arm.osim:" + std::to_string(lineOf(limit, "<CoordinateLimitForce")) + ": ", 0),
              0u)
        << message;
    EXPECT_NE(message.find("lower_limit"), std::string::npos) << message;
    EXPECT_NE(message.find("130"), std::string::npos) << message;
}

// ---- Reflexes
// ------------------------------------------------------------------------------------

/// The study file with a controller `type` named `name` (its inner XML `inner`) after its
/// PrescribedController.
std::string studyOsimWithController(const std::string& type, const std::string& name,
                                    const std::string& inner) {
    return studyOsimWith("</PrescribedController>", "</PrescribedController><" + type + " name=\"" +
                                                        name + "\">" + inner + "</" + type + ">");
}

std::string studyOsimWithToyReflex(const std::string& inner) {
    return studyOsimWithController("ToyReflexController", "reflex", inner);
}

TEST(OsimReflexes, AToyReflexControllerAddsItsLawToEachMuscleItNames) {
    const ModelSpec model = io::parseOsimText(
        studyOsimWithToyReflex(
            "<socket_actuators>/forceset/biceps</socket_actuators><gain>2</gain>"),
        "arm.osim");
    ASSERT_EQ(model.muscles[0].reflexes.size(), 1u);
    EXPECT_EQ(model.muscles[0].reflexes[0].name, "reflex");
    const auto* toy = dynamic_cast<const ToyReflexLaw*>(model.muscles[0].reflexes[0].law.get());
    ASSERT_NE(toy, nullptr);
    EXPECT_EQ(toy->getGain(), 2.0);
    // The step stays the prescribed control: the reflex adds to it.
    EXPECT_EQ(model.muscles[0].excitation->calcValue(0.0), 0.3);
    // OpenSim's default gain is 1; older files name actuators in <actuator_list>.
    const ModelSpec by_default = io::parseOsimText(
        studyOsimWithToyReflex("<actuator_list>biceps</actuator_list>"), "arm.osim");
    EXPECT_EQ(dynamic_cast<const ToyReflexLaw&>(*by_default.muscles[0].reflexes[0].law).getGain(),
              1.0);
    // A disabled one adds nothing.
    const ModelSpec disabled = io::parseOsimText(
        studyOsimWithToyReflex("<enabled>false</enabled><socket_actuators>/forceset/biceps"
                               "</socket_actuators>"),
        "arm.osim");
    EXPECT_TRUE(disabled.muscles[0].reflexes.empty());
    // So does a disabled PrescribedController, functions and all: the muscle's control is 0.
    const ModelSpec no_step = io::parseOsimText(
        studyOsimWith(
            "<PrescribedController name=\"prescribedcontroller\">",
            "<PrescribedController name=\"prescribedcontroller\"><enabled>false</enabled>"),
        "arm.osim");
    EXPECT_EQ(no_step.muscles[0].excitation->calcValue(5.0), 0.0);
}

TEST(OsimReflexes, BadToyReflexControllersAreRefusedWithTheLine) {
    std::string text = studyOsimWithToyReflex(
        "<socket_actuators>/forceset/biceps</socket_actuators><gain>-2</gain>");
    EXPECT_EQ(errorOf(text),
              "arm.osim:" + std::to_string(lineOf(text, "<ToyReflexController")) +
                  ": ToyReflexController 'reflex': ToyReflexController: gain = -2 is "
                  "out of range; allowed: a finite gain >= 0");
    text = studyOsimWithToyReflex("<socket_actuators>/forceset/triceps</socket_actuators>");
    EXPECT_EQ(errorOf(text),
              "arm.osim:" + std::to_string(lineOf(text, "<ToyReflexController")) +
                  ": ToyReflexController 'reflex' names actuator 'triceps', which is "
                  "not a muscle of the model");
    text = studyOsimWithToyReflex("<gain>1</gain>");
    EXPECT_EQ(errorOf(text), "arm.osim:" + std::to_string(lineOf(text, "<ToyReflexController")) +
                                 ": ToyReflexController 'reflex' names no actuator: it controls "
                                 "nothing");
    // A reflex needs activation dynamics to act through.
    text = studyOsimWith("<max_control>1</max_control>",
                         "<max_control>1</max_control><ignore_activation_dynamics>true"
                         "</ignore_activation_dynamics>");
    text = text.replace(
        text.find("</PrescribedController>"), 23,
        "</PrescribedController><ToyReflexController name=\"reflex\"><socket_actuators>"
        "/forceset/biceps</socket_actuators></ToyReflexController>");
    EXPECT_NE(errorOf(text).find("reflex 'reflex' needs activation dynamics"), std::string::npos)
        << errorOf(text);
}

std::string studyOsimWithMusclesimReflex(const std::string& inner) {
    return studyOsimWithController("MusclesimReflex", "spastic", inner);
}

TEST(OsimReflexes, AMusclesimReflexTakesAnyLawWithTheCommandLinesKeys) {
    const ModelSpec model = io::parseOsimText(
        studyOsimWithMusclesimReflex(
            "<socket_actuators>/forceset/biceps</socket_actuators><law>tsrt</law>"
            "<parameters>threshold_deg=85,stretch=decreasing,mu_s=0.25</parameters>"
            "<delay>0.03</delay><lag>0.01</lag>"),
        "arm.osim");
    ASSERT_EQ(model.muscles[0].reflexes.size(), 1u);
    const ReflexSpec& reflex = model.muscles[0].reflexes[0];
    EXPECT_EQ(reflex.name, "spastic");
    EXPECT_EQ(reflex.delay_s, 0.03);
    EXPECT_EQ(reflex.lag_s, 0.01);
    const auto& law = dynamic_cast<const StretchThresholdLaw&>(*reflex.law);
    EXPECT_EQ(law.getParameters().threshold_rad, 85.0 * M_PI / 180.0);
    EXPECT_EQ(law.getParameters().velocity_sensitivity_s, 0.25);
    EXPECT_EQ(law.getCoordinate(), "elbow_coord_0"); // the model's one unlocked coordinate
    const ModelSpec spindle = io::parseOsimText(
        studyOsimWithMusclesimReflex("<actuator_list>biceps</actuator_list><law>spindle</law>"
                                     "<parameters>velocity_gain=2,force_gain=4</parameters>"),
        "arm.osim");
    EXPECT_EQ(dynamic_cast<const SpindleTendonOrganLaw&>(*spindle.muscles[0].reflexes[0].law)
                  .getParameters()
                  .force_gain,
              4.0);
}

TEST(OsimReflexes, BadMusclesimReflexesAreRefusedWithTheLine) {
    const std::string actuator = "<socket_actuators>/forceset/biceps</socket_actuators>";
    const std::vector<std::pair<std::string, std::string>> bad = {
        {actuator, "MusclesimReflex 'spastic' has no <law> (allowed: toy, tsrt, muscle, falisse, "
                   "spindle)"},
        {actuator + "<law>reflexy</law>",
         "unknown reflex law 'reflexy' (allowed: toy, tsrt, muscle, falisse, spindle)"},
        {actuator + "<law>tsrt</law><parameters>stretch=decreasing</parameters>",
         "MusclesimReflex 'spastic': 'threshold_deg' is required"},
        {actuator + "<law>toy</law><parameters>gain=1,delay_ms=30</parameters>",
         "unknown key 'delay_ms' (allowed: gain)"},
        {actuator + "<law>toy</law><delay>-0.01</delay>", "delay = -0.01; allowed: a delay >= 0 s"},
        {actuator + "<law>toy</law><lag>-1</lag>", "lag = -1; allowed: a time constant >= 0 s"},
        {"<law>toy</law>", "MusclesimReflex 'spastic' names no actuator: it controls nothing"},
        {"<socket_actuators>/forceset/triceps</socket_actuators><law>toy</law>",
         "names actuator 'triceps', which is not a muscle of the model"},
    };
    for (const auto& [inner, message] : bad) {
        const std::string text = studyOsimWithMusclesimReflex(inner);
        const std::string error = errorOf(text);
        EXPECT_EQ(error.rfind("arm.osim:", 0), 0u) << error;
        EXPECT_NE(error.find(message), std::string::npos) << inner << "\n" << error;
    }
}

} // namespace
} // namespace musclesim
