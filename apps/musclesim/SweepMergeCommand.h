#pragma once
// `musclesim sweep-merge DIR... --out-dir MERGED`: the shards of one sweep combined into the
// summary a single process writes (musclesim::sweep::mergeSweepShards does the work).

#include "Command.h"
#include <string>
#include <vector>

namespace musclesim::app {

struct SweepMergeOptions {
    std::vector<std::string> folders;
    std::string output_directory = "sweep";
};

/// Exit code 0 when merged, 1 when the shards cannot be merged (the message names the file).
int runSweepMergeCommand(const SweepMergeOptions& options);

/// The command as main's dispatcher lists it (Command.h).
extern const Command kSweepMergeCommand;

} // namespace musclesim::app
