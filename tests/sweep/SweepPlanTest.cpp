// The plan of a sweep, as the library gives it to any driver (the app, a script, a cluster
// runner): grids of evenly spaced values, a definition expanding runs as a cross product
// without listing them, shards that split the runs into contiguous slices covering each once,
// and the identity that keeps a record from being resumed by another sweep.

#include "support/TempFolder.h"

#include "musclesim/sweep/SweepIdentity.h"
#include "musclesim/sweep/SweepPlan.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <sys/stat.h>
#include <utility>
#include <vector>

namespace musclesim {
namespace {

using ::testing::HasSubstr;

TEST(SweepGrid, HasCountEvenlySpacedValuesFromStartToStop) {
    const sweep::SweepGrid grid = sweep::parseSweepGrid("biceps.max_isometric_force=80:200:4");
    EXPECT_EQ(grid.name, "biceps.max_isometric_force");
    EXPECT_EQ(grid.values, (std::vector<std::string>{"80", "120", "160", "200"}));
    EXPECT_EQ(sweep::parseSweepGrid("biceps.fiber_damping=0.1:0.1:1").values,
              (std::vector<std::string>{"0.1"}));
}

TEST(SweepGrid, RefusesWhatIsNotNameStartStopCount) {
    struct Case {
        const char* text;
        const char* message_part;
    };
    for (const Case& c : {
             Case{"biceps.max_isometric_force=80:200", "expected NAME=START:STOP:COUNT"},
             Case{"max_isometric_force=80:200:4", "expected NAME=START:STOP:COUNT"},
             Case{"biceps.max_isometric_force=80:200:0", "COUNT 0 is not allowed"},
             Case{"biceps.max_isometric_force=80:200:2.5", "COUNT 2.5 is not allowed"},
             Case{"biceps.max_isometric_force=80:200:1", "1 only when START equals STOP"},
             Case{"biceps.max_isometric_force=a:200:4", "(START)"},
         }) {
        try {
            sweep::parseSweepGrid(c.text);
            ADD_FAILURE() << c.text << " was accepted";
        } catch (const std::invalid_argument& e) {
            EXPECT_THAT(e.what(), HasSubstr(c.message_part)) << c.text;
            EXPECT_THAT(e.what(), HasSubstr(c.text)) << "the message names what was given";
        }
    }
}

TEST(SweepRunsFile, APipeIsRefusedInsteadOfWaitedOn) {
    // Opening a pipe to read blocks until a writer comes: the sweep waited without end.
    const test::TempFolder folder("runs");
    const std::string pipe = folder.file("runs.csv");
    ASSERT_EQ(mkfifo(pipe.c_str(), 0600), 0);
    try {
        sweep::readSweepRunsFile(pipe);
        FAIL() << "the pipe was read";
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()), pipe + ": not a regular file (a device or a pipe), so "
                                                "not the runs file (--runs)");
    }
}

TEST(SweepDefinition, ADefinitionExpandsRunsAsTheCrossProductLastGridFastest) {
    std::vector<sweep::SweepRun> rows(2);
    rows[0].settings = {{"biceps.tendon_slack_length", "0.12"}};
    rows[1].settings = {{"biceps.tendon_slack_length", "0.13"}};
    const sweep::SweepDefinition definition(rows,
                                            {{"biceps.max_isometric_force", {"100", "150", "200"}},
                                             {"biceps.fiber_damping", {"0.1", "0.2"}}});
    ASSERT_EQ(definition.size(), 12u);
    // Run 9 = row 1, then 9 mod 6 = 3 = force index 1, damping index 1.
    const sweep::SweepRun run = definition.run(9);
    EXPECT_EQ(run.number, 9u);
    EXPECT_EQ(run.settings, (std::vector<std::pair<std::string, std::string>>{
                                {"biceps.tendon_slack_length", "0.13"},
                                {"biceps.max_isometric_force", "150"},
                                {"biceps.fiber_damping", "0.2"}}));
    // A shard expands only its slice: shard 2/3 is runs 4 to 7.
    const auto shard = sweep::selectShard(definition, {2, 3});
    ASSERT_EQ(shard.size(), 4u);
    EXPECT_EQ(shard.front().number, 4u);
    EXPECT_EQ(shard.back().settings, definition.run(7).settings);
}

TEST(SweepShard, TheSlicesAreContiguousCoverEveryRunOnceAndDifferByAtMostOne) {
    for (std::size_t total : {0u, 1u, 7u, 12u, 100u, 1001u}) {
        for (long count : {1L, 2L, 3L, 5L, 13L}) {
            std::size_t covered = 0;
            std::size_t smallest = total, largest = 0;
            for (long index = 1; index <= count; ++index) {
                const auto [first, end] = sweep::shardRange(total, {index, count});
                ASSERT_EQ(first, covered) << total << " runs, shard " << index << "/" << count;
                ASSERT_LE(first, end);
                smallest = std::min(smallest, end - first);
                largest = std::max(largest, end - first);
                covered = end;
            }
            EXPECT_EQ(covered, total) << total << " runs in " << count << " shards";
            EXPECT_LE(largest - std::min(smallest, largest), 1u) << total << " in " << count;
        }
    }
}

TEST(SweepShard, RefusesWhatIsNotKOfN) {
    for (const char* text : {"0/3", "4/3", "1/0", "3", "a/b", "1/2/3", "-1/2"}) {
        EXPECT_THROW(sweep::parseShard(text), std::invalid_argument) << text;
    }
    const sweep::Shard shard = sweep::parseShard("2/7");
    EXPECT_EQ(shard.index, 2);
    EXPECT_EQ(shard.count, 7);
}

TEST(SweepIdentity, TheHashCoversTheToleranceTheIntegratorRunsWith) {
    // A record written under another meaning of the accuracy setting (before the calibration,
    // or with calibrate_accuracy off) must not be resumed as this sweep's.
    const sweep::SweepDefinition sweep(
        {sweep::SweepRun{}}, {sweep::parseSweepGrid("biceps.max_isometric_force=50:200:4")});
    sweep::SweepOptions calibrated;
    calibrated.simulation.integrator = IntegratorKind::BogackiShampineRosenbrock;
    calibrated.simulation.accuracy = 1e-5;
    sweep::SweepOptions raw = calibrated;
    raw.simulation.calibrate_accuracy = false;
    sweep::SweepOptions merson = calibrated;
    merson.simulation.integrator = IntegratorKind::RungeKuttaMerson;
    sweep::SweepOptions raw_merson = merson;
    raw_merson.simulation.calibrate_accuracy = false; // Merson's tolerance is the setting anyway
    const std::string model = "<OpenSimDocument/>";
    EXPECT_NE(sweep::computeSweepHash(model, sweep, calibrated),
              sweep::computeSweepHash(model, sweep, raw));
    EXPECT_EQ(sweep::computeSweepHash(model, sweep, merson),
              sweep::computeSweepHash(model, sweep, raw_merson));
    EXPECT_EQ(sweep::computeSweepHash(model, sweep, calibrated),
              sweep::computeSweepHash(model, sweep, calibrated));
}

} // namespace
} // namespace musclesim
