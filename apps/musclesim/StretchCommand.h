#pragma once
// `musclesim stretch MODEL.osim`: the virtual clinical stretch test (simulation/StretchTest.h) on
// a model file, its reflexes from the file and --reflex, with tables and figures in a folder.

#include "ModelOptions.h"
#include "musclesim/simulation/StretchTest.h"

#include <optional>
#include <string>
#include <vector>

namespace musclesim::app {

/// The model (ModelOptions: with --excitation the muscles keep a background contraction; without,
/// they are relaxed) and the test's settings.
struct StretchCommandOptions : ClinicalTestOptions {
    StretchCommandOptions() { output_directory = "stretch_results"; }
    std::string speeds_degps = "15,30,60,90,120,180,240";
    double from_deg = 120.0, to_deg = 20.0;
    double hold_before_s = 0.5, hold_after_s = 1.0, corner_s = 0.05;
    bool gravity = false;
    double onset_threshold = 0.01;
};

/// Exit codes: 0 success; 1 bad input; 3 a run stopped early (what was computed is written).
int runStretchCommand(const StretchCommandOptions& options);

/// "15,30,60" → speeds in rad/s; throws std::invalid_argument naming `option` and the item.
std::vector<double> parseSpeedList(const std::string& text, const std::string& option);

} // namespace musclesim::app
