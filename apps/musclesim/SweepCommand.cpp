#include "SweepCommand.h"

#include "CommandLineOptions.h"
#include <memory>

#include "musclesim/sweep/SweepShard.h"

#include <cstdio>
#include <sstream>

namespace musclesim::app {

namespace {

std::vector<std::string> splitColumns(const std::string& text) {
    std::vector<std::string> columns;
    std::stringstream stream(text);
    for (std::string column; std::getline(stream, column, ',');) {
        if (!column.empty()) {
            columns.push_back(column);
        }
    }
    return columns;
}

/// Above this many runs with every table kept, the sweep says how much it will write.
constexpr std::size_t kRunsBeforeAVolumeNote = 1000;

} // namespace

int runSweepCommand(const SweepCommandOptions& options) {
    const sweep::SweepDefinition all = sweep::defineSweep(options.runs_file, options.grids);
    const sweep::Shard shard = sweep::parseShard(options.shard);
    sweep::SweepOptions sweep_options = options.sweep;
    sweep_options.save = sweep::parseSaveMode(options.save);
    sweep_options.columns = splitColumns(options.columns);
    if (!sweep_options.columns.empty() && sweep_options.save == sweep::SaveMode::Summary) {
        throw std::invalid_argument("--columns " + options.columns +
                                    " with --save summary: no run table is written to keep "
                                    "columns of; give --save full or leave --columns out");
    }
    const auto [first, end] = sweep::shardRange(all.size(), shard);
    const std::size_t in_shard = end - first;
    if (sweep_options.save == sweep::SaveMode::Full && sweep_options.columns.empty() &&
        in_shard > kRunsBeforeAVolumeNote) {
        // ~16 bytes a value; the study arm's 26 columns at 1001 rows: ~0.42 MB.
        std::fprintf(stderr,
                     "musclesim sweep: note: %zu runs each write their whole table (about 0.4 MB "
                     "for a 10 s, one-muscle run); --save summary keeps only the summary, "
                     "--columns NAME,... only some outputs\n",
                     in_shard);
    }
    const sweep::ShardReport report = sweep::runSweepShard(
        all, shard, sweep_options, options.resume,
        [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); });
    std::printf("musclesim sweep: %zu run(s) of %zu (shard %s), %zu failed; summary in %s\n",
                report.runs_in_shard, all.size(), options.shard.c_str(), report.failed,
                report.summary_path.c_str());
    return report.failed == 0 ? 0 : 3;
}

namespace {

CommandAction addSweepOptions(CLI::App& command) {
    auto parsed = std::make_shared<OptionsAndIntegrationChoice<SweepCommandOptions>>();
    SweepCommandOptions& options = parsed->options;
    sweep::SweepOptions& sweep = options.sweep;
    command.add_option("MODEL", sweep.model_path, "The .osim model file")->required();
    command.add_option(
        "--runs", options.runs_file,
        "CSV of runs: a header of --set names (e.g. biceps.max_isometric_force), "
        "excitation, t_end; one run per row (quote excitations: \"step:0.5,3,0.3,1\"); an "
        "empty field keeps the model's value, or --excitation's and --t-end's");
    command.add_option("--grid", options.grids,
                       "NAME=START:STOP:COUNT, repeatable: COUNT values of a --set name; the runs "
                       "are the cross product (with --runs, of its rows too)");
    command.add_option("--threads", sweep.threads, "Worker threads, one Simbody system each")
        ->check(wholeNumberFromOne())
        ->capture_default_str();
    command
        .add_option("--shard", options.shard,
                    "K/N: run only the K-th of N contiguous slices (for job arrays)")
        ->capture_default_str();
    command
        .add_option("--out-dir", sweep.output_directory,
                    "Folder for the summary (summary.csv, summary_shard_K_of_N.csv for a shard), "
                    "the completion record, the manifest and runs/<n/1000>/run_<n>.csv; the "
                    "shards of a sweep may share it")
        ->capture_default_str();
    command.add_flag("--resume", options.resume,
                     "Run only the runs of the shard missing from its completion record in "
                     "--out-dir (after a kill, preemption or time-out; runs that failed are not "
                     "run again)");
    command
        .add_option("--save", options.save,
                    "summary (only each run's summary line) or full (also each run's table)")
        ->check(CLI::IsMember({"summary", "full"}))
        ->capture_default_str();
    command.add_option("--columns", options.columns,
                       "NAME,...: the outputs each run's table keeps, time always first (names as "
                       "run's .csv header, e.g. elbow_angle,fiber_force); default all");
    addSimulationOptions(command, sweep.simulation, parsed->choice,
                         "Simulated time [s] (a t_end column overrides)");
    command.add_option(
        "--excitation", sweep.excitation,
        "Every run's excitation unless its row gives one: [MUSCLE=]FORM as run's --excitation");
    return [parsed] {
        parsed->choice.applyTo(parsed->options.sweep.simulation.integrator,
                               parsed->options.sweep.activation_formulation);
        return runSweepCommand(parsed->options);
    };
}

} // namespace

const Command kSweepCommand{
    "sweep",
    "Run a model many times over a list (--runs) and/or grid (--grid) of parameter sets, on "
    "several threads, optionally one shard of a larger sweep",
    addSweepOptions};

} // namespace musclesim::app
