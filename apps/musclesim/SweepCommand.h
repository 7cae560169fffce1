#pragma once
// `musclesim sweep MODEL.osim`: many runs of one model with different parameters, on several
// threads, optionally one slice of a larger sweep (for Slurm job arrays or GNU parallel),
// resumable. Argument handling and printing only: the engine is musclesim::sweep
// (plugin/include/musclesim/ sweep/), which plans the runs, runs a shard of them with its
// completion record and writes the summary (SweepShard.h says which files).

#include "Command.h"
#include "musclesim/sweep/SweepRunner.h"

#include <optional>
#include <string>
#include <vector>

namespace musclesim::app {

struct SweepCommandOptions {
    sweep::SweepOptions sweep; // model, simulation defaults, excitation, threads, folder, save
    std::optional<std::string> runs_file;
    std::vector<std::string> grids; // NAME=START:STOP:COUNT
    std::string shard = "1/1";      // K/N
    bool resume = false;
    std::string save = "full";
    std::string columns; // comma-separated, empty: all
};

/// Exit code 0 when every run completed, 3 when some failed (reported in the summary), 1 for bad
/// input.
int runSweepCommand(const SweepCommandOptions& options);

/// The command as main's dispatcher lists it (Command.h).
extern const Command kSweepCommand;

} // namespace musclesim::app
