#include "StudyCommand.h"

#include "musclesim/TrajectoryStatistics.h"
#include "musclesim/io/CsvWriter.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace musclesim::app {

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
constexpr double kReportTimes_s[] = {0.0, 0.5, 1.0, 3.0, 5.0, 10.0};

void printSummary(int simulation, const StepExcitation::Parameters& step,
                  const SimulationResult& result) {
    const Trajectory& t = result.trajectory;
    std::printf("Simulation %d: excitation %.2g -> %.2g over [%g, %g] s\n", simulation,
                step.start_value, step.end_value, step.transition_start_time_s,
                step.transition_end_time_s);
    std::printf("  %8s %14s %14s %16s\n", "t [s]", "elbow [rad]", "elbow [deg]", "fiber force [N]");
    for (double time : kReportTimes_s) {
        const double angle = valueAtTime(t, "elbow_angle", time);
        std::printf("  %8.1f %14.6f %14.3f %16.4f\n", time, angle, angle * kRadToDeg,
                    valueAtTime(t, "fiber_force", time));
    }
    const ColumnExtremes angle = findExtremes(t, "elbow_angle");
    const ColumnExtremes force = findExtremes(t, "fiber_force");
    std::printf("  elbow angle: min %.3f deg at %.2f s, max %.3f deg at %.2f s\n",
                angle.minimum * kRadToDeg, angle.minimum_time_s, angle.maximum * kRadToDeg,
                angle.maximum_time_s);
    std::printf("  fiber force: min %.4f N at %.2f s, max %.4f N at %.2f s\n", force.minimum,
                force.minimum_time_s, force.maximum, force.maximum_time_s);
    const IntegratorStatistics& s = result.statistics;
    std::printf("  %d steps (%d attempted), %d evaluations, %.3f s wall, %.0fx real time\n\n",
                s.steps_taken, s.steps_attempted, s.derivative_evaluations, s.wall_time_s,
                s.real_time_factor);
}

} // namespace

int runStudy(const StudyOptions& options) {
    const std::filesystem::path directory(options.output_directory);
    std::filesystem::create_directories(directory);
    std::printf(
        "musclesim study: biceps flexing a humerus/radius arm (Millard 2012 muscle, OpenSim "
        "4.5.2 physics), accuracy %g\n",
        options.accuracy);
    std::printf("Elbow angle: 0 = forearm hanging along the humerus, positive = flexion; start "
                "90 deg.\n\n");
    int exit_code = 0;
    for (int simulation = 1; simulation <= 3; ++simulation) {
        ArmParameters arm = studyArmParameters();
        arm.excitation = studyExcitation(simulation);
        const BuiltModel model(makeArmModel(arm));
        SimulationOptions simulation_options;
        simulation_options.accuracy = options.accuracy;
        simulation_options.output_interval_s = options.output_interval_s;
        const SimulationResult result = simulate(model, simulation_options);
        const auto csv = directory / ("study_sim" + std::to_string(simulation) + ".csv");
        io::writeCsv(result.trajectory, csv.string());
        if (!result.completed) {
            std::fprintf(stderr, "musclesim: simulation %d failed: %s (rows so far in %s)\n",
                         simulation, result.failure_message.c_str(), csv.c_str());
            exit_code = 1;
            continue;
        }
        printSummary(simulation, arm.excitation, result);
    }
    std::printf("Wrote %s/study_sim1.csv, study_sim2.csv, study_sim3.csv\n", directory.c_str());
    return exit_code;
}

} // namespace musclesim::app
