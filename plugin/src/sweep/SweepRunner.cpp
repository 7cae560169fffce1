#include "musclesim/sweep/SweepRunner.h"

#include "musclesim/io/ExcitationText.h"
#include "musclesim/io/OsimReader.h"
#include "musclesim/io/ResultTable.h"
#include "musclesim/model/BuiltModel.h"
#include "musclesim/simulation/TrajectoryColumns.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <thread>

namespace musclesim::sweep {

namespace {

/// A table that could not be written: not the run's failure but the sweep's.
struct TableWriteError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// The run's result with only `columns` (time first), as listed.
SimulationResult keepColumns(const SimulationResult& result,
                             const std::vector<std::string>& columns) {
    SimulationResult kept = result;
    const Trajectory& all = result.trajectory;
    std::vector<std::string> names{"time"}, labels{all.getOpenSimLabels()[0]};
    std::vector<std::size_t> indices{0};
    for (const std::string& column : columns) {
        if (column != "time") {
            indices.push_back(all.findColumn(column));
            names.push_back(column);
            labels.push_back(all.getOpenSimLabels()[indices.back()]);
        }
    }
    kept.trajectory = Trajectory(names, labels);
    kept.trajectory.reserveRows(all.getNumRows());
    std::vector<double> row(indices.size());
    for (std::size_t r = 0; r < all.getNumRows(); ++r) {
        for (std::size_t c = 0; c < indices.size(); ++c) {
            row[c] = all.get(r, indices[c]);
        }
        kept.trajectory.appendRow(row);
    }
    return kept;
}

/// One run, alone: its own model from the text, its settings, its simulation, its file.
SweepOutcome runOne(const SweepRun& run, const std::string& model_text,
                    const SweepOptions& options) {
    SweepOutcome outcome;
    outcome.run_number = run.number;
    try {
        std::vector<io::PropertySetting> settings;
        for (const auto& [name, value] : run.settings) {
            settings.push_back(io::parsePropertySetting(name + "=" + value));
        }
        ModelSpec spec = io::parseOsimText(model_text, options.model_path, settings);
        const auto excitation = run.excitation ? run.excitation : options.excitation;
        if (excitation) {
            io::applyExcitationText(spec, *excitation, "excitation", options.model_path);
        }
        if (options.activation_formulation) {
            spec.setEveryActivationFormulation(*options.activation_formulation);
        }
        const BuiltModel model(spec);
        SimulationOptions simulation = options.simulation;
        simulation.progress = nullptr;
        simulation.t_end_s = run.t_end_s.value_or(simulation.t_end_s);
        const SimulationResult result = simulate(model, simulation);
        if (options.save == SaveMode::Full) {
            const std::string path = runTablePath(options.output_directory, run.number);
            try {
                std::filesystem::create_directories(std::filesystem::path(path).parent_path());
                io::writeResultTable(options.columns.empty() ? result
                                                             : keepColumns(result, options.columns),
                                     path, "run_" + std::to_string(run.number));
            } catch (const std::exception& e) {
                throw TableWriteError(e.what());
            }
        }
        outcome.completed = result.completed;
        outcome.message = result.failure_message;
        const Trajectory& trajectory = result.trajectory;
        if (trajectory.getNumRows() > 0) {
            const std::string joint = findFirstJointName(trajectory);
            if (!joint.empty()) {
                outcome.has_angle = true;
                outcome.angle_rad = findExtremes(trajectory, joint + "_angle");
                outcome.final_angle_rad = trajectory.getColumn(joint + "_angle").back();
            }
            for (const std::string& column : findMuscleColumns(trajectory, "fiber_force")) {
                outcome.fiber_force_N.push_back(findExtremes(trajectory, column));
            }
        }
    } catch (const TableWriteError&) {
        throw;
    } catch (const std::exception& e) {
        outcome.completed = false;
        outcome.message = e.what();
    }
    return outcome;
}

} // namespace

namespace {

/// Each distinct setting of the runs, applied alone to the model as its run would apply it: an
/// unknown property or a value the model refuses stops the sweep before its first run, naming
/// the first run that makes it. (Settings refused only together stay their run's failure.)
void checkEverySetting(const std::vector<SweepRun>& runs, const std::string& model_text,
                       const SweepOptions& options) {
    std::set<std::pair<std::string, std::string>> seen;
    std::vector<std::pair<std::pair<std::string, std::string>, std::size_t>> first_run_of;
    for (const SweepRun& run : runs) { // in run order, so the first failing run is named
        for (const auto& setting : run.settings) {
            if (seen.insert(setting).second) {
                first_run_of.emplace_back(setting, run.number);
            }
        }
    }
    for (const auto& [setting, run_number] : first_run_of) {
        const std::string text = setting.first + "=" + setting.second;
        try {
            io::parseOsimText(model_text, options.model_path, {io::parsePropertySetting(text)});
        } catch (const std::exception& e) {
            throw std::invalid_argument("sweep: run " + std::to_string(run_number) + "'s " + text +
                                        ": " + e.what() + "; no run was started");
        }
    }
}

/// The simulation options every run runs with (its own t_end, if it has one), checked as
/// simulate() checks them, before the first run.
void checkEveryRunsOptions(const std::vector<SweepRun>& runs, const SimulationOptions& shared) {
    std::set<double> seen;
    std::vector<std::pair<double, std::size_t>> first_run_of; // (t_end [s], run), in run order
    for (const SweepRun& run : runs) {
        const double t_end_s = run.t_end_s.value_or(shared.t_end_s);
        if (seen.insert(t_end_s).second) {
            first_run_of.emplace_back(t_end_s, run.number);
        }
    }
    for (const auto& [t_end_s, run_number] : first_run_of) {
        SimulationOptions options = shared;
        options.t_end_s = t_end_s;
        try {
            checkSimulationOptions(options);
        } catch (const std::exception& e) {
            throw std::invalid_argument("sweep: run " + std::to_string(run_number) + ": " +
                                        e.what() + "; no run was started");
        }
    }
}

} // namespace

const char* toString(SaveMode mode) {
    return mode == SaveMode::Full ? "full" : "summary";
}

SaveMode parseSaveMode(const std::string& text) {
    if (text == "full") {
        return SaveMode::Full;
    }
    if (text == "summary") {
        return SaveMode::Summary;
    }
    throw std::invalid_argument("--save " + text +
                                " is not allowed; it must be summary (the summary line of each "
                                "run) or full (also each run's table)");
}

std::string runTablePath(const std::string& output_directory, std::size_t number) {
    char folder[32];
    std::snprintf(folder, sizeof folder, "%05zu", number / 1000);
    return (std::filesystem::path(output_directory) / "runs" / folder /
            ("run_" + std::to_string(number) + ".csv"))
        .string();
}

std::vector<std::string> readSweepMuscleNames(const std::string& model_path) {
    std::vector<std::string> names;
    for (const MuscleSpec& muscle :
         io::parseOsimText(io::readOsimFileText(model_path), model_path).muscles) {
        names.push_back(muscle.name);
    }
    return names;
}

void checkSweep(const std::vector<SweepRun>& runs, const SweepOptions& options) {
    if (options.threads < 1) {
        throw std::invalid_argument("--threads " + std::to_string(options.threads) +
                                    " is not allowed; it must be >= 1");
    }
    const std::string model_text = io::readOsimFileText(options.model_path);
    // Refuse a bad model, or an excitation it cannot take (an unknown muscle, a controls file
    // missing or without a column a muscle needs), before starting.
    const ModelSpec probe = io::parseOsimText(model_text, options.model_path);
    std::set<std::string> excitations;
    if (options.excitation) {
        excitations.insert(*options.excitation);
    }
    for (const SweepRun& run : runs) {
        if (run.excitation) {
            excitations.insert(*run.excitation);
        }
    }
    for (const std::string& excitation : excitations) {
        ModelSpec spec = probe;
        io::applyExcitationText(spec, excitation, "excitation", options.model_path);
    }
    checkEverySetting(runs, model_text, options);
    checkEveryRunsOptions(runs, options.simulation);
    if (!options.columns.empty()) {
        const Trajectory columns = makeTrajectory(BuiltModel(probe));
        for (const std::string& column : options.columns) {
            bool known = false;
            for (const std::string& name : columns.getColumnNames()) {
                known = known || name == column;
            }
            if (!known) {
                std::string allowed;
                for (const std::string& name : columns.getColumnNames()) {
                    allowed += (allowed.empty() ? "" : ", ") + name;
                }
                throw std::invalid_argument("--columns: '" + column + "' is not an output of " +
                                            options.model_path + "; its outputs are " + allowed);
            }
        }
    }
}

int sweepThreads(int requested, std::size_t num_runs) {
    std::size_t threads = static_cast<std::size_t>(std::max(requested, 1));
    threads = std::min(threads, std::max<std::size_t>(num_runs, 1));
    const unsigned hardware = std::thread::hardware_concurrency(); // 0: not known
    if (hardware > 0) {
        threads = std::min<std::size_t>(threads, hardware);
    }
    return static_cast<int>(threads);
}

std::vector<SweepOutcome> runSweep(const std::vector<SweepRun>& runs, const SweepOptions& options) {
    checkSweep(runs, options);
    return runCheckedSweep(runs, options);
}

std::vector<SweepOutcome> runCheckedSweep(const std::vector<SweepRun>& runs,
                                          const SweepOptions& options) {
    const std::string model_text = io::readOsimFileText(options.model_path);
    std::filesystem::create_directories(options.output_directory);

    std::vector<SweepOutcome> outcomes(runs.size());
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stop{false};
    std::size_t done = 0;
    std::mutex progress_mutex;
    std::string write_error;
    auto work = [&]() {
        for (std::size_t i = next++; i < runs.size() && !stop; i = next++) {
            try {
                outcomes[i] = runOne(runs[i], model_text, options);
            } catch (const TableWriteError& e) {
                const std::lock_guard<std::mutex> lock(progress_mutex);
                stop = true;
                write_error = e.what();
                return;
            }
            const std::lock_guard<std::mutex> lock(progress_mutex);
            ++done;
            try {
                if (options.progress) {
                    options.progress(done, runs.size(), outcomes[i]);
                }
            } catch (const std::exception& e) { // e.g. a record that cannot be appended to
                stop = true;
                write_error = e.what();
                return;
            }
        }
    };
    std::vector<std::thread> pool;
    try {
        for (int t = 1; t < sweepThreads(options.threads, runs.size()); ++t) {
            pool.emplace_back(work);
        }
    } catch (const std::system_error& e) { // the system would not start another thread
        stop = true;
        for (std::thread& thread : pool) {
            thread.join();
        }
        throw std::runtime_error("sweep: cannot start thread " + std::to_string(pool.size() + 2) +
                                 " of --threads " + std::to_string(options.threads) + " (" +
                                 e.what() + "); give fewer");
    }
    work();
    for (std::thread& thread : pool) {
        thread.join();
    }
    if (stop) {
        throw std::runtime_error("sweep stopped after " + std::to_string(done) + " of " +
                                 std::to_string(runs.size()) + " runs: " + write_error);
    }
    return outcomes;
}

} // namespace musclesim::sweep
