#pragma once
// What `musclesim stretch` (and the study's spasticity section) write of a stretch test: a table
// per speed, the summary as Markdown and CSV, and the three figures (torque against angle for
// every speed, onset angle against speed, peak and plateau reflex torque against speed).

#include "musclesim/simulation/ClinicalStretch.h"

#include <filesystem>
#include <string>
#include <vector>

namespace musclesim::app {

struct StretchReportFiles {
    std::vector<std::string> written; ///< every file, in the order written
};

/// The Markdown summary: one row per speed, then the regression. `title` heads it.
std::string formatStretchSummary(const ClinicalStretchResult& result, const std::string& title);

/// Writes into `directory` (which must exist), each name starting with `prefix` ("stretch"):
/// <prefix>_<speed>dps.<format> per speed (the reflex run's columns and the resistance and
/// reflex torques), <prefix>_summary.md and .csv, and, when gnuplot is there,
/// <prefix>_torque_angle.png, <prefix>_onset_speed.png, <prefix>_peak_speed.png.
/// `format` is "csv" or "sto".
StretchReportFiles writeStretchReport(const ClinicalStretchResult& result,
                                      const std::filesystem::path& directory,
                                      const std::string& prefix, const std::string& format,
                                      const std::string& title);

} // namespace musclesim::app
