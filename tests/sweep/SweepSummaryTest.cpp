// A sweep's summary line read back as it was written: every value bit for bit, and anything
// musclesim did not write (a line cut short, a field that is not a number, an unknown status)
// refused naming the field; resuming and merging rely on it to refuse a damaged record.

#include "musclesim/sweep/SweepSummary.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace musclesim {
namespace {

using ::testing::HasSubstr;

sweep::SweepOutcome twoMuscleOutcome() {
    sweep::SweepOutcome o;
    o.run_number = 41;
    o.completed = true;
    o.has_angle = true;
    o.angle_rad = {0.1 + 0.2, 0.01, std::nextafter(1.5707963267948966, 2.0), 2.5};
    o.final_angle_rad = 1.0 / 7.0;
    o.fiber_force_N = {{0, 0, 123.456789012345678, 0.07}, {0, 0, 1e-300, 9.99}};
    return o;
}

TEST(SweepSummaryLine, ReadsBackEveryValueBitForBit) {
    sweep::SweepRun run;
    run.number = 41;
    run.settings = {{"biceps.max_isometric_force", "150"}, {"triceps.fiber_damping", "0.2"}};
    run.excitation = "step:0.5,0.6,0.05,1";
    run.t_end_s = 2.25;
    const sweep::SweepOutcome written = twoMuscleOutcome();
    const std::string line =
        sweep::sweepSummaryLine(run, written, {"biceps", "triceps"}, sweep::SweepOptions{});
    const sweep::SweepSummaryRow row = sweep::parseSweepSummaryLine(line, 2);
    EXPECT_EQ(row.run_number, 41u);
    EXPECT_EQ(row.settings, "biceps.max_isometric_force=150 triceps.fiber_damping=0.2");
    EXPECT_EQ(row.excitation, "step:0.5,0.6,0.05,1");
    EXPECT_EQ(row.t_end_s, 2.25);
    const sweep::SweepOutcome& read = row.outcome;
    EXPECT_TRUE(read.completed);
    ASSERT_TRUE(read.has_angle);
    EXPECT_EQ(read.angle_rad.minimum, written.angle_rad.minimum);
    EXPECT_EQ(read.angle_rad.minimum_time_s, written.angle_rad.minimum_time_s);
    EXPECT_EQ(read.angle_rad.maximum, written.angle_rad.maximum);
    EXPECT_EQ(read.angle_rad.maximum_time_s, written.angle_rad.maximum_time_s);
    EXPECT_EQ(read.final_angle_rad, written.final_angle_rad);
    ASSERT_EQ(read.fiber_force_N.size(), 2u);
    for (std::size_t m = 0; m < 2; ++m) {
        EXPECT_EQ(read.fiber_force_N[m].maximum, written.fiber_force_N[m].maximum);
        EXPECT_EQ(read.fiber_force_N[m].maximum_time_s, written.fiber_force_N[m].maximum_time_s);
    }
    EXPECT_EQ(read.message, "");
}

TEST(SweepSummaryLine, ReadsAFailedRunWithoutRows) {
    sweep::SweepRun run;
    run.number = 3;
    sweep::SweepOutcome failed;
    failed.run_number = 3;
    failed.message = "biceps: max_isometric_force = -5 is out of range; \"allowed\": > 0 N";
    sweep::SweepOptions options;
    options.simulation.t_end_s = 0.1;
    const std::string line = sweep::sweepSummaryLine(run, failed, {"biceps"}, options);
    const sweep::SweepSummaryRow row = sweep::parseSweepSummaryLine(line, 1);
    EXPECT_FALSE(row.outcome.completed);
    EXPECT_FALSE(row.outcome.has_angle);
    EXPECT_TRUE(row.outcome.fiber_force_N.empty());
    EXPECT_EQ(row.t_end_s, 0.1);
    // As written: the message's quotes are the line's delimiters, so they became '.
    EXPECT_EQ(row.outcome.message,
              "biceps: max_isometric_force = -5 is out of range; 'allowed': > 0 N");
}

TEST(SweepSummaryLine, RefusesWhatMusclesimDidNotWriteNamingTheField) {
    struct Case {
        const char* line;
        const char* message_part;
    };
    for (const Case& c : {
             Case{"3,garbage", "2 fields where a run of a 1-muscle model has 13"},
             Case{"x,\"\",\"\",0.1,completed,1,0,1,0,1,5,0,\"\"", "field 1 'x' is not a run"},
             Case{"3,\"\",\"\",soon,completed,1,0,1,0,1,5,0,\"\"", "field 4 'soon' is not a"},
             Case{"3,\"\",\"\",0.1,done,1,0,1,0,1,5,0,\"\"", "field 5 'done' is neither"},
             Case{"3,\"\",\"\",0.1,completed,1,0,1x,0,1,5,0,\"\"", "field 8 '1x' is not a number"},
             Case{"3,\"\",\"\",0.1,completed,1,0,,0,1,5,0,\"\"", "the angle columns"},
             Case{"3,\"\",\"\",0.1,completed,1,0,1,0,1,5,,\"\"", "the fiber force columns"},
         }) {
        try {
            sweep::parseSweepSummaryLine(c.line, 1);
            ADD_FAILURE() << c.line << " was accepted";
        } catch (const std::invalid_argument& e) {
            EXPECT_THAT(e.what(), HasSubstr(c.message_part)) << c.line;
        }
    }
}

TEST(SweepSummaryHeader, SaysHowManyMusclesItHasColumnsFor) {
    EXPECT_EQ(sweep::sweepSummaryMuscleCount(sweep::sweepSummaryHeader({"biceps"})), 1u);
    EXPECT_EQ(sweep::sweepSummaryMuscleCount(sweep::sweepSummaryHeader({"a", "b", "c"})), 3u);
    EXPECT_EQ(sweep::sweepSummaryMuscleCount(sweep::sweepSummaryHeader({})), 0u);
}

} // namespace
} // namespace musclesim
