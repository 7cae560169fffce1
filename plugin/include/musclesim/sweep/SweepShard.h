#pragma once
/** @file
One shard of a sweep, run so that nothing is lost: the K-th of N slices of the sweep's runs
(SweepPlan.h), each finished run's summary line appended at once to a completion record, and at
the end the shard's summary and a manifest that says it is complete. A killed, preempted or
timed-out shard is run again with `resume`: it reads the record and runs only the runs missing
from it. A run that failed (a bad value, a numerical failure) is in the record as failed and is
not run again.

Files in the output folder, for shard K of N (`summary.csv` and `sweep.txt` when N is 1):
- `progress_shard_K_of_N.csv`: the record: a first line naming the sweep's hash and the shard,
  the summary header, then one summary line per finished run in the order they finished. A line
  cut short by a kill (no line end) is dropped on resume and its run run again.
- `summary_shard_K_of_N.csv`: the shard's summary in run order (SweepSummary.h).
- `sweep_shard_K_of_N.txt`: the manifest, written last: the sweep's hash, the shard, its runs and
  the summary's name. Its presence means the shard is complete; `sweep-merge` reads it.
- `runs/.../run_<n>.csv` with SaveMode::Full (SweepRunner.h).
*/

#include "musclesim/sweep/SweepPlan.h"
#include "musclesim/sweep/SweepRunner.h"

#include <functional>
#include <string>
#include <vector>

namespace musclesim::sweep {

/// File names of shard K of N inside the output folder.
struct ShardFiles {
    std::string record;   ///< progress_shard_K_of_N.csv
    std::string summary;  ///< summary_shard_K_of_N.csv, or summary.csv for 1/1
    std::string manifest; ///< sweep_shard_K_of_N.txt, or sweep.txt for 1/1
};
ShardFiles shardFiles(const Shard& shard);

struct ShardReport {
    std::size_t runs_in_shard = 0;
    std::size_t done_before = 0; ///< found in the record on resume
    std::size_t ran = 0;
    std::size_t failed = 0; ///< of the whole shard, resumed runs included
    std::string sweep_hash;
    std::string summary_path;
};

/// Runs shard `shard` of `sweep` (expanding only the shard's runs). `log` receives progress
/// lines (at the start, about every 5% of the runs and at the end); it may be empty. Throws
/// std::invalid_argument when a record to resume belongs to another sweep or shard (naming the
/// file), and what runSweep throws; on a throw the record keeps every run finished so far.
ShardReport runSweepShard(const SweepDefinition& sweep, const Shard& shard,
                          const SweepOptions& options, bool resume,
                          const std::function<void(const std::string&)>& log);

} // namespace musclesim::sweep
