#include "SweepCommand.h"

#include "musclesim/sweep/SweepSummary.h"

#include <cstdio>
#include <filesystem>

namespace musclesim::app {

int runSweepCommand(const SweepCommandOptions& options) {
    const std::vector<sweep::SweepRun> all = sweep::planSweep(options.runs_file, options.grids);
    const sweep::Shard shard = sweep::parseShard(options.shard);
    const std::vector<sweep::SweepRun> runs = sweep::selectShard(all, shard);
    const std::vector<std::string> muscles = sweep::readSweepMuscleNames(options.sweep.model_path);

    sweep::SweepOptions sweep_options = options.sweep;
    sweep_options.progress = [](std::size_t done, std::size_t total,
                                const sweep::SweepOutcome& outcome) {
        std::fprintf(stderr, "[%zu/%zu] run %zu %s\n", done, total, outcome.run_number,
                     outcome.completed ? "done" : "FAILED");
    };
    const std::vector<sweep::SweepOutcome> outcomes = sweep::runSweep(runs, sweep_options);

    const std::string summary_name = shard.count == 1
                                         ? "summary.csv"
                                         : "summary_shard_" + std::to_string(shard.index) + "_of_" +
                                               std::to_string(shard.count) + ".csv";
    const std::string summary_path =
        (std::filesystem::path(options.sweep.output_directory) / summary_name).string();
    sweep::writeSweepSummary(summary_path, runs, outcomes, muscles, options.sweep);
    int failures = 0;
    for (const sweep::SweepOutcome& outcome : outcomes) {
        failures += outcome.completed ? 0 : 1;
    }
    std::printf("musclesim sweep: %zu run(s) of %zu (shard %s), %d failed; summary in %s\n",
                runs.size(), all.size(), options.shard.c_str(), failures, summary_path.c_str());
    return failures == 0 ? 0 : 3;
}

} // namespace musclesim::app
