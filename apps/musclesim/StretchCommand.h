#pragma once
// `musclesim stretch MODEL.osim`: the virtual clinical stretch test (simulation/ClinicalStretch.h)
// on a model file, its reflexes from the file and --reflex, with tables and figures in a folder.

#include "Command.h"
#include "ModelOptions.h"
#include "musclesim/simulation/ClinicalStretch.h"

#include "musclesim/base/NumberText.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace musclesim::app {

/// Speeds [deg/s] as --speeds takes them: "15,30,60".
template <std::size_t N> std::string formatSpeedList(const std::array<double, N>& speeds_degps) {
    std::string text;
    for (double speed : speeds_degps) {
        text += (text.empty() ? "" : ",") + formatNumber(speed);
    }
    return text;
}

/// The model (ModelOptions: with --excitation the muscles keep a background contraction; without,
/// they are relaxed) and the test's settings.
struct StretchCommandOptions : ClinicalTestOptions {
    StretchCommandOptions() { output_directory = "stretch_results"; }
    std::string speeds_degps = formatSpeedList(ClinicalStretchDefaults::speeds_degps);
    double from_deg = ClinicalStretchDefaults::from_deg;
    double to_deg = ClinicalStretchDefaults::to_deg;
    double hold_before_s = ClinicalStretchDefaults::hold_before_s;
    double hold_after_s = ClinicalStretchDefaults::hold_after_s;
    double corner_s = ClinicalStretchDefaults::corner_s;
    bool gravity = false;
    double onset_threshold = ClinicalStretchDefaults::onset_threshold;
};

/// Exit codes: 0 success; 1 bad input; 3 a run stopped early (what was computed is written).
int runStretchCommand(const StretchCommandOptions& options);

/// "15,30,60" → speeds in rad/s; throws std::invalid_argument naming `option` and the item.
std::vector<double> parseSpeedList(const std::string& text, const std::string& option);

/// The command as main's dispatcher lists it (Command.h).
extern const Command kStretchCommand;

} // namespace musclesim::app
