#pragma once
// `musclesim study`: the study's three simulations of the biceps flexing the humerus/radius arm
// under its three step excitations (its Table 2), with a printed summary and one CSV per run.

#include <string>

namespace musclesim::app {

struct StudyOptions {
    std::string output_directory = "results"; // where study_sim<k>.csv go
    double accuracy = 1e-5;                   // OpenSim's forward-tool setting
    double output_interval_s = 0.01;
};

/// Runs the study; returns the process exit code (non-zero if a simulation failed).
int runStudy(const StudyOptions& options);

} // namespace musclesim::app
