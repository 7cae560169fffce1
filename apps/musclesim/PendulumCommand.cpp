#include "PendulumCommand.h"

#include "CommandLineOptions.h"
#include <memory>

#include "Provenance.h"
#include "musclesim/io/AtomicFile.h"
#include "musclesim/io/Plot.h"
#include "musclesim/io/ResultTable.h"
#include "musclesim/simulation/TrajectoryColumns.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace musclesim::app {

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

std::string formatSummary(const PendulumDropResult& result, const std::string& title,
                          double release_deg) {
    std::ostringstream out;
    out << "# " << title << "\n\nReleased at rest from " << release_deg << "° ("
        << result.coordinate
        << ") under gravity, muscles relaxed. First swing: the angle from the release to the "
           "first reversal; swings: half-swings of at least the threshold; resting angle: the "
           "mean over the last 10 % of the run.\n\n"
        << "| run | first swing [deg] | first reversal at [deg] | swings | resting angle [deg] "
           "|\n|---|---|---|---|---|\n";
    char line[256];
    for (const auto& [name, run] :
         {std::pair<const char*, const PendulumRun*>{"reflexes off (passive)", &result.passive},
          {"reflexes on", &result.reflex}}) {
        std::snprintf(line, sizeof line, "| %s | %.2f | %.2f | %d | %.2f |%s\n", name,
                      run->first_swing_rad * kRadToDeg, run->first_reversal_angle_rad * kRadToDeg,
                      run->num_swings, run->resting_angle_rad * kRadToDeg,
                      run->result.completed ? "" : " (stopped early)");
        out << line;
    }
    return out.str();
}

io::Figure pendulumFigure(const PendulumDropResult& result, const std::string& title) {
    io::Figure figure;
    figure.title = title;
    figure.x_label = "time [s]";
    figure.panels = {{result.joint + " angle [deg]", {}}, {"excitation", {}}};
    for (const auto& [name, run] :
         {std::pair<const char*, const PendulumRun*>{"reflexes off", &result.passive},
          {"reflexes on", &result.reflex}}) {
        const Trajectory& t = run->result.trajectory;
        std::vector<double> angle = t.getColumn(result.joint + "_angle");
        for (double& v : angle) {
            v *= kRadToDeg;
        }
        const auto time = t.getColumn("time");
        figure.panels[0].series.push_back({name, time, angle});
        for (const std::string& column : findMuscleColumns(t, "excitation")) { // each muscle's
            figure.panels[1].series.push_back(
                {std::string(name) + (column == "excitation" ? "" : ", " + column), time,
                 t.getColumn(column)});
        }
    }
    return figure;
}

} // namespace

int runPendulumCommand(const PendulumCommandOptions& options) {
    const ModelSpec spec = loadModel(options);
    PendulumDropOptions test;
    test.coordinate = options.coordinate;
    test.release_rad = options.release_deg / kRadToDeg;
    test.duration_s = options.duration_s;
    test.keep_excitations = !options.excitations.empty();
    test.swing_threshold_rad = options.swing_threshold_deg / kRadToDeg;
    test.simulation = options.simulation;

    checkPendulumDrop(spec, test); // bad input refused before anything is written
    const std::filesystem::path directory = prepareOutputFolder(options);
    const PendulumDropResult result = runPendulumDrop(spec, test);

    const std::string title = "Pendulum test of " + spec.name + " (" + options.model_path + ")";
    std::vector<std::string> written;
    for (const auto& [name, run] :
         {std::pair<const char*, const PendulumRun*>{"passive", &result.passive},
          {"reflex", &result.reflex}}) {
        const std::string path =
            (directory / ("pendulum_" + std::string(name) + "." + options.format)).string();
        io::writeResultTable(run->result, path, title, describeProvenance(options.model_path));
        written.push_back(path);
    }
    const std::string summary = formatSummary(result, title, options.release_deg);
    const std::string md = (directory / "pendulum_summary.md").string();
    io::writeTextFileAtomically(md, summary);
    written.push_back(md);
    if (io::isGnuplotAvailable()) {
        const std::string png = (directory / "pendulum.png").string();
        io::renderPng(pendulumFigure(result, title), png);
        written.push_back(png);
    }
    std::printf("\n%s\n", summary.c_str());
    for (const std::string& path : written) {
        std::printf("wrote %s\n", path.c_str());
    }
    for (const auto& [name, run] :
         {std::pair<const char*, const PendulumRun*>{"passive", &result.passive},
          {"reflex", &result.reflex}}) {
        if (!run->result.completed) {
            std::fprintf(stderr, "musclesim: error: the %s run: %s\n", name,
                         run->result.failure_message.c_str());
            return 3;
        }
    }
    return 0;
}

namespace {

CommandAction addPendulumOptions(CLI::App& command) {
    auto parsed = std::make_shared<OptionsAndIntegrationChoice<PendulumCommandOptions>>();
    PendulumCommandOptions& options = parsed->options;
    addClinicalTestOptions(command, options, parsed->choice);
    command.add_option("--release", options.release_deg, "The angle let go from [deg]")
        ->check(finiteDegrees())
        ->required();
    command.add_option("--duration", options.duration_s, "Simulated time after the release [s]")
        ->check(positiveSeconds())
        ->capture_default_str();
    command
        .add_option("--swing-threshold", options.swing_threshold_deg,
                    "Smallest half-swing counted [deg]")
        ->check(positiveNumber())
        ->capture_default_str();
    return [parsed] {
        parsed->choice.applyTo(parsed->options.simulation.integrator,
                               parsed->options.activation_formulation);
        return runPendulumCommand(parsed->options);
    };
}

} // namespace

const Command kPendulumCommand{
    "pendulum",
    "The pendulum (drop) test: the joint let go at rest from --release under the model's gravity "
    "with the muscles relaxed, once with the model's reflexes removed and once with them; writes "
    "both runs, a summary (first swing, number of swings, resting angle) and a figure into "
    "--out-dir. Pose the other joints with --set (e.g. the study arm's upper arm horizontal: "
    "--set /jointset/shoulder/shoulder_coord_0.default_value=-1.5708)",
    addPendulumOptions};

} // namespace musclesim::app
