// A sweep spread over shards as a cluster runs it: shards merged into the summary one process
// writes (byte for byte), a killed shard resumed running only what its record lacks, failed runs
// not run again, and every way a merge can go wrong refused with the file named.

#include "support/AppInvocation.h"
#include "support/CsvTable.h"
#include "support/TempFolder.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/file.h>
#include <unistd.h>

namespace musclesim {
namespace {

namespace fs = std::filesystem;
using test::contains;
using test::fileText;
using test::Invocation;
using test::runApp;

class SweepShards : public ::testing::Test {
protected:
    std::string path(const std::string& name) const { return m_folder.file(name); }
    /// A 12-run sweep of short runs: the strength over 4 values, the activation time constant 3.
    static std::string sweep(const std::string& extra = "") {
        return "sweep " + test::modelPath("study_arm.osim") +
               " --t-end 0.2 --grid biceps.max_isometric_force=80:200:4 "
               "--grid biceps.activation_time_constant=0.01:0.03:3 " +
               extra;
    }
    void runShards(int count, const std::string& folder, const std::string& extra = "") {
        for (int k = 1; k <= count; ++k) {
            const Invocation r = runApp(sweep(extra) + " --shard " + std::to_string(k) + "/" +
                                        std::to_string(count) + " --out-dir " + path(folder));
            ASSERT_EQ(r.exit_code, 0) << r.output;
        }
    }
    void overwrite(const std::string& file, const std::string& text) {
        std::ofstream(path(file), std::ios::binary) << text;
    }
    test::TempFolder m_folder{"shards"};
};

TEST_F(SweepShards, MergedShardsAreTheSingleProcessSummaryByteForByte) {
    ASSERT_EQ(runApp(sweep("--threads 2 --out-dir " + path("one"))).exit_code, 0);
    runShards(3, "three");
    // Shards in two folders, as array tasks writing to their own scratch space.
    ASSERT_EQ(runApp(sweep("--shard 1/2 --out-dir " + path("a"))).exit_code, 0);
    ASSERT_EQ(runApp(sweep("--shard 2/2 --out-dir " + path("b"))).exit_code, 0);
    const std::string single = fileText(path("one/summary.csv"));
    ASSERT_EQ(std::count(single.begin(), single.end(), '\n'), 13); // header and 12 runs

    Invocation r = runApp("sweep-merge " + path("three") + " --out-dir " + path("m3"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "3 shard(s) of sweep")) << r.output;
    EXPECT_EQ(fileText(path("m3/summary.csv")), single);
    r = runApp("sweep-merge " + path("a") + " " + path("b") + " --out-dir " + path("b"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(fileText(path("b/summary.csv")), single);
    // The merged folder's own manifest is a result, not a shard: merging again gives the same.
    r = runApp("sweep-merge " + path("a") + " " + path("b") + " --out-dir " + path("b"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(fileText(path("b/summary.csv")), single);
}

TEST_F(SweepShards, TwoSweepsCannotWriteOneShardOfAFolderAtOnce) {
    // Two sweeps given one --out-dir both ended with success and left a mixed folder. Here this
    // process holds shard 1/1's lock, as a running sweep does.
    fs::create_directories(path("busy"));
    const std::string lock = path("busy/.shard_1_of_1.lock");
    const int fd = open(lock.c_str(), O_RDWR | O_CREAT, 0644);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(flock(fd, LOCK_EX | LOCK_NB), 0);
    const std::string holder = "host cluster-node-7 pid 4242\n";
    ASSERT_EQ(write(fd, holder.data(), holder.size()), static_cast<ssize_t>(holder.size()));
    Invocation r = runApp(sweep("--out-dir " + path("busy")));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_TRUE(contains(r.output, "shard 1/1 in " + path("busy") +
                                       " is being written by another sweep (host cluster-node-7 "
                                       "pid 4242, lock " +
                                       lock +
                                       "); wait for it to end or give "
                                       "another --out-dir"))
        << r.output;
    EXPECT_FALSE(fs::exists(path("busy/summary.csv")));
    // Another shard is another lock: the shards of one sweep share a folder.
    EXPECT_EQ(runApp(sweep("--shard 1/2 --out-dir " + path("busy"))).exit_code, 0);
    close(fd); // the holder ends: the folder is free again
    r = runApp(sweep("--out-dir " + path("busy")));
    EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST_F(SweepShards, MergeRefusesAMissingRunNamingTheShards) {
    runShards(3, "s");
    fs::remove(path("s/sweep_shard_3_of_3.txt"));
    fs::remove(path("s/progress_shard_3_of_3.csv"));
    const Invocation r = runApp("sweep-merge " + path("s") + " --out-dir " + path("m"));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(contains(r.output, "runs 8 to 11 of 12 missing")) << r.output;
    EXPECT_FALSE(fs::exists(path("m/summary.csv")));
}

TEST_F(SweepShards, MergeRefusesARunTwiceNamingBothFiles) {
    runShards(2, "two");
    runShards(3, "three");
    fs::remove(path("three/sweep_shard_1_of_3.txt"));
    fs::remove(path("three/progress_shard_1_of_3.csv"));
    const Invocation r =
        runApp("sweep-merge " + path("two") + " " + path("three") + " --out-dir " + path("m"));
    EXPECT_EQ(r.exit_code, 1);
    // Shard 1/2 holds runs 0-5, shard 2/3 runs 4-7.
    EXPECT_TRUE(contains(r.output, "runs 4 to 5 twice: in " + path("two/summary_shard_1_of_2.csv")))
        << r.output;
    EXPECT_TRUE(contains(r.output, path("three/summary_shard_2_of_3.csv"))) << r.output;
}

TEST_F(SweepShards, MergeRefusesShardsOfTwoSweeps) {
    ASSERT_EQ(runApp(sweep("--shard 1/2 --out-dir " + path("s"))).exit_code, 0);
    // The same grid and shard count, another accuracy: another sweep.
    ASSERT_EQ(runApp(sweep("--accuracy 1e-6 --shard 2/2 --out-dir " + path("s"))).exit_code, 0);
    const Invocation r = runApp("sweep-merge " + path("s") + " --out-dir " + path("m"));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(contains(r.output, "sweep_shard_")) << r.output;
    EXPECT_TRUE(contains(r.output, "outputs of two different sweeps")) << r.output;
}

TEST_F(SweepShards, MergeRefusesATruncatedSummaryNamingFileAndLine) {
    runShards(2, "s");
    const std::string file = path("s/summary_shard_2_of_2.csv");
    const std::string text = fileText(file);
    overwrite("s/summary_shard_2_of_2.csv", text.substr(0, text.size() - 20)); // mid-line
    Invocation r = runApp("sweep-merge " + path("s") + " --out-dir " + path("m"));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(contains(r.output, file + ":7: cut short (no line end)")) << r.output;
    // Cut at a line end: whole runs missing.
    overwrite("s/summary_shard_2_of_2.csv", text.substr(0, text.rfind('\n', text.size() - 2) + 1));
    r = runApp("sweep-merge " + path("s") + " --out-dir " + path("m"));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(contains(r.output, file + ": ends after run 10, its shard 2/2 holds runs 6 to 11"))
        << r.output;
}

TEST_F(SweepShards, MergeRefusesAShardStillInProgress) {
    runShards(2, "s");
    fs::remove(path("s/sweep_shard_2_of_2.txt")); // as while it runs, or after a kill
    const Invocation r = runApp("sweep-merge " + path("s") + " --out-dir " + path("m"));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(
        contains(r.output, path("s/progress_shard_2_of_2.csv") + ": shard 2/2 is not complete"))
        << r.output;
}

TEST_F(SweepShards, ResumeRunsOnlyTheRunsMissingFromTheRecord) {
    ASSERT_EQ(runApp(sweep("--out-dir " + path("whole"))).exit_code, 0);
    ASSERT_EQ(runApp(sweep("--out-dir " + path("s"))).exit_code, 0);
    // As a kill leaves it: the record with 5 runs and the 6th cut mid-line, no summary and no
    // manifest yet.
    const std::string record = fileText(path("s/progress_shard_1_of_1.csv"));
    std::size_t cut = 0;
    for (int line = 0; line < 2 + 5; ++line) {
        cut = record.find('\n', cut) + 1;
    }
    overwrite("s/progress_shard_1_of_1.csv", record.substr(0, cut + 30));
    fs::remove(path("s/summary.csv"));
    fs::remove(path("s/sweep.txt"));
    // A table the kill caught half-written, under its temporary name (io/AtomicFile.h).
    overwrite("s/runs/00000/run_9.csv.partial-4242", "time,exc");
    const Invocation r = runApp(sweep("--resume --out-dir " + path("s")));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "12 in this shard, 5 already recorded, 7 to run")) << r.output;
    EXPECT_FALSE(fs::exists(path("s/runs/00000/run_9.csv.partial-4242")));
    EXPECT_EQ(fileText(path("s/runs/00000/run_9.csv")),
              fileText(path("whole/runs/00000/run_9.csv")));
    EXPECT_EQ(fileText(path("s/summary.csv")), fileText(path("whole/summary.csv")));
    EXPECT_TRUE(fs::exists(path("s/sweep.txt")));
    // Resuming a complete shard runs nothing and changes nothing.
    const Invocation again = runApp(sweep("--resume --out-dir " + path("s")));
    EXPECT_TRUE(contains(again.output, "12 already recorded, 0 to run")) << again.output;
    EXPECT_EQ(fileText(path("s/summary.csv")), fileText(path("whole/summary.csv")));
}

TEST_F(SweepShards, AFailedRunIsRecordedAndNotRunAgain) {
    // Each setting alone is valid (checked before the sweep starts); together the second row's
    // min_control exceeds its max_control, which only its run finds.
    overwrite("runs.csv", "biceps.min_control,biceps.max_control\n0.01,1\n0.9,0.5\n");
    const std::string command = "sweep " + test::modelPath("study_arm.osim") +
                                " --t-end 0.1 --runs " + path("runs.csv") + " --out-dir " +
                                path("s");
    Invocation r = runApp(command);
    EXPECT_EQ(r.exit_code, 3) << r.output;
    r = runApp(command + " --resume");
    EXPECT_EQ(r.exit_code, 3) << r.output; // still failed: reported, not retried
    EXPECT_TRUE(contains(r.output, "2 already recorded, 0 to run")) << r.output;
    EXPECT_TRUE(contains(r.output, "2 run(s) of 2 (shard 1/1), 1 failed")) << r.output;
}

TEST_F(SweepShards, ResumeRefusesTheRecordOfAnotherSweep) {
    ASSERT_EQ(runApp(sweep("--out-dir " + path("s"))).exit_code, 0);
    const Invocation r = runApp(sweep("--accuracy 1e-6 --resume --out-dir " + path("s")));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(contains(r.output, path("s/progress_shard_1_of_1.csv") +
                                       ": the record of another sweep or shard"))
        << r.output;
}

TEST_F(SweepShards, ResumeAndMergeRefuseADamagedLineNamingIt) {
    ASSERT_EQ(runApp(sweep("--out-dir " + path("s"))).exit_code, 0);
    // A whole line that musclesim did not write, where run 3's was.
    const std::string record = fileText(path("s/progress_shard_1_of_1.csv"));
    std::size_t start = 0;
    for (int line = 0; line < 2 + 3; ++line) {
        start = record.find('\n', start) + 1;
    }
    const std::size_t end = record.find('\n', start) + 1;
    overwrite("s/progress_shard_1_of_1.csv",
              record.substr(0, start) + "3,garbage\n" + record.substr(end));
    Invocation r = runApp(sweep("--resume --out-dir " + path("s")));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(contains(r.output, path("s/progress_shard_1_of_1.csv") +
                                       ": summary line '3,garbage': 2 fields"))
        << r.output;
    // The same line in a complete shard's summary stops the merge, naming file and line.
    ASSERT_EQ(runApp(sweep("--out-dir " + path("t"))).exit_code, 0);
    const std::string summary = fileText(path("t/summary.csv"));
    start = summary.find('\n') + 1;
    overwrite("t/summary.csv", summary.substr(0, start) + "0,garbage\n" +
                                   summary.substr(summary.find('\n', start) + 1));
    r = runApp("sweep-merge " + path("t") + " --out-dir " + path("m"));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(contains(r.output, path("t/summary.csv") + ":2: summary line '0,garbage'"))
        << r.output;
}

TEST_F(SweepShards, SaveAndColumnsChooseWhatEachRunKeeps) {
    ASSERT_EQ(runApp(sweep("--save summary --out-dir " + path("summary"))).exit_code, 0);
    EXPECT_FALSE(fs::exists(path("summary/runs")));
    EXPECT_TRUE(fs::exists(path("summary/summary.csv")));
    ASSERT_EQ(
        runApp(sweep("--columns elbow_angle,fiber_force --out-dir " + path("some"))).exit_code, 0);
    const auto kept = test::CsvTable::read(path("some/runs/00000/run_11.csv"));
    EXPECT_EQ(kept.getColumnNames(),
              (std::vector<std::string>{"time", "elbow_angle", "fiber_force"}));
    const auto all = test::CsvTable::read(path("summary/../some/runs/00000/run_11.csv"));
    EXPECT_EQ(kept.getColumn("fiber_force").back(), all.getColumn("fiber_force").back());
    const Invocation bad = runApp(sweep("--columns elbow_angel --out-dir " + path("bad")));
    EXPECT_EQ(bad.exit_code, 1);
    EXPECT_TRUE(contains(bad.output, "--columns: 'elbow_angel' is not an output of")) << bad.output;
    EXPECT_TRUE(contains(bad.output, "elbow_angle")) << bad.output;
    EXPECT_FALSE(fs::exists(path("bad"))); // refused before anything is written
}

TEST_F(SweepShards, BadSaveModesAndMergeFoldersAreRefusedWritingNothing) {
    Invocation r = runApp(sweep("--save everything --out-dir " + path("a")));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(contains(r.output, "--save: everything not in {summary,full}")) << r.output;
    r = runApp(sweep("--save summary --columns elbow_angle --out-dir " + path("b")));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(contains(r.output, "--columns elbow_angle with --save summary")) << r.output;
    r = runApp("sweep-merge " + path("none") + " --out-dir " + path("m"));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(contains(r.output, path("none") + ": not a folder")) << r.output;
    fs::create_directories(path("empty"));
    r = runApp("sweep-merge " + path("empty") + " --out-dir " + path("m"));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(contains(r.output, path("empty") + ": no complete sweep shard")) << r.output;
    for (const char* folder : {"a", "b", "m"}) {
        EXPECT_FALSE(fs::exists(path(folder))) << folder;
    }
}

} // namespace
} // namespace musclesim
