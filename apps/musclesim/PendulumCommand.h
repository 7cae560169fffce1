#pragma once
// `musclesim pendulum MODEL.osim`: the pendulum (drop) test (simulation/PendulumDrop.h) on a model
// file, reflexes off and on, with tables, a summary and a figure in a folder.

#include "Command.h"
#include "ModelOptions.h"
#include "musclesim/simulation/PendulumDrop.h"

#include <string>

namespace musclesim::app {

struct PendulumCommandOptions : ClinicalTestOptions {
    PendulumCommandOptions() { output_directory = "pendulum_results"; }
    double release_deg = 0.0;
    double duration_s = PendulumDropDefaults::duration_s;
    double swing_threshold_deg = PendulumDropDefaults::swing_threshold_deg;
};

/// Exit codes: 0 success; 1 bad input; 3 a run stopped early (what was computed is written).
int runPendulumCommand(const PendulumCommandOptions& options);

/// The command as main's dispatcher lists it (Command.h).
extern const Command kPendulumCommand;

} // namespace musclesim::app
