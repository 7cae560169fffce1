#include "StretchReport.h"

#include "musclesim/io/AtomicFile.h"
#include "musclesim/io/Plot.h"
#include "musclesim/io/ResultTable.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace musclesim::app {

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

std::string speedLabel(const StretchTrial& trial) {
    char text[32];
    std::snprintf(text, sizeof text, "%g deg/s", trial.speed_radps * kRadToDeg);
    return text;
}

std::string speedFileStem(const std::string& prefix, const StretchTrial& trial) {
    char text[64];
    std::snprintf(text, sizeof text, "_%gdps", trial.speed_radps * kRadToDeg);
    return prefix + text;
}

std::string cell(const char* format, double value) {
    if (std::isnan(value)) {
        return "–";
    }
    char text[64];
    std::snprintf(text, sizeof text, format, value);
    return text;
}

/// The reflex run's table with the resistance and reflex torques beside it; incomplete if
/// either run stopped early (its message kept).
SimulationResult trialTable(const StretchTrial& trial, const std::string& joint) {
    const Trajectory& reflex = trial.reflex.trajectory;
    std::vector<std::string> names = reflex.getColumnNames(), labels = reflex.getOpenSimLabels();
    const std::string base = "/stretch/" + joint + "|";
    for (const char* column : {"resistance_torque", "passive_resistance_torque", "reflex_torque"}) {
        names.push_back(column);
        labels.push_back(base + column);
    }
    SimulationResult table = trial.reflex;
    table.trajectory = Trajectory(names, labels);
    std::vector<double> row;
    for (std::size_t r = 0; r < trial.reflex_torque_Nm.size(); ++r) {
        row.clear();
        for (std::size_t c = 0; c < reflex.getNumColumns(); ++c) {
            row.push_back(reflex.get(r, c));
        }
        row.push_back(trial.reflex_resistance_Nm[r]);
        row.push_back(trial.passive_resistance_Nm[r]);
        row.push_back(trial.reflex_torque_Nm[r]);
        table.trajectory.appendRow(row);
    }
    if (!trial.passive.completed) {
        table.completed = false;
        table.stopped_at_s = std::min(table.stopped_at_s, trial.passive.stopped_at_s);
        table.failure_message = "the passive run: " + trial.passive.failure_message;
    }
    return table;
}

/// The rows up to the end of the move (the hold after it would draw a vertical line).
std::size_t rowsOfTheMove(const StretchTrial& trial) {
    const auto time = trial.reflex.trajectory.getColumn("time");
    std::size_t rows = 0;
    while (rows < trial.reflex_torque_Nm.size() && time[rows] <= trial.move_end_s + 1e-12) {
        ++rows;
    }
    return rows;
}

io::Figure torqueAngleFigure(const ClinicalStretchResult& result, const std::string& title) {
    io::Figure figure;
    figure.title = title + ": torque against angle";
    figure.x_label = result.joint + " angle [deg] (the motor moves it from the first held angle "
                                    "to the last)";
    figure.panels = {{"resistance torque [N m]", {}},
                     {"reflex torque [N m]", {}},
                     {"reflex excitation (before any clamp)", {}}};
    for (const StretchTrial& trial : result.trials) {
        const std::size_t rows = rowsOfTheMove(trial);
        std::vector<double> angle = trial.reflex.trajectory.getColumn(result.joint + "_angle");
        angle.resize(rows);
        for (double& v : angle) {
            v *= kRadToDeg;
        }
        auto first = [rows](const std::vector<double>& v) {
            return std::vector<double>(v.begin(), v.begin() + static_cast<long>(rows));
        };
        const std::string label = speedLabel(trial);
        figure.panels[0].series.push_back({label, angle, first(trial.reflex_resistance_Nm)});
        figure.panels[1].series.push_back({label, angle, first(trial.reflex_torque_Nm)});
        figure.panels[2].series.push_back({label, angle, first(trial.reflex_excitation)});
    }
    return figure;
}

io::Figure onsetSpeedFigure(const ClinicalStretchResult& result, const std::string& title) {
    io::Figure figure;
    figure.title = title + ": reflex onset angle against stretch speed";
    figure.x_label = "stretch speed [deg/s]";
    io::PlotSeries onsets{"onset (catch) angle", {}, {}, true};
    for (const StretchTrial& trial : result.trials) {
        if (trial.onset_in_constant_speed) {
            onsets.x.push_back(trial.speed_radps * kRadToDeg);
            onsets.y.push_back(trial.onset_angle_rad * kRadToDeg);
        }
    }
    figure.panels = {{"onset angle [deg]", {onsets}}};
    const OnsetRegression& fit = result.regression;
    if (fit.num_trials >= 2 && !onsets.x.empty()) {
        char label[128];
        std::snprintf(label, sizeof label, "fit: TSRT %.1f deg, mu %.3f s",
                      fit.intercept_rad * kRadToDeg, fit.slope_s);
        io::PlotSeries line{label, {0.0, onsets.x.back()}, {}};
        for (double v_degps : line.x) {
            line.y.push_back((fit.intercept_rad + fit.angle_per_speed_s * v_degps / kRadToDeg) *
                             kRadToDeg);
        }
        figure.panels[0].series.push_back(line);
    }
    return figure;
}

io::Figure peakSpeedFigure(const ClinicalStretchResult& result, const std::string& title) {
    io::Figure figure;
    figure.title = title + ": reflex torque against stretch speed";
    figure.x_label = "stretch speed [deg/s]";
    io::PlotSeries peak{"peak reflex torque", {}, {}, true},
        plateau{"plateau (mean over the second half of the stretch)", {}, {}, true};
    for (const StretchTrial& trial : result.trials) {
        peak.x.push_back(trial.speed_radps * kRadToDeg);
        peak.y.push_back(trial.peak_reflex_torque_Nm);
        plateau.x.push_back(trial.speed_radps * kRadToDeg);
        plateau.y.push_back(trial.plateau_reflex_torque_Nm);
    }
    figure.panels = {{"reflex torque [N m]", {peak, plateau}}};
    return figure;
}

/// `value` with all its digits, or an empty field where there is none (no onset): the CSV
/// convention for a missing value, which pandas and R read as NaN.
std::string csvField(double value) {
    if (std::isnan(value)) {
        return "";
    }
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", value);
    return text;
}

std::string formatSummaryCsv(const ClinicalStretchResult& result) {
    std::ostringstream out;
    out << "speed_degps,onset_time_s,onset_angle_deg,onset_in_constant_speed,"
           "peak_reflex_torque_Nm,peak_reflex_torque_angle_deg,plateau_reflex_torque_Nm,"
           "peak_resistance_Nm,peak_passive_resistance_Nm,completed\n";
    for (const StretchTrial& trial : result.trials) {
        out << csvField(trial.speed_radps * kRadToDeg) << ',' << csvField(trial.onset_time_s) << ','
            << csvField(trial.onset_angle_rad * kRadToDeg) << ','
            << (trial.onset_in_constant_speed ? 1 : 0) << ','
            << csvField(trial.peak_reflex_torque_Nm) << ','
            << csvField(trial.peak_reflex_torque_angle_rad * kRadToDeg) << ','
            << csvField(trial.plateau_reflex_torque_Nm) << ',' << csvField(trial.peak_resistance_Nm)
            << ',' << csvField(trial.peak_passive_resistance_Nm) << ','
            << (trial.passive.completed && trial.reflex.completed ? 1 : 0) << '\n';
    }
    return out.str();
}

} // namespace

std::string formatStretchSummary(const ClinicalStretchResult& result, const std::string& title) {
    std::ostringstream out;
    out << "# " << title << "\n\n"
        << "Reflex torque = resistance with the reflexes − without (the same motion), in N·m; "
           "resistance = the motor's torque in the direction of the stretch. Onset: the summed "
           "reflex excitation first above the threshold; plateau: the mean reflex torque over the "
           "second half of the constant-speed stretch; peak resistance: over the constant-speed "
           "stretch (the "
           "corners' inertial torque left out).\n\n"
        << "| speed [deg/s] | onset [s] | onset angle [deg] | peak reflex torque [N·m] (at "
           "angle) | plateau reflex torque [N·m] | peak resistance [N·m] | passive peak "
           "resistance [N·m] |\n|---|---|---|---|---|---|---|\n";
    for (const StretchTrial& trial : result.trials) {
        const double passive_peak = trial.peak_passive_resistance_Nm;
        std::string onset_angle = cell("%.1f", trial.onset_angle_rad * kRadToDeg);
        if (trial.has_onset && !trial.onset_in_constant_speed) {
            onset_angle += " (not at constant speed)";
        }
        out << "| " << cell("%g", trial.speed_radps * kRadToDeg) << " | "
            << cell("%.3f", trial.onset_time_s) << " | " << onset_angle << " | "
            << cell("%.3f", trial.peak_reflex_torque_Nm) << " ("
            << cell("%.1f", trial.peak_reflex_torque_angle_rad * kRadToDeg) << "°) | "
            << cell("%.3f", trial.plateau_reflex_torque_Nm) << " | "
            << cell("%.3f", trial.peak_resistance_Nm) << " | " << cell("%.3f", passive_peak)
            << (trial.passive.completed && trial.reflex.completed ? "" : " (a run stopped early)")
            << " |\n";
    }
    const OnsetRegression& fit = result.regression;
    out << "\n";
    if (fit.num_trials >= 2 && !std::isnan(fit.slope_s)) {
        char line[256];
        std::snprintf(line, sizeof line,
                      "Onset angle against speed (%d trials, least squares): TSRT %.2f°, slope "
                      "μ %.4f s (the delay included), r² %.4f.\n",
                      fit.num_trials, fit.intercept_rad * kRadToDeg, fit.slope_s, fit.r_squared);
        out << line;
    } else {
        out << "No regression: fewer than two trials have their onset in the constant-speed "
               "stretch.\n";
    }
    return out.str();
}

StretchReportFiles writeStretchReport(const ClinicalStretchResult& result,
                                      const std::filesystem::path& directory,
                                      const std::string& prefix, const std::string& format,
                                      const std::string& title) {
    StretchReportFiles files;
    for (const StretchTrial& trial : result.trials) {
        const std::string path =
            (directory / (speedFileStem(prefix, trial) + "." + format)).string();
        io::writeResultTable(trialTable(trial, result.joint), path, title);
        files.written.push_back(path);
    }
    const std::string md = (directory / (prefix + "_summary.md")).string();
    io::writeTextFileAtomically(md, formatStretchSummary(result, title));
    files.written.push_back(md);
    const std::string csv = (directory / (prefix + "_summary.csv")).string();
    io::writeTextFileAtomically(csv, formatSummaryCsv(result));
    files.written.push_back(csv);
    if (!io::isGnuplotAvailable()) {
        return files;
    }
    const std::string torque = (directory / (prefix + "_torque_angle.png")).string();
    io::renderPng(torqueAngleFigure(result, title), torque);
    files.written.push_back(torque);
    if (result.regression.num_trials > 0) {
        const std::string onset = (directory / (prefix + "_onset_speed.png")).string();
        io::renderPng(onsetSpeedFigure(result, title), onset);
        files.written.push_back(onset);
    }
    const std::string peak = (directory / (prefix + "_peak_speed.png")).string();
    io::renderPng(peakSpeedFigure(result, title), peak);
    files.written.push_back(peak);
    return files;
}

} // namespace musclesim::app
