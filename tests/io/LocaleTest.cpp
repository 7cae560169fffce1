// An embedder that calls setlocale with a decimal-comma locale must not change what musclesim
// reads or writes: numbers go through NumberText (to_chars/from_chars), never printf/strtod.
// The locale is generated for the test (localedef into a temporary folder, found via LOCPATH),
// so it runs without the machine having any locale installed.

#include "support/TempFolder.h"

#include "musclesim/base/NumberText.h"
#include "musclesim/io/OsimReader.h"
#include "musclesim/io/Sto.h"
#include "musclesim/model/BuiltModel.h"
#include "musclesim/simulation/Simulation.h"

#include <gtest/gtest.h>

#include <clocale>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace musclesim {
namespace {

class DecimalCommaLocale : public ::testing::Test {
protected:
    void SetUp() override {
        const std::string locale_dir = m_folder.getPath().string();
        const std::string command =
            "localedef -i de_DE -f UTF-8 " + locale_dir + "/de_DE.UTF-8 > /dev/null 2>&1";
        if (std::system(command.c_str()) != 0) {
            GTEST_SKIP() << "localedef could not build de_DE.UTF-8 (no locale sources here)";
        }
        setenv("LOCPATH", locale_dir.c_str(), 1);
        if (!std::setlocale(LC_ALL, "de_DE.UTF-8")) {
            GTEST_SKIP() << "setlocale(de_DE.UTF-8) failed";
        }
        char text[32];
        std::snprintf(text, sizeof text, "%g", 0.5);
        ASSERT_EQ(std::string(text), "0,5"); // the locale is in force: printf would write this
    }
    void TearDown() override {
        std::setlocale(LC_ALL, "C");
        unsetenv("LOCPATH");
    }
    test::TempFolder m_folder{"musclesim-locale"};
};

TEST_F(DecimalCommaLocale, NumbersAreWrittenAndReadWithAPoint) {
    EXPECT_EQ(formatNumber(0.5), "0.5");
    EXPECT_EQ(formatNumber(1234.5678, 6), "1234.57");
    EXPECT_EQ(parseNumber("0.34"), 0.34);
    EXPECT_FALSE(parseNumber("0,34").has_value());
}

TEST_F(DecimalCommaLocale, ModelsAndTablesAreTheSameAsInTheCLocale) {
    // strtod would read "0.34" as 0 here (it stops at the point).
    const ModelSpec spec = io::readOsimFile(std::string(MUSCLESIM_MODELS_DIR) + "/study_arm.osim");
    EXPECT_EQ(spec.muscles.at(0).parameters.optimal_fiber_length, 0.34);
    EXPECT_EQ(spec.muscles.at(0).parameters.tendon_slack_length, 0.125);
    // A .sto written under the locale reads back exactly, with points.
    const BuiltModel model(spec);
    SimulationOptions options;
    options.t_end_s = 0.05;
    const SimulationResult result = simulate(model, options);
    ASSERT_TRUE(result.completed) << result.failure_message;
    const std::string file = (m_folder.getPath() / "run.sto").string();
    io::writeSto(result.trajectory, file, "run");
    const io::StoTable table = io::readSto(file);
    ASSERT_EQ(table.rows.size(), result.trajectory.getNumRows());
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
        for (std::size_t c = 0; c < table.rows[r].size(); ++c) {
            ASSERT_EQ(table.rows[r][c], result.trajectory.get(r, c)) << r << ", " << c;
        }
    }
    EXPECT_EQ(table.getColumn("time").back(), 0.05);
}

} // namespace
} // namespace musclesim
