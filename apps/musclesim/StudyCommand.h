#pragma once
// `musclesim study`: the study's three simulations of the biceps flexing the humerus/radius arm
// under its three step excitations (its Table 2): per run a .sto, a .csv and a figure like the
// study's Fig. 4-6, a combined figure like its Fig. 2, and a Markdown summary beside the values
// the study reports.

#include "Command.h"
#include "musclesim/simulation/Simulation.h"

#include <optional>
#include <string>

namespace musclesim::app {

/// The study arm shipped with musclesim, found relative to the program as it is laid out both
/// installed and in the build tree: <bin>/../share/musclesim/models/study_arm.osim.
std::string defaultStudyModelPath();

struct StudyOptions {
    std::string output_directory = "results";
    std::string model_path = defaultStudyModelPath();
    double accuracy = kDefaultAccuracy; // OpenSim's setting, which bs23-rosw then matches
    IntegratorKind integrator = kDefaultIntegrator;
    double output_interval_s = 0.01;
    std::optional<ActivationFormulation> activation_formulation; // every muscle's, if given
};

/// Runs the study; returns the process exit code (non-zero if a simulation failed).
int runStudy(const StudyOptions& options);

/// The command as main's dispatcher lists it (Command.h).
extern const Command kStudyCommand;

} // namespace musclesim::app
