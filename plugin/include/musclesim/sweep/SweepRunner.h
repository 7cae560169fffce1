#pragma once
/** @file
Runs the runs of a sweep (SweepPlan.h) on a pool of threads, each run alone from its own model
(one Simbody system per run), so results do not depend on the thread count or the sharding. Each
run reports its outcome: completed or failed with the message, the extremes of the first joint's
angle and of each muscle's fiber force; with SaveMode::Full it also writes its table (atomically,
io/ResultTable.h) to runs/<number / 1000>/run_<number>.csv, a thousand runs to a folder so no
folder grows past what file systems and tools handle well.

Used by `musclesim sweep` and by anything else that drives sweeps (scripts, cluster runners).
*/

#include "musclesim/simulation/Simulation.h"
#include "musclesim/simulation/TrajectoryStatistics.h"
#include "musclesim/sweep/SweepPlan.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace musclesim::sweep {

/// What one run reports.
struct SweepOutcome {
    std::size_t run_number = 0;
    bool completed = false;
    std::string message;        ///< why it failed, when !completed
    bool has_angle = false;     ///< the model has an unlocked joint and the run has rows
    ColumnExtremes angle_rad{}; ///< the first joint's angle
    double final_angle_rad = 0.0;
    std::vector<ColumnExtremes> fiber_force_N; ///< one per muscle, model order (empty: no rows)
};

/// What a sweep keeps of each run: the summary line only, or also the run's table.
enum class SaveMode { Summary, Full };
const char* toString(SaveMode mode);
/// "summary" or "full"; throws std::invalid_argument naming the allowed values.
SaveMode parseSaveMode(const std::string& text);

/// Where run `number`'s table goes under `output_directory`:
/// runs/<number / 1000 as 5 digits>/run_<number>.csv.
std::string runTablePath(const std::string& output_directory, std::size_t number);

struct SweepOptions {
    std::string model_path;                ///< the .osim model every run starts from
    SimulationOptions simulation;          ///< every run's settings (a run's t_end overrides)
    std::optional<std::string> excitation; ///< every run's excitation unless its row gives one
    std::optional<ActivationFormulation> activation_formulation; ///< every muscle's, if given
    /// Worker threads, >= 1; more than the runs or the machine's cores are not started
    /// (sweepThreads).
    int threads = 1;
    std::string output_directory = "sweep"; ///< runs/ go here (created if missing)
    SaveMode save = SaveMode::Full;
    /// With SaveMode::Full, the columns each run's table keeps (time always first); empty: all.
    std::vector<std::string> columns;
    /// Called after each run (from the worker that ran it, under a lock) with the number of runs
    /// done so far, the total and the run's outcome; may be empty. If it throws, the sweep stops
    /// as for a table that cannot be written.
    std::function<void(std::size_t done, std::size_t total, const SweepOutcome&)> progress;
};

/// The muscles of the sweep's model, in order, as the summary names them.
std::vector<std::string> readSweepMuscleNames(const std::string& model_path);

/// Throws std::invalid_argument, as runSweep does before its first run, for a bad model file or
/// options: a thread count below 1, an excitation the model cannot take, an unknown column.
void checkSweep(const std::vector<SweepRun>& runs, const SweepOptions& options);

/// The threads a sweep of `num_runs` runs starts for `requested`: no more than the runs and than
/// the machine's hardware threads (when it reports them), at least 1. Each run is alone on its
/// thread, so the outcomes are the same whatever the count.
int sweepThreads(int requested, std::size_t num_runs);

/// Runs `runs` and returns their outcomes in the same order. Throws std::invalid_argument for a
/// bad model file or options (an unknown column among `columns`) before any run starts; a run
/// that fails (bad value, numerical failure) is an outcome, not a throw. A table that cannot be
/// written stops the sweep: std::runtime_error naming the file, after the runs under way finish
/// (their outcomes reported through `progress`).
std::vector<SweepOutcome> runSweep(const std::vector<SweepRun>& runs, const SweepOptions& options);

/// runSweep without its check, for runs that checkSweep has passed with these options (or a
/// superset of them: a shard checks all its runs once, then runs those its record lacks).
std::vector<SweepOutcome> runCheckedSweep(const std::vector<SweepRun>& runs,
                                          const SweepOptions& options);

} // namespace musclesim::sweep
