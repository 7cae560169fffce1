// The runner of a sweep's runs: each run alone from its own model, so the outcomes do not depend
// on the number of threads or on the order runs finish in; a run that fails is an outcome, not
// an end of the sweep; and where each run's table goes.

#include "support/CsvTable.h"
#include "support/TempFolder.h"

#include "musclesim/sweep/SweepRunner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

namespace musclesim {
namespace {

namespace fs = std::filesystem;

/// Six short runs of the study arm over its strength, the third impossible in its combination
/// of settings (each valid alone: min_control above max_control), which only its run finds.
std::vector<sweep::SweepRun> sixRuns() {
    std::vector<sweep::SweepRun> runs;
    for (const char* force : {"60", "90", "120", "150", "180", "210"}) {
        sweep::SweepRun run;
        run.number = runs.size();
        run.settings = {{"biceps.max_isometric_force", force}};
        runs.push_back(run);
    }
    runs[2].settings.push_back({"biceps.min_control", "0.9"});
    runs[2].settings.push_back({"biceps.max_control", "0.5"});
    return runs;
}

sweep::SweepOptions summaryOnly(int threads, const std::string& folder) {
    sweep::SweepOptions options;
    options.model_path = test::modelPath("study_arm.osim");
    options.simulation.t_end_s = 0.4;
    options.threads = threads;
    options.save = sweep::SaveMode::Summary;
    options.output_directory = folder;
    return options;
}

void expectSameExtremes(const ColumnExtremes& a, const ColumnExtremes& b, std::size_t run) {
    EXPECT_EQ(a.minimum, b.minimum) << "run " << run;
    EXPECT_EQ(a.minimum_time_s, b.minimum_time_s) << "run " << run;
    EXPECT_EQ(a.maximum, b.maximum) << "run " << run;
    EXPECT_EQ(a.maximum_time_s, b.maximum_time_s) << "run " << run;
}

TEST(SweepRunner, TheOutcomesAreTheSameOnOneThreadAndOnTwo) {
    const test::TempFolder folder("sweep_runner");
    const auto one = sweep::runSweep(sixRuns(), summaryOnly(1, folder.file("one")));
    const auto two = sweep::runSweep(sixRuns(), summaryOnly(2, folder.file("two")));
    ASSERT_EQ(one.size(), 6u);
    ASSERT_EQ(two.size(), 6u);
    for (std::size_t k = 0; k < one.size(); ++k) {
        EXPECT_EQ(one[k].run_number, k); // in the runs' order, whichever finished first
        EXPECT_EQ(two[k].run_number, k);
        EXPECT_EQ(one[k].completed, two[k].completed) << "run " << k;
        EXPECT_EQ(one[k].final_angle_rad, two[k].final_angle_rad) << "run " << k; // bit for bit
        expectSameExtremes(one[k].angle_rad, two[k].angle_rad, k);
        ASSERT_EQ(one[k].fiber_force_N.size(), two[k].fiber_force_N.size());
        for (std::size_t m = 0; m < one[k].fiber_force_N.size(); ++m) {
            expectSameExtremes(one[k].fiber_force_N[m], two[k].fiber_force_N[m], k);
        }
    }
}

TEST(SweepRunner, AFailingRunIsAnOutcomeAndTheOthersRun) {
    const test::TempFolder folder("sweep_runner");
    const auto outcomes = sweep::runSweep(sixRuns(), summaryOnly(2, folder.file("out")));
    ASSERT_EQ(outcomes.size(), 6u);
    for (std::size_t k = 0; k < outcomes.size(); ++k) {
        EXPECT_EQ(outcomes[k].completed, k != 2) << "run " << k << ": " << outcomes[k].message;
    }
    EXPECT_NE(outcomes[2].message.find("max_control = 0.5 is out of range"), std::string::npos)
        << outcomes[2].message; // the message names what is wrong
    // A stronger biceps lifts the forearm further: the runs differ as their settings do.
    EXPECT_LT(outcomes[0].angle_rad.maximum, outcomes[5].angle_rad.maximum);
}

TEST(SweepRunner, StartsNoMoreThreadsThanRunsOrHardwareThreads) {
    const int hardware = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    EXPECT_EQ(sweep::sweepThreads(100000, 3), std::min(3, hardware));
    EXPECT_EQ(sweep::sweepThreads(100000, 1'000'000), hardware);
    EXPECT_EQ(sweep::sweepThreads(1, 1'000'000), 1);
    EXPECT_EQ(sweep::sweepThreads(4, 0), 1); // a sweep of no runs still has its caller's thread
    // A request the system could never start (it aborted the process before) runs.
    const test::TempFolder folder("sweep_runner");
    const auto outcomes = sweep::runSweep(sixRuns(), summaryOnly(100000, folder.file("out")));
    EXPECT_EQ(outcomes.size(), 6u);
}

TEST(SweepRunner, ASettingOrOptionARunWouldRefuseStopsTheSweepBeforeItsFirstRun) {
    const test::TempFolder folder("sweep_runner");
    std::vector<sweep::SweepRun> runs = sixRuns();
    runs[4].settings[0].second = "-5"; // a strength the model refuses
    try {
        sweep::runSweep(runs, summaryOnly(1, folder.file("a")));
        ADD_FAILURE() << "a negative strength was run";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("sweep: run 4's biceps.max_isometric_force=-5: "),
                  std::string::npos)
            << e.what();
    }
    runs = sixRuns();
    runs[1].settings[0].first = "biceps.max_isometric_forse";
    EXPECT_THROW(sweep::runSweep(runs, summaryOnly(1, folder.file("b"))), std::invalid_argument);
    runs = sixRuns();
    runs[3].t_end_s = -1.0;
    EXPECT_THROW(sweep::runSweep(runs, summaryOnly(1, folder.file("c"))), std::invalid_argument);
    EXPECT_FALSE(fs::exists(folder.file("a"))); // refused before anything is written
}

TEST(SweepRunner, SummaryOnlyWritesNoTables) {
    const test::TempFolder folder("sweep_runner");
    sweep::runSweep(sixRuns(), summaryOnly(1, folder.file("out")));
    EXPECT_FALSE(fs::exists(folder.file("out/runs")));
}

TEST(SweepRunner, RunTablesGoAThousandToAFolder) {
    EXPECT_EQ(fs::path(sweep::runTablePath("out", 999)), fs::path("out/runs/00000/run_999.csv"));
    EXPECT_EQ(fs::path(sweep::runTablePath("out", 12345)),
              fs::path("out/runs/00012/run_12345.csv"));
}

} // namespace
} // namespace musclesim
