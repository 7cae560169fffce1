#pragma once
// What `run` and `stretch` (and any command that simulates one model file) take to make the model:
// the file, --set settings, --excitation and --reflex forms, --clamp-excitation and
// --activation-formulation, applied in that order and validated as a whole.

#include "musclesim/model/ModelSpec.h"
#include "musclesim/simulation/Simulation.h"

#include <filesystem>

#include <optional>
#include <string>
#include <vector>

namespace musclesim::app {

struct ModelOptions {
    std::string model_path;
    std::vector<std::string> settings;     // "COMPONENT.PROPERTY=VALUE"
    std::vector<std::string> excitations;  // "[MUSCLE=]FORM" (io/ExcitationText.h), in order
    std::vector<std::string> reflexes;     // "[MUSCLE=]LAW:KEY=VALUE,..." (io/ReflexText.h)
    std::string excitation_clamp = "none"; // none | unit | controls (model/ModelSpec.h)
    std::optional<ActivationFormulation> activation_formulation; // every muscle's, if given
};

/// What the virtual clinical tests (`stretch`, `pendulum`) share besides the model: the moved
/// coordinate, where the results go and how the runs are integrated and sampled.
struct ClinicalTestOptions : ModelOptions {
    std::string coordinate; // "" for the model's only unlocked one
    std::string output_directory;
    std::string format = "csv";   // of the per-run tables: csv or sto
    SimulationOptions simulation; // accuracy, integrator, output interval
};

/// Checks the format and creates (or checks) the output folder, before any run; throws
/// std::invalid_argument naming the option.
std::filesystem::path prepareOutputFolder(const ClinicalTestOptions& options);

/// Prints each muscle's reflexes (and with `with_excitations` its prescribed excitation first),
/// a line each; returns the number of reflexes.
int printWhatDrivesTheMuscles(const ModelSpec& spec, bool with_excitations);

/// The model the options describe; throws std::invalid_argument (or the reader's errors) naming
/// the file, option or form that is wrong.
ModelSpec loadModel(const ModelOptions& options);

} // namespace musclesim::app
