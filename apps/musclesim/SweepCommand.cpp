#include "SweepCommand.h"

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

} // namespace musclesim::app
