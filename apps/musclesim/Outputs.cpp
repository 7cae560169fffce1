#include "Outputs.h"

#include "musclesim/io/AtomicFile.h"
#include "musclesim/io/CsvWriter.h"
#include "musclesim/io/Sto.h"
#include "musclesim/physics/ParameterError.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace musclesim::app {

namespace {
bool endsWith(const std::string& text, const std::string& suffix) {
    return text.size() >= suffix.size() &&
           text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}
} // namespace

void requireTableExtension(const std::string& path) {
    if (!endsWith(path, ".sto") && !endsWith(path, ".csv")) {
        throw std::invalid_argument("--out " + path + ": the extension must be .sto or .csv");
    }
}

void writeTable(const SimulationResult& result, const std::string& path, const std::string& name) {
    requireTableExtension(path);
    // A run that stopped early says so inside a .sto (a header line, so the file stays readable)
    // and beside a .csv (a sidecar <file>.error); a complete run removes a stale sidecar.
    const std::string marker = result.completed
                                   ? ""
                                   : "stopped at t = " + formatNumber(result.stopped_at_s) +
                                         " s: " + result.failure_message;
    const std::string sidecar = path + ".error";
    if (endsWith(path, ".sto")) {
        std::vector<std::pair<std::string, std::string>> metadata;
        if (!result.completed) {
            metadata.emplace_back("musclesim_incomplete", marker);
        }
        io::writeSto(result.trajectory, path, name, metadata);
    } else {
        io::writeCsv(result.trajectory, path);
        if (!result.completed) {
            io::writeFileAtomically(sidecar,
                                    [&](std::FILE* f) { std::fprintf(f, "%s\n", marker.c_str()); });
        }
    }
    if (result.completed) {
        std::remove(sidecar.c_str());
    }
}

std::string firstJointName(const Trajectory& trajectory) {
    for (const std::string& name : trajectory.getColumnNames()) {
        const auto at = name.rfind("_angle");
        if (at != std::string::npos && at + 6 == name.size() && name != "pennation_angle") {
            return name.substr(0, at);
        }
    }
    return "";
}

io::Figure makeRunFigure(const Trajectory& trajectory, const std::string& title) {
    const std::vector<double> t = trajectory.getColumn("time");
    io::Figure figure;
    figure.title = title;
    figure.x_label = "time [s]";
    // A muscle column by its short name, or the first muscle's ("<muscle>.<name>") if several.
    auto column = [&](const std::string& name) {
        for (const std::string& n : trajectory.getColumnNames()) {
            const bool prefixed = n.size() > name.size() + 1 && endsWith(n, name) &&
                                  n[n.size() - name.size() - 1] == '.';
            if (n == name || prefixed) {
                return trajectory.getColumn(n);
            }
        }
        throw std::out_of_range("no column '" + name + "' to plot");
    };
    figure.panels.push_back({"excitation", {{"excitation", t, column("excitation")}}});
    const std::string joint = firstJointName(trajectory);
    if (!joint.empty()) {
        std::vector<double> degrees = trajectory.getColumn(joint + "_angle");
        for (double& v : degrees) {
            v *= 180.0 / M_PI;
        }
        figure.panels.push_back({joint + " angle [deg]", {{joint + " angle", t, degrees}}});
    }
    figure.panels.push_back({"fiber force [N]", {{"fiber force", t, column("fiber_force")}}});
    return figure;
}

std::string describeStatistics(const SimulationResult& result) {
    const IntegratorStatistics& s = result.statistics;
    char text[256];
    std::snprintf(text, sizeof text,
                  "%g s simulated in %.3f s (%.0fx real time): %d steps (%d attempted), %d "
                  "derivative evaluations",
                  result.stopped_at_s, s.wall_time_s, s.real_time_factor, s.steps_taken,
                  s.steps_attempted, s.derivative_evaluations);
    return text;
}

} // namespace musclesim::app
