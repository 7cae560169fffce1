#include "Outputs.h"

#include "musclesim/simulation/AccuracyCalibration.h"

#include "musclesim/simulation/TrajectoryColumns.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace musclesim::app {

io::Figure makeRunFigure(const Trajectory& trajectory, const std::string& title) {
    const std::vector<double> t = trajectory.getColumn("time");
    io::Figure figure;
    figure.title = title;
    figure.x_label = "time [s]";
    // One series per muscle ("<muscle>.<output>" columns when there are several).
    auto musclePanel = [&](const std::string& output, const std::string& y_label) {
        io::PlotPanel panel{y_label, {}};
        for (const std::string& column : findMuscleColumns(trajectory, output)) {
            const auto dot = column.find('.');
            const std::string muscle = dot == std::string::npos ? "" : column.substr(0, dot) + " ";
            panel.series.push_back(
                {muscle + y_label.substr(0, y_label.find(" [")), t, trajectory.getColumn(column)});
        }
        if (panel.series.empty()) {
            throw std::out_of_range("no column '" + output + "' to plot");
        }
        return panel;
    };
    figure.panels.push_back(musclePanel("excitation", "excitation"));
    const std::vector<std::string> joints = findJointNames(trajectory);
    if (joints.size() > 1) { // with several joints, several muscles: their activations apart
        figure.panels.push_back(musclePanel("activation", "activation"));
    }
    if (!joints.empty()) {
        io::PlotPanel angles{joints.size() == 1 ? joints[0] + " angle [deg]" : "joint angle [deg]",
                             {}};
        for (const std::string& joint : joints) {
            std::vector<double> degrees = trajectory.getColumn(joint + "_angle");
            for (double& v : degrees) {
                v *= 180.0 / M_PI;
            }
            angles.series.push_back({joint + " angle", t, degrees});
        }
        figure.panels.push_back(angles);
    }
    figure.panels.push_back(musclePanel("fiber_force", "fiber force [N]"));
    return figure;
}

std::string describeStatistics(const SimulationResult& result) {
    const IntegratorStatistics& s = result.statistics;
    char text[256];
    std::snprintf(text, sizeof text,
                  "%g s simulated in %.3f s (%.0fx real time) by %s at tolerance %.3g: %d "
                  "steps (%d attempted), %d derivative evaluations",
                  result.stopped_at_s, s.wall_time_s, s.real_time_factor, toString(s.integrator),
                  s.tolerance, s.steps_taken, s.steps_attempted, s.derivative_evaluations);
    return text;
}

std::string describeIntegratorChoice(IntegratorKind integrator, double accuracy) {
    char text[128];
    std::snprintf(text, sizeof text, "%s (%s at tolerance %.3g) at accuracy %g",
                  toString(integrator), toString(resolveIntegrator(integrator, accuracy)),
                  calcIntegratorTolerance(integrator, accuracy), accuracy);
    return text;
}

} // namespace musclesim::app
