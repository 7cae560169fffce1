#include "musclesim/sweep/SweepRunner.h"

#include "musclesim/io/ExcitationText.h"
#include "musclesim/io/OsimReader.h"
#include "musclesim/io/ResultTable.h"
#include "musclesim/model/BuiltModel.h"
#include "musclesim/simulation/TrajectoryColumns.h"

#include <atomic>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace musclesim::sweep {

namespace {

std::string readModelText(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) {
        throw std::invalid_argument(path + ": cannot open the model file");
    }
    std::ostringstream text;
    text << file.rdbuf();
    return text.str();
}

/// One run, alone: its own model from the text, its settings, its simulation, its file.
SweepOutcome runOne(const SweepRun& run, const std::string& model_text, const SweepOptions& options,
                    const std::filesystem::path& directory) {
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
        const std::string name = "run_" + std::to_string(run.number);
        io::writeResultTable(result, (directory / (name + ".csv")).string(), name);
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
    } catch (const std::exception& e) {
        outcome.completed = false;
        outcome.message = e.what();
    }
    return outcome;
}

} // namespace

std::vector<std::string> readSweepMuscleNames(const std::string& model_path) {
    std::vector<std::string> names;
    for (const MuscleSpec& muscle :
         io::parseOsimText(readModelText(model_path), model_path).muscles) {
        names.push_back(muscle.name);
    }
    return names;
}

std::vector<SweepOutcome> runSweep(const std::vector<SweepRun>& runs, const SweepOptions& options) {
    if (options.threads < 1) {
        throw std::invalid_argument("--threads " + std::to_string(options.threads) +
                                    " is not allowed; it must be >= 1");
    }
    const std::string model_text = readModelText(options.model_path);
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
    const std::filesystem::path directory(options.output_directory);
    std::filesystem::create_directories(directory);

    std::vector<SweepOutcome> outcomes(runs.size());
    std::atomic<std::size_t> next{0};
    std::size_t done = 0;
    std::mutex progress_mutex;
    auto work = [&]() {
        for (std::size_t i = next++; i < runs.size(); i = next++) {
            outcomes[i] = runOne(runs[i], model_text, options, directory);
            const std::lock_guard<std::mutex> lock(progress_mutex);
            ++done;
            if (options.progress) {
                options.progress(done, runs.size(), outcomes[i]);
            }
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < options.threads; ++t) {
        pool.emplace_back(work);
    }
    work();
    for (std::thread& thread : pool) {
        thread.join();
    }
    return outcomes;
}

} // namespace musclesim::sweep
