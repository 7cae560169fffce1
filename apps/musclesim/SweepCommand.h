#pragma once
// `musclesim sweep MODEL.osim`: many runs of one model with different parameters, on several
// threads, optionally one slice of a larger sweep (for Slurm job arrays or GNU parallel).
//
// The runs are the rows of --runs FILE.csv (header: --set names such as
// biceps.max_isometric_force, and optionally `excitation` and `t_end`), crossed with every
// --grid NAME=START:STOP:COUNT (COUNT evenly spaced values from START to STOP). Runs are numbered
// 0..R-1 in that order; --shard K/N keeps the K-th of N contiguous slices. Each run writes
// run_<number>.csv; the summary (extremes of the elbow angle and fiber force, or the failure)
// goes to summary.csv (summary_shard_K_of_N.csv for a shard). Results do not depend on the thread
// count or the sharding: every run is computed alone, from its own model.

#include "RunCommand.h"

#include <string>
#include <vector>

namespace musclesim::app {

struct SweepOptions {
    std::string model_path;
    SimulationOptions simulation;          // defaults for every run
    std::optional<std::string> excitation; // default excitation for every run
    std::optional<std::string> runs_file;
    std::vector<std::string> grids; // NAME=START:STOP:COUNT
    int threads = 1;
    std::string shard = "1/1"; // K/N
    std::string output_directory = "sweep";
};

/// One run of a sweep: its number, its settings and overrides.
struct SweepRun {
    std::size_t number;
    std::vector<std::pair<std::string, std::string>> settings; // --set name -> value
    std::optional<std::string> excitation;
    std::optional<double> t_end_s;
};

/// The runs of a sweep before sharding. Throws std::invalid_argument naming the file, line or
/// option at the first problem.
std::vector<SweepRun> planSweep(const std::optional<std::string>& runs_file,
                                const std::vector<std::string>& grids);

/// The runs of slice "K/N" (contiguous, in order). Throws std::invalid_argument for a bad spec.
std::vector<SweepRun> selectShard(const std::vector<SweepRun>& runs, const std::string& shard);

/// Exit code 0 when every run completed, 3 when some failed (reported in the summary), 1 for bad
/// input.
int runSweep(const SweepOptions& options);

} // namespace musclesim::app
