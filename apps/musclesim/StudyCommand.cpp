#include "StudyCommand.h"

#include "CommandLineOptions.h"
#include <memory>

#include "Outputs.h"
#include "Provenance.h"
#include "StudySpasticity.h"
#include "musclesim/base/NumberText.h"
#include "musclesim/io/Animation.h"
#include "musclesim/io/AtomicFile.h"
#include "musclesim/io/OsimReader.h"
#include "musclesim/io/Plot.h"
#include "musclesim/io/ResultTable.h"
#include "musclesim/io/Sto.h"
#include "musclesim/model/ArmModels.h"
#include "musclesim/simulation/TrajectoryStatistics.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <unistd.h>

namespace musclesim::app {

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
constexpr double kReportTimes_s[] = {0.0, 0.5, 1.0, 3.0, 5.0, 10.0};

/// What the study's text reports for each simulation (its Section III; angles in its own,
/// unstated convention).
struct WhatTheStudyReports {
    const char* minimum_angle;
    const char* other_angle;
    const char* final_angle;
    const char* maximum_force;
};
constexpr std::array<WhatTheStudyReports, 3> kReported = {{
    {"65° at 3 s", "74° at 0.5 s (called its maximum)", "66°", "9.4 N at 0.1 s"},
    {"67° at 0.3 s", "74° at 0.5 s", "66°", "9.4 N at 0.1 s"},
    {"59° at ~0.2 s", "73°", "66°", "16.7 N at 0.4 s"},
}};

struct RunSummary {
    int simulation;
    StepExcitation::Parameters step;
    ColumnExtremes angle_rad, force_N;
    double final_angle_rad;
    double stopped_at_s; ///< NaN when the run reached 10 s
};

void printSummary(const RunSummary& s, const SimulationResult& result) {
    const Trajectory& t = result.trajectory;
    std::printf("Simulation %d: excitation %.2g -> %.2g over [%g, %g] s\n", s.simulation,
                s.step.start_value, s.step.end_value, s.step.transition_start_time_s,
                s.step.transition_end_time_s);
    std::printf("  %8s %14s %14s %16s\n", "t [s]", "elbow [rad]", "elbow [deg]", "fiber force [N]");
    for (double time : kReportTimes_s) {
        const double angle = valueAtTime(t, "elbow_angle", time);
        std::printf("  %8.1f %14.6f %14.3f %16.4f\n", time, angle, angle * kRadToDeg,
                    valueAtTime(t, "fiber_force", time));
    }
    std::printf("  elbow angle: min %.3f deg at %.2f s, max %.3f deg at %.2f s\n",
                s.angle_rad.minimum * kRadToDeg, s.angle_rad.minimum_time_s,
                s.angle_rad.maximum * kRadToDeg, s.angle_rad.maximum_time_s);
    std::printf("  fiber force: min %.4f N at %.2f s, max %.4f N at %.2f s\n", s.force_N.minimum,
                s.force_N.minimum_time_s, s.force_N.maximum, s.force_N.maximum_time_s);
    std::printf("  %s\n\n", describeStatistics(result).c_str());
}

void writeMarkdownSummary(const std::vector<RunSummary>& runs, const std::filesystem::path& path,
                          const StudyOptions& options, const std::string& appendix) {
    std::ostringstream out;
    char line[512];
    out << "# The study's three simulations, musclesim (OpenSim 4.5.2 physics)\n\n";
    out << "Integrator " << describeIntegratorChoice(options.integrator, options.accuracy)
        << ", outputs every 10 ms. Elbow angle: 0 = forearm hanging along the humerus, positive "
           "= flexion; every run starts at 90°.\n\n";
    out << "| simulation (t0, t1, u0, u1) | min elbow angle | max elbow angle | final angle (10 s) "
           "| max fiber force |\n|---|---|---|---|---|\n";
    for (const RunSummary& r : runs) {
        if (!std::isnan(r.stopped_at_s)) {
            std::snprintf(
                line, sizeof line,
                "| %d (%g, %g, %g, %g) | stopped at t = %s s (why: study_sim%d.csv.error) "
                "| | | |\n",
                r.simulation, r.step.transition_start_time_s, r.step.transition_end_time_s,
                r.step.start_value, r.step.end_value, formatNumber(r.stopped_at_s).c_str(),
                r.simulation);
            out << line;
            continue;
        }
        std::snprintf(
            line, sizeof line,
            "| %d (%g, %g, %g, %g) | %.2f° at %.2f s | %.2f° at %.2f s | %.2f° | %.2f N at "
            "%.2f s |\n",
            r.simulation, r.step.transition_start_time_s, r.step.transition_end_time_s,
            r.step.start_value, r.step.end_value, r.angle_rad.minimum * kRadToDeg,
            r.angle_rad.minimum_time_s, r.angle_rad.maximum * kRadToDeg, r.angle_rad.maximum_time_s,
            r.final_angle_rad * kRadToDeg, r.force_N.maximum, r.force_N.maximum_time_s);
        out << line;
    }
    out << "\n## What the study reports (its Section III, in its own angle convention)\n\n";
    out << "| simulation | minimum angle | another angle it reports | final angle | maximum force "
           "|\n"
           "|---|---|---|---|---|\n";
    for (std::size_t k = 0; k < kReported.size(); ++k) {
        out << "| " << k + 1 << " | " << kReported[k].minimum_angle << " | "
            << kReported[k].other_angle << " | " << kReported[k].final_angle << " | "
            << kReported[k].maximum_force << " |\n";
    }
    out << "\nThe study states neither its angle convention nor its frames, and a 109 N muscle "
           "that reaches only 9.4 N cannot be recovered from the parameters it gives, so these "
           "runs reproduce the study as described, not as reported (see the README).\n";
    out << appendix;
    io::writeTextFileAtomically(path.string(), out.str());
}

io::Figure combinedFigure(const std::vector<Trajectory>& runs) {
    io::Figure figure;
    figure.title = "The study's three simulations (cf. its Fig. 2)";
    figure.x_label = "time [s]";
    figure.panels = {{"excitation", {}}, {"elbow angle [deg]", {}}, {"fiber force [N]", {}}};
    for (std::size_t k = 0; k < runs.size(); ++k) {
        const std::string label = "simulation " + std::to_string(k + 1);
        const auto t = runs[k].getColumn("time");
        auto degrees = runs[k].getColumn("elbow_angle");
        for (double& v : degrees) {
            v *= kRadToDeg;
        }
        figure.panels[0].series.push_back({label, t, runs[k].getColumn("excitation")});
        figure.panels[1].series.push_back({label, t, degrees});
        figure.panels[2].series.push_back({label, t, runs[k].getColumn("fiber_force")});
    }
    return figure;
}

} // namespace

std::string defaultStudyModelPath() {
    // Relative to the program's parent folder (CMake's CMAKE_INSTALL_DATADIR, "share").
    const std::string kBesideTheProgram = MUSCLESIM_MODELS_BESIDE_PROGRAM "/study_arm.osim";
    char exe[4096] = {};
    const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n <= 0) {
        return kBesideTheProgram; // no /proc: relative to the working folder, named in any error
    }
    return (std::filesystem::path(std::string(exe, static_cast<std::size_t>(n)))
                .parent_path()
                .parent_path() /
            kBesideTheProgram)
        .string();
}

/// Frames at 0, 1, 2, 3 and 6 s of simulation 1 (start, the rise, the peak, the settling).
std::vector<std::size_t> stillFramesOf(const io::Animation& animation) {
    std::vector<std::size_t> frames;
    for (double t_s : {0.0, 1.0, 2.0, 3.0, 6.0}) {
        const auto k = static_cast<std::size_t>(std::lround(t_s / animation.frame_interval_s));
        if (k < animation.frames.size()) {
            frames.push_back(k);
        }
    }
    return frames;
}

int runStudy(const StudyOptions& options) {
    const std::filesystem::path directory(options.output_directory);
    std::filesystem::create_directories(directory);
    const ModelSpec arm = io::readOsimFile(options.model_path);
    if (arm.muscles.size() != 1) {
        throw std::invalid_argument("--model " + options.model_path +
                                    ": the study's arm has one "
                                    "muscle; this model has " +
                                    std::to_string(arm.muscles.size()) +
                                    " (use `musclesim run` for it)");
    }
    std::printf("musclesim study: biceps flexing a humerus/radius arm (%s), Millard 2012 muscle "
                "with OpenSim 4.5.2 physics, integrator %s\n",
                options.model_path.c_str(),
                describeIntegratorChoice(options.integrator, options.accuracy).c_str());
    std::printf("Elbow angle: 0 = forearm hanging along the humerus, positive = flexion; start "
                "90 deg.\n\n");
    int exit_code = 0;
    std::vector<RunSummary> summaries;
    std::vector<Trajectory> trajectories;
    for (int simulation = 1; simulation <= 3; ++simulation) {
        ModelSpec spec = arm;
        const StepExcitation::Parameters step = studyExcitation(simulation);
        spec.setEveryExcitation(std::make_shared<StepExcitation>(step));
        if (options.activation_formulation) {
            spec.setEveryActivationFormulation(*options.activation_formulation);
        }
        const BuiltModel model(spec);
        SimulationOptions simulation_options;
        simulation_options.accuracy = options.accuracy;
        simulation_options.integrator = options.integrator;
        simulation_options.output_interval_s = options.output_interval_s;
        const SimulationResult result = simulate(model, simulation_options);
        const std::string stem = "study_sim" + std::to_string(simulation);
        io::writeResultTable(result, (directory / (stem + ".sto")).string(), stem,
                             describeProvenance(options.model_path));
        io::writeResultTable(result, (directory / (stem + ".csv")).string(), stem);
        if (!result.completed) {
            std::fprintf(stderr, "musclesim: simulation %d failed: %s (rows so far in %s)\n",
                         simulation, result.failure_message.c_str(),
                         (directory / (stem + ".csv")).c_str());
            exit_code = 3; // as `run`: a simulation stopped early, its rows are written
            summaries.push_back({simulation, step, {}, {}, 0.0, result.stopped_at_s});
            continue;
        }
        const Trajectory& t = result.trajectory;
        RunSummary summary{simulation,
                           step,
                           findExtremes(t, "elbow_angle"),
                           findExtremes(t, "fiber_force"),
                           t.getColumn("elbow_angle").back(),
                           std::nan("")};
        printSummary(summary, result);
        summaries.push_back(summary);
        trajectories.push_back(t);
        char title[160];
        std::snprintf(
            title, sizeof title,
            "Simulation %d: excitation %g -> %g over [%g, %g] s (cf. the study's Fig. %d)",
            simulation, step.start_value, step.end_value, step.transition_start_time_s,
            step.transition_end_time_s, simulation + 3);
        io::renderPng(makeRunFigure(t, title), (directory / (stem + ".png")).string());
        if (simulation == 1) { // the study's Fig. 3 shows the model; this shows it moving
            const io::Animation animation = io::makeArmAnimation(model, t, title);
            io::renderAnimatedGif(animation, (directory / "study_sim1.gif").string());
            io::renderFrameStrip(animation, stillFramesOf(animation),
                                 (directory / "study_sim1_frames.png").string());
        }
    }
    if (trajectories.size() == 3) {
        io::renderPng(combinedFigure(trajectories), (directory / "study_combined.png").string());
    }
    // The spasticity section: the study's closing proposal, a patient with spasticity.
    const SpasticityReport spasticity = runStudySpasticity(arm, options, directory);
    std::printf("%s\n", spasticity.markdown.c_str());
    if (!spasticity.completed) {
        std::fprintf(stderr, "musclesim: a spasticity run stopped early (see study_summary.md)\n");
        exit_code = 3;
    }
    writeMarkdownSummary(summaries, directory / "study_summary.md", options, spasticity.markdown);
    if (exit_code == 0) {
        std::printf("Wrote into %s/: study_sim{1,2,3}.{sto,csv,png}, study_combined.png, "
                    "study_sim1.gif (the arm moving), study_sim1_frames.png, study_summary.md, "
                    "and for spasticity: study_sim1_{healthy,spastic}.csv, study_spasticity.png, "
                    "study_stretch_* (the stretch test: tables, summary, figures)\n",
                    directory.c_str());
    } else {
        std::printf("Wrote into %s/: study_sim{1,2,3}.{sto,csv} (a stopped run's rows so far), "
                    "a figure for each completed run, study_summary.md; no combined figure\n",
                    directory.c_str());
    }
    return exit_code;
}

namespace {

CommandAction addStudyOptions(CLI::App& command) {
    auto parsed = std::make_shared<OptionsAndIntegrationChoice<StudyOptions>>();
    StudyOptions& options = parsed->options;
    command.add_option("--out-dir", options.output_directory, "Folder for the results")
        ->capture_default_str();
    command.add_option("--model", options.model_path, "The study's arm (.osim)")
        ->capture_default_str();
    addIntegrationOptions(command, options.accuracy, parsed->choice);
    return [parsed] {
        parsed->choice.applyTo(parsed->options.integrator, parsed->options.activation_formulation);
        return runStudy(parsed->options);
    };
}

} // namespace

const Command kStudyCommand{
    "study", "Run the study's three simulations: tables, figures and a summary in results/",
    addStudyOptions};

} // namespace musclesim::app
