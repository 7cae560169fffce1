#pragma once
/** @file
The summary of a sweep as CSV, one line per run in run order: its number, settings, excitation,
t_end, status, the extremes of the first joint's angle, its final angle, each muscle's largest
fiber force and when it occurred, and the failure message. With one muscle the force columns are
`max_fiber_force_N,max_fiber_force_time_s`; with several, `<muscle>.max_fiber_force_N,...` per
muscle. A value a run does not have (a failed run without rows, a model without an unlocked
joint) is left empty. Numbers are written with 17 significant digits (they read back exactly).
A line depends only on its run and outcome, so a summary pieced together from shards, resumed
or not, is the one a single process writes.
*/

#include "musclesim/sweep/SweepRunner.h"

#include <string>
#include <vector>

namespace musclesim::sweep {

/// The header line, with its newline.
std::string sweepSummaryHeader(const std::vector<std::string>& muscles);

/// One run's line, with its newline (a message's quotes become ' and its line breaks spaces, so
/// every run is one line).
std::string sweepSummaryLine(const SweepRun& run, const SweepOutcome& outcome,
                             const std::vector<std::string>& muscles, const SweepOptions& options);

/// The status field ("completed" or "failed") of a summary line.
std::string sweepSummaryLineStatus(const std::string& line);

/// The number of muscles a summary header (sweepSummaryHeader's) has columns for.
std::size_t sweepSummaryMuscleCount(const std::string& header);

/// A summary line read back: its run number, settings and excitation as written, t_end and the
/// outcome (the fiber forces' maxima only: the line holds no minima).
struct SweepSummaryRow {
    std::size_t run_number = 0;
    std::string settings; ///< "NAME=VALUE NAME=VALUE"
    std::string excitation;
    double t_end_s = 0.0;
    SweepOutcome outcome;
};

/// Reads one summary line (with or without its line end) of a model with `num_muscles` muscles,
/// as sweepSummaryLine writes it; throws std::invalid_argument naming the field and what it
/// holds for anything else (a line cut short, a field that is not a number, an unknown status).
SweepSummaryRow parseSweepSummaryLine(const std::string& line, std::size_t num_muscles);

/// Writes the summary atomically to `path`; throws std::runtime_error naming it if it cannot.
/// `runs` and `outcomes` are in the same order; `muscles` names the model's muscles.
void writeSweepSummary(const std::string& path, const std::vector<SweepRun>& runs,
                       const std::vector<SweepOutcome>& outcomes,
                       const std::vector<std::string>& muscles, const SweepOptions& options);

} // namespace musclesim::sweep
