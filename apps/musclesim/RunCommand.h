#pragma once
// `musclesim run MODEL.osim`: OpenSim's scripted forward-simulation workflow on one model file.

#include "Command.h"
#include "ModelOptions.h"
#include "musclesim/simulation/Simulation.h"

#include <optional>
#include <string>
#include <vector>

namespace musclesim::app {

/// The model (ModelOptions: file, --set, --excitation, --reflex, ...) and what to do with it.
struct RunOptions : ModelOptions {
    SimulationOptions simulation;              // t_end, output interval, accuracy, integrator, ...
    std::optional<std::string> output_path;    // .sto or .csv
    std::optional<std::string> plot_path;      // .png
    std::optional<std::string> motion_path;    // .mot (joint angles in degrees, for OpenSim's GUI)
    std::optional<std::string> animation_path; // .gif
    std::optional<std::string> stills_path;    // .png: five frames of the animation
};

/// Throws std::invalid_argument unless `path` ends in `extension`, its folder exists and `spec`
/// has something to draw; `option` names it in the message.
void requireAnimationPath(const std::string& path, const std::string& extension,
                          const std::string& option, const ModelSpec& spec);

/// Exit codes: 0 success; 1 bad input (message on stderr); 3 the run stopped early (the rows
/// computed so far are written).
int runModel(const RunOptions& options);

/// The command as main's dispatcher lists it (Command.h).
extern const Command kRunCommand;

} // namespace musclesim::app
