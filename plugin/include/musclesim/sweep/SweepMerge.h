#pragma once
/** @file
Merging the shards of a sweep (SweepShard.h) into the summary a single process writes for the
same sweep, byte for byte. Every folder given is searched for complete shards (their manifests);
the merge refuses, naming the file, anything that would make the result wrong or incomplete:
shards of different sweeps, a shard still in progress (a record without a manifest), a run
missing or present twice, a summary cut short or with a line that is not its shard's.
*/

#include <string>
#include <vector>

namespace musclesim::sweep {

struct MergeReport {
    std::string sweep_hash;
    std::size_t shards = 0;
    std::size_t runs = 0;
    std::size_t failed = 0;
    std::string summary_path; ///< <out>/summary.csv
};

/// Merges the shards found in `folders` into `output_directory`/summary.csv (and sweep.txt, the
/// merged manifest), atomically. Throws std::invalid_argument naming the file at the first
/// problem; nothing is written then.
MergeReport mergeSweepShards(const std::vector<std::string>& folders,
                             const std::string& output_directory);

} // namespace musclesim::sweep
