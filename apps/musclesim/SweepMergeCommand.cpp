#include "SweepMergeCommand.h"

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

} // namespace musclesim::app
