// The .sto reader on OpenSim's own files, and musclesim's .sto writer read back.

#include "support/CsvTable.h"
#include "support/TempFolder.h"

#include "musclesim/base/NumberText.h"
#include "musclesim/io/CsvWriter.h"
#include "musclesim/io/Sto.h"
#include "musclesim/model/ArmModels.h"
#include "musclesim/simulation/Simulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

namespace musclesim {
namespace {

std::string tempPath(const std::string& name) {
    static const test::TempFolder folder("sto_test"); // removed when the test program ends
    return folder.file(name);
}

TEST(StoReader, ReadsOpenSimStatesTable) {
    const io::StoTable states = io::readSto(test::dataPath("sto/paper_sim1_states.sto"));
    EXPECT_EQ(states.name, "states");
    EXPECT_EQ(states.getMetadata("inDegrees"), "no");
    EXPECT_EQ(states.getMetadata("OpenSimVersion"), "4.5.2--");
    ASSERT_EQ(states.labels.size(), 7u);
    EXPECT_EQ(states.labels[3], "/jointset/elbow/elbow_coord_0/value");
    EXPECT_EQ(states.labels[6], "/forceset/biceps/fiber_length");
    EXPECT_EQ(states.rows.size(), 1277u); // nRows in its header: a row per integrator step
    EXPECT_EQ(std::to_string(states.rows.size()), states.getMetadata("nRows"));
    EXPECT_EQ(states.rows[0][3], 1.570796326794897);
    EXPECT_EQ(states.rows[0][6], 0.2128720913656761);
}

TEST(StoReader, ReadsOpenSimOutputsTableWithoutAName) {
    const io::StoTable outputs = io::readSto(test::dataPath("sto/paper_sim1_outputs.sto"));
    EXPECT_EQ(outputs.name, "");
    EXPECT_EQ(outputs.labels[0], "time");
    const auto force = outputs.getColumn("/forceset/biceps|fiber_force");
    EXPECT_EQ(force.front(), 2.960600071985155);
    EXPECT_EQ(outputs.getColumn("time").back(), 10.0);
}

TEST(StoReader, OpenSimOutputsAgreeWithMusclesimAtTheSameAccuracy) {
    // OpenSim's run at accuracy 1e-5 against musclesim's at 1e-5 on the same model: both within
    // their integration error of the accurate reference (issue figures: 1.1e-7 rad, 7.7e-3 N).
    const io::StoTable opensim = io::readSto(test::dataPath("sto/paper_sim1_outputs.sto"));
    const BuiltModel model(makeArmModel(studyArmParameters()));
    SimulationOptions options;
    options.accuracy = 1e-5;
    const SimulationResult ours = simulate(model, options);
    ASSERT_EQ(ours.trajectory.getNumRows(), opensim.rows.size());
    const auto our_angle = ours.trajectory.getColumn("elbow_angle");
    const auto their_angle = opensim.getColumn("/jointset/elbow/elbow_coord_0|value");
    const auto our_force = ours.trajectory.getColumn("fiber_force");
    const auto their_force = opensim.getColumn("/forceset/biceps|fiber_force");
    double worst_angle = 0, worst_force = 0;
    for (std::size_t i = 0; i < our_angle.size(); ++i) {
        worst_angle = std::max(worst_angle, std::abs(our_angle[i] - their_angle[i]));
        worst_force = std::max(worst_force, std::abs(our_force[i] - their_force[i]));
    }
    std::cout << "[ measured ] accuracy 1e-5, musclesim vs OpenSim: angle " << worst_angle
              << " rad, fiber force " << worst_force << " N\n";
    // The two integrations take different steps; each is within ~1e-7 rad and ~1e-2 N of the
    // truth, so they differ by at most about twice that.
    EXPECT_LT(worst_angle, 5e-7);
    EXPECT_LT(worst_force, 3e-2);
}

TEST(StoWriter, WritesWhatItReadsBack) {
    const BuiltModel model(makeArmModel(studyArmParameters()));
    SimulationOptions options;
    options.t_end_s = 0.5;
    const SimulationResult result = simulate(model, options);
    const std::string path = tempPath("roundtrip.sto");
    io::writeSto(result.trajectory, path, "study_sim1");
    const io::StoTable table = io::readSto(path);
    std::remove(path.c_str());
    EXPECT_EQ(table.name, "study_sim1");
    EXPECT_EQ(table.getMetadata("DataType"), "double");
    EXPECT_EQ(table.getMetadata("version"), "3");
    EXPECT_EQ(table.getMetadata("nRows"), "51");
    EXPECT_EQ(table.labels, result.trajectory.getOpenSimLabels());
    EXPECT_EQ(table.labels[3], "/jointset/elbow/elbow_coord_0/value");
    EXPECT_EQ(table.labels[18], "/forceset/biceps|fiber_force");
    ASSERT_EQ(table.rows.size(), result.trajectory.getNumRows());
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
        for (std::size_t c = 0; c < table.labels.size(); ++c) {
            ASSERT_EQ(table.rows[r][c], result.trajectory.get(r, c)); // shortest exact digits
        }
    }
}

TEST(StoWriter, CsvCarriesTheShortNamesAndExactValues) {
    const BuiltModel model(makeArmModel(studyArmParameters()));
    SimulationOptions options;
    options.t_end_s = 0.2;
    const SimulationResult result = simulate(model, options);
    const std::string path = tempPath("roundtrip.csv");
    io::writeCsv(result.trajectory, path);
    const auto table = test::CsvTable::read(path);
    std::remove(path.c_str());
    EXPECT_EQ(table.getColumnNames(), result.trajectory.getColumnNames());
    EXPECT_EQ(table.getColumn("fiber_force"), result.trajectory.getColumn("fiber_force"));
}

TEST(StoWriter, EveryNumberIsItsShortestExactTextWhateverItsSizeOrTheLineLength) {
    // Each value as formatNumber(v) spells it (the fewest digits that read back exactly), on
    // lines longer than the writer's first buffer (1,024 characters): 120 columns of ~20
    // characters each.
    const std::vector<double> extremes = {0.0,
                                          -0.0,
                                          5e-324, // the smallest subnormal
                                          -1.2345678901234568e-300,
                                          1.7976931348623157e308,
                                          0.1,
                                          -2.0 / 3.0,
                                          std::numeric_limits<double>::infinity(),
                                          -std::numeric_limits<double>::infinity(),
                                          std::numeric_limits<double>::quiet_NaN()};
    constexpr std::size_t kColumns = 120;
    std::vector<std::string> names;
    for (std::size_t c = 0; c < kColumns; ++c) {
        names.push_back("c" + std::to_string(c));
    }
    Trajectory trajectory(names);
    std::vector<std::string> expected_lines;
    for (std::size_t r = 0; r < 3; ++r) {
        std::vector<double> row(kColumns);
        std::string csv_line;
        for (std::size_t c = 0; c < kColumns; ++c) {
            row[c] = c < extremes.size()
                         ? extremes[c]
                         : std::pow(-1.7, static_cast<double>(c)) / (static_cast<double>(r) + 3.0);
            csv_line += (c ? "," : "") + formatNumber(row[c]);
        }
        trajectory.appendRow(row);
        expected_lines.push_back(csv_line);
    }
    ASSERT_GT(expected_lines[0].size(), 2000u); // the buffer must have grown
    const std::string csv_path = tempPath("extremes.csv"), sto_path = tempPath("extremes.sto");
    io::writeCsv(trajectory, csv_path);
    io::writeSto(trajectory, sto_path, "extremes");
    const auto readLines = [](const std::string& path) {
        std::ifstream file(path);
        std::vector<std::string> lines;
        for (std::string line; std::getline(file, line);) {
            lines.push_back(line);
        }
        return lines;
    };
    const std::vector<std::string> csv = readLines(csv_path), sto = readLines(sto_path);
    ASSERT_EQ(csv.size(), 1 + expected_lines.size()); // the header, then the rows
    ASSERT_GE(sto.size(), expected_lines.size());
    for (std::size_t r = 0; r < expected_lines.size(); ++r) {
        EXPECT_EQ(csv[1 + r], expected_lines[r]) << "row " << r;
        std::string tabbed = expected_lines[r];
        std::replace(tabbed.begin(), tabbed.end(), ',', '\t');
        EXPECT_EQ(sto[sto.size() - expected_lines.size() + r], tabbed) << "row " << r;
    }
    EXPECT_EQ(csv[1].substr(0, 60), // spot check: the shortest exact forms
              "0,-0,5e-324,-1.2345678901234568e-300,1.7976931348623157e+308");
}

TEST(StoReader, MalformedFilesNameTheLine) {
    const std::string path = tempPath("bad.sto");
    {
        std::ofstream out(path);
        out << "version=3\nendheader\ntime\tx\n0\t1\n0.1\tnope\n";
    }
    try {
        io::readSto(path);
        FAIL();
    } catch (const io::StoError& e) {
        EXPECT_EQ(std::string(e.what()), path + ":5: 'nope' is not a number");
    }
    {
        std::ofstream out(path);
        out << "version=3\ntime\tx\n";
    }
    EXPECT_THROW(io::readSto(path), io::StoError);
    std::remove(path.c_str());
}

} // namespace
} // namespace musclesim
