#include "SweepMergeCommand.h"

#include "CommandLineOptions.h"
#include <memory>

#include "musclesim/sweep/SweepMerge.h"

#include <cstdio>

namespace musclesim::app {

int runSweepMergeCommand(const SweepMergeOptions& options) {
    const sweep::MergeReport report =
        sweep::mergeSweepShards(options.folders, options.output_directory);
    std::printf("musclesim sweep-merge: %zu shard(s) of sweep %s, %zu runs, %zu failed; summary "
                "in %s\n",
                report.shards, report.sweep_hash.c_str(), report.runs, report.failed,
                report.summary_path.c_str());
    return 0;
}

namespace {

CommandAction addSweepMergeOptions(CLI::App& command) {
    auto options = std::make_shared<SweepMergeOptions>();
    command.add_option("DIR", options->folders, "Folders holding the shards' outputs")->required();
    command
        .add_option("--out-dir", options->output_directory,
                    "Folder for the merged summary.csv and its manifest sweep.txt (may be one "
                    "of DIR)")
        ->required();
    return [options] { return runSweepMergeCommand(*options); };
}

} // namespace

const Command kSweepMergeCommand{
    "sweep-merge",
    "Combine the shards of one sweep (the --out-dir folders of its --shard K/N runs) into the "
    "summary.csv one process would write, checking that every run is there exactly once and all "
    "shards are of one sweep",
    addSweepMergeOptions};

} // namespace musclesim::app
