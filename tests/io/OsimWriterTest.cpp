// Writing models (io/OsimWriter.h): a file OpenSim wrote comes back byte for byte; read → write →
// read gives the same model, every property (io/ModelListing.h lists them all) and the same
// excitations, for every model in models/ and data/; a setting is written where OpenSim writes
// that property, in OpenSim's number form; the written model simulates exactly as the original
// read with the same settings; and what must not be written is refused.

#include "musclesim/io/OsimWriter.h"
#include "musclesim/io/ModelListing.h"
#include "musclesim/model/BuiltModel.h"
#include "musclesim/simulation/Simulation.h"

#include "support/ModelFiles.h"
#include "support/TempFolder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace musclesim::io {
namespace {

namespace fs = std::filesystem;

std::string fileText(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    std::ostringstream text;
    text << file.rdbuf();
    return text.str();
}

/// Two models' excitations: the same values and derivatives at 2,401 times over [−1, 23] s (past
/// every function's ends, where the extrapolation rules differ) and the same jumps.
void expectSameExcitations(const ModelSpec& a, const ModelSpec& b, const std::string& what) {
    ASSERT_EQ(a.muscles.size(), b.muscles.size()) << what;
    for (std::size_t m = 0; m < a.muscles.size(); ++m) {
        const ExcitationSource* ea = a.muscles[m].excitation.get();
        const ExcitationSource* eb = b.muscles[m].excitation.get();
        ASSERT_EQ(ea == nullptr, eb == nullptr) << what;
        if (!ea) {
            continue;
        }
        EXPECT_EQ(ea->getDiscontinuityTimes(), eb->getDiscontinuityTimes()) << what;
        for (int k = 0; k <= 2400; ++k) {
            const double t = -1.0 + 0.01 * k;
            EXPECT_EQ(ea->calcValue(t), eb->calcValue(t)) << what << " at t = " << t;
        }
    }
}

/// The listing without its excitation lines: those name a controls file by the path it was found
/// at, which differs between a model and its copy elsewhere; expectSameExcitations compares the
/// excitations themselves.
std::string propertiesBesidesExcitations(const ModelSpec& model) {
    std::istringstream lines(listModelProperties(model));
    std::string line, kept;
    while (std::getline(lines, line)) {
        if (line.find(".excitation = ") == std::string::npos) {
            kept += line + "\n";
        }
    }
    return kept;
}

TEST(OsimWriter, AFileOpenSimWroteComesBackByteForByte) {
    std::vector<std::string> files =
        test::modelFilesBelow(std::string(MUSCLESIM_DATA_DIR) + "/osim");
    const auto models = test::modelFilesBelow(MUSCLESIM_MODELS_DIR);
    files.insert(files.end(), models.begin(), models.end());
    ASSERT_GE(files.size(), 6u); // data/osim's two OpenSim outputs and models/' four
    const test::TempFolder folder("writer_bytes");
    for (const std::string& path : files) {
        const std::string out = folder.file("written.osim");
        writeOsimFile(path, {}, out);
        EXPECT_EQ(fileText(out), fileText(path)) << path;
    }
}

TEST(OsimWriter, EmptyNameListsAreWrittenAsOpenSimWritesThem) {
    // OpenSim writes a TransformAxis's empty coordinate list as `<coordinates></coordinates>`
    // and an empty object as `<tag />`; arm26's CustomJoints have ten such lists. (The file is
    // OpenSim's print with its wrap objects cut out, so only these lines are compared.)
    const std::string path = std::string(MUSCLESIM_DATA_DIR) + "/arm26/arm26_nowrap.osim";
    const test::TempFolder folder("writer_name_lists");
    const std::string out = folder.file("written.osim");
    writeOsimFile(path, {}, out);
    const auto linesWith = [](const std::string& text, const std::string& tag) {
        std::istringstream lines(text);
        std::vector<std::string> found;
        for (std::string line; std::getline(lines, line);) {
            if (line.find(tag) != std::string::npos) {
                found.push_back(line);
            }
        }
        return found;
    };
    const auto original = linesWith(fileText(path), "<coordinates");
    ASSERT_EQ(
        std::count(original.begin(), original.end(), "\t\t\t\t\t\t\t<coordinates></coordinates>"),
        10);
    EXPECT_EQ(linesWith(fileText(out), "<coordinates"), original);
    EXPECT_EQ(linesWith(fileText(out), "<prescribed_function"),
              linesWith(fileText(path), "<prescribed_function"));
}

TEST(OsimWriter, ReadWriteReadGivesTheSameModelForEveryModelFile) {
    const test::TempFolder folder("writer_round_trip");
    // A sub-folder, so a relative controls_file must be renamed to stay the same file.
    fs::create_directory(folder.getPath() / "elsewhere");
    for (const std::string& path : test::everyModelFile()) {
        const std::string out = folder.file("elsewhere/" + fs::path(path).filename().string());
        const WrittenModel written = writeOsimFile(path, {}, out);
        const ModelSpec original = readOsimFile(path);
        const ModelSpec reread = readOsimFile(out);
        EXPECT_EQ(propertiesBesidesExcitations(reread), propertiesBesidesExcitations(original))
            << path;
        EXPECT_EQ(propertiesBesidesExcitations(written.model),
                  propertiesBesidesExcitations(original))
            << path;
        expectSameExcitations(reread, original, path);
    }
}

const std::string kStudyArm = std::string(MUSCLESIM_MODELS_DIR) + "/study_arm.osim";

std::vector<PropertySetting> settingsFrom(const std::vector<std::string>& texts) {
    std::vector<PropertySetting> settings;
    for (const std::string& text : texts) {
        settings.push_back(parsePropertySetting(text));
    }
    return settings;
}

/// The tags of `object`'s element children, in order, from the written text.
std::vector<std::string> childTags(const std::string& xml, const std::string& opening_tag) {
    const auto tag_at = xml.find(opening_tag);
    EXPECT_NE(tag_at, std::string::npos) << opening_tag;
    const auto start = xml.rfind('\n', tag_at) + 1; // the start of its line, with the tabs
    const std::string type = opening_tag.substr(1, opening_tag.find(' ') - 1);
    const auto end = xml.find("</" + type + ">", tag_at);
    std::vector<std::string> tags;
    std::istringstream lines(xml.substr(start, end - start));
    std::string line;
    std::getline(lines, line); // the object's own opening tag
    const auto depth = line.find('<') + 1;
    while (std::getline(lines, line)) {
        if (line.size() > depth && line.find('<') == depth && line[depth + 1] != '!' &&
            line[depth + 1] != '/') {
            tags.push_back(
                line.substr(depth + 1, line.find_first_of(" >/", depth + 1) - depth - 1));
        }
    }
    return tags;
}

TEST(OsimWriter, SettingsAreWrittenWhereAndAsOpenSimWritesThem) {
    const auto settings =
        settingsFrom({"biceps.fiber_damping=0.2", "biceps.max_isometric_force=150",
                      "biceps.FiberForceLengthCurve.strain_at_one_norm_force=0.6",
                      "radius.mass_center=0 0.08 0"});
    const test::TempFolder folder("writer_settings");
    const WrittenModel written = writeOsimFile(kStudyArm, settings, folder.file("changed.osim"));
    // Max isometric force changed in place; fiber damping created after the pennation angle,
    // where OpenSim writes it (before the curves); numbers in OpenSim's 17 digits.
    EXPECT_EQ(childTags(written.text, "<Millard2012EquilibriumMuscle name=\"biceps\">"),
              (std::vector<std::string>{
                  "min_control", "max_control", "GeometryPath", "max_isometric_force",
                  "optimal_fiber_length", "tendon_slack_length", "pennation_angle_at_optimal",
                  "fiber_damping", "ActiveForceLengthCurve", "ForceVelocityCurve",
                  "FiberForceLengthCurve", "TendonForceLengthCurve"}));
    EXPECT_NE(written.text.find("<fiber_damping>0.20000000000000001</fiber_damping>"),
              std::string::npos);
    EXPECT_NE(written.text.find("<max_isometric_force>150</max_isometric_force>"),
              std::string::npos);
    EXPECT_NE(written.text.find("<mass_center>0 0.080000000000000002 0</mass_center>"),
              std::string::npos);
    // The curve that had only defaults no longer says so.
    const auto curve = written.text.find("<FiberForceLengthCurve");
    const auto curve_end = written.text.find("</FiberForceLengthCurve>");
    const std::string curve_text = written.text.substr(curve, curve_end - curve);
    EXPECT_EQ(curve_text.find("have their default values"), std::string::npos) << curve_text;
    EXPECT_NE(curve_text.find("<strain_at_one_norm_force>0.59999999999999998<"), std::string::npos);
    // Reading the written file is reading the original with the settings.
    EXPECT_EQ(listModelProperties(readOsimFile(folder.file("changed.osim"))),
              listModelProperties(readOsimFile(kStudyArm, settings)));
}

TEST(OsimWriter, TheWrittenModelSimulatesExactlyAsTheOriginalWithItsSettings) {
    const auto settings =
        settingsFrom({"biceps.fiber_damping=0.2", "/jointset/elbow/elbow_coord_0.default_value=1.2",
                      "biceps.ActiveForceLengthCurve.shallow_ascending_slope=0.7"});
    const test::TempFolder folder("writer_simulates");
    writeOsimFile(kStudyArm, settings, folder.file("changed.osim"));
    SimulationOptions options;
    options.t_end_s = 3.0;
    options.integrator = IntegratorKind::BogackiShampineRosenbrock;
    options.accuracy = 1e-7;
    const SimulationResult original =
        simulate(BuiltModel(readOsimFile(kStudyArm, settings)), options);
    const SimulationResult written =
        simulate(BuiltModel(readOsimFile(folder.file("changed.osim"))), options);
    ASSERT_TRUE(original.completed && written.completed);
    ASSERT_EQ(written.trajectory.getNumRows(), original.trajectory.getNumRows());
    ASSERT_EQ(written.trajectory.getColumnNames(), original.trajectory.getColumnNames());
    for (std::size_t r = 0; r < original.trajectory.getNumRows(); ++r) {
        for (std::size_t c = 0; c < original.trajectory.getNumColumns(); ++c) {
            ASSERT_EQ(written.trajectory.get(r, c), original.trajectory.get(r, c))
                << original.trajectory.getColumnNames()[c] << " row " << r;
        }
    }
    // The settings did change the run (the comparison is not between two default runs).
    const SimulationResult plain = simulate(BuiltModel(readOsimFile(kStudyArm)), options);
    EXPECT_NE(plain.trajectory.get(0, plain.trajectory.findColumn("elbow_angle")),
              written.trajectory.get(0, written.trajectory.findColumn("elbow_angle")));
}

TEST(OsimWriter, RefusesToOverwriteTheModelAndWritesNothingForABadSetting) {
    const test::TempFolder folder("writer_refusals");
    const std::string copy = folder.file("arm.osim");
    fs::copy_file(kStudyArm, copy);
    const std::string before = fileText(copy);
    try {
        writeOsimFile(copy, settingsFrom({"biceps.fiber_damping=0.2"}), copy);
        FAIL() << "wrote over its own input";
    } catch (const OsimError& e) {
        EXPECT_NE(std::string(e.what()).find("that is the model file itself"), std::string::npos)
            << e.what();
    }
    // The same file by another name.
    const std::string other_name = (folder.getPath() / "." / "arm.osim").string();
    EXPECT_THROW(writeOsimFile(copy, {}, other_name), OsimError);
    EXPECT_EQ(fileText(copy), before);

    const std::string out = folder.file("new.osim");
    try {
        writeOsimFile(copy, settingsFrom({"biceps.max_isometric_force=-5"}), out);
        FAIL() << "wrote a model with a negative force";
    } catch (const OsimError& e) {
        EXPECT_NE(std::string(e.what()).find("max_isometric_force = -5 is out of range"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_THROW(writeOsimFile(copy, settingsFrom({"biceps.no_such_property=1"}), out), OsimError);
    EXPECT_FALSE(fs::exists(out));
}

} // namespace
} // namespace musclesim::io
