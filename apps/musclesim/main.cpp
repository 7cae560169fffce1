// musclesim: the command-line app. Argument parsing and dispatch only; the work is in the
// commands and the library.
//
// Exit codes, the same for every command: 0 success; 1 bad input (the message names the option,
// file or line); 3 a simulation stopped early (its rows so far are written).

#include "DemoCommand.h"
#include "ModelCommand.h"
#include "PendulumCommand.h"
#include "Provenance.h"
#include "RunCommand.h"
#include "StretchCommand.h"
#include "StudyCommand.h"
#include "SweepCommand.h"
#include "SweepMergeCommand.h"

#include "musclesim/base/NumberText.h"
#include "musclesim/io/ReflexText.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <exception>

namespace {

/// A number option's rule, stated the way the message reads: "--t-end: -1 is not allowed; it
/// must be > 0 s". (CLI11's own range checks print the double's full range, 300 digits.)
CLI::Validator numberRule(bool (*allowed)(double), const std::string& rule) {
    return CLI::Validator(
        [allowed, rule](std::string& text) -> std::string {
            const std::optional<double> value = musclesim::parseNumber(text);
            if (!value) {
                return "'" + text + "' is not a number";
            }
            if (!allowed(*value)) {
                return text + " is not allowed; it must be " + rule;
            }
            return "";
        },
        rule);
}
const CLI::Validator kPositiveSeconds =
    numberRule([](double v) { return v > 0.0 && std::isfinite(v); }, "> 0 s");
const CLI::Validator kAccuracy =
    numberRule([](double v) { return v > 0.0 && v < 1.0; }, "between 0 and 1 (exclusive)");
const CLI::Validator kPositiveCount =
    numberRule([](double v) { return v >= 1.0 && v == std::floor(v); }, "a whole number >= 1");

/// The options run, sweep and study share: duration, sampling, accuracy, integrator and the
/// activation formulation.
struct SharedSimulationOptions {
    std::string integrator = musclesim::toString(musclesim::kDefaultIntegrator);
    std::string activation_formulation;
};

void addAccuracyAndIntegrator(CLI::App& cmd, double& accuracy, SharedSimulationOptions& shared) {
    cmd.add_option("--accuracy", accuracy,
                   "Relative accuracy, in (0, 1), the same for every integrator: each is given "
                   "the tolerance at which it is at least as accurate as rk-merson (OpenSim's) at "
                   "this setting, in fiber force and joint angle (benchmarks/accuracy_study.md); "
                   "the default is OpenSim's forward-tool setting")
        ->check(kAccuracy)
        ->capture_default_str();
    cmd.add_option("--integrator", shared.integrator,
                   "auto (bs23-rosw at accuracy 1e-7 and looser, rk-merson tighter: the faster at "
                   "that accuracy), bs23-rosw (musclesim's Bogacki-Shampine switching to a "
                   "Rosenbrock-W method where the model is stiff), bs23 (without switching), or "
                   "Simbody's rk-merson (OpenSim's), rk-feldberg, rk3, cpodes")
        ->capture_default_str();
    cmd.add_option("--activation-formulation", shared.activation_formulation,
                   "Every muscle's activation dynamics: opensim45 (OpenSim 4.5.2's code, the "
                   "default), clamped_excitation (OpenSim's documentation: excitation clamped "
                   "to [a_min, 1]) or normalized_activation (the study's Eq. 2-4)");
}

void addSimulationOptions(CLI::App& cmd, musclesim::SimulationOptions& sim,
                          SharedSimulationOptions& shared, const std::string& t_end_help) {
    // OpenSim's forward-tool setting: calibrated, bs23-rosw's errors at it are no larger than
    // OpenSim's own run's (AccuracyCalibration.h).
    sim.accuracy = musclesim::kDefaultAccuracy;
    cmd.add_option("--t-end", sim.t_end_s, t_end_help)
        ->check(kPositiveSeconds)
        ->capture_default_str();
    cmd.add_option("--output-interval", sim.output_interval_s, "Sampling interval of outputs [s]")
        ->check(kPositiveSeconds)
        ->capture_default_str();
    addAccuracyAndIntegrator(cmd, sim.accuracy, shared);
}

void addSetOption(CLI::App& cmd, std::vector<std::string>& settings) {
    cmd.add_option(
        "--set", settings,
        "COMPONENT.PROPERTY=VALUE, repeatable: COMPONENT a name or path, PROPERTY an "
        "OpenSim property (nested with dots), VALUE as in the .osim (vectors "
        "space-separated), e.g. biceps.max_isometric_force=109, "
        "biceps.ActiveForceLengthCurve.minimum_value=0.1, "
        "/jointset/elbow/elbow_coord_0.default_value=1.2, radius.mass_center=\"0 0.08 0\"");
}

void addModelCommand(CLI::App& app, musclesim::app::ModelCommandOptions& options,
                     const std::string& chosen) {
    CLI::App* cmd = app.add_subcommand(
        "model", "List every property musclesim reads from a model file (defaults included), or "
                 "with --out write the model, --set settings applied, as an OpenSim 4.5.2 "
                 "document that OpenSim opens");
    if (cmd->get_name() != chosen) {
        return; // only the chosen subcommand's options are built (see main)
    }
    cmd->add_option("MODEL", options.model_path, "The .osim model file")->required();
    addSetOption(*cmd, options.settings);
    cmd->add_option("--out", options.output_path,
                    "Write the model here (.osim, in OpenSim's layout; not the input file)");
}

void addRunCommand(CLI::App& app, musclesim::app::RunOptions& run, SharedSimulationOptions& shared,
                   bool& no_equilibrate, const std::string& chosen) {
    CLI::App* cmd = app.add_subcommand(
        "run",
        "Simulate an OpenSim model file (.osim), muscles equilibrated at t = 0 as "
        "OpenSim's Manager does. By default --integrator auto (there bs23-rosw) at OpenSim's "
        "accuracy 1e-5: errors no larger than OpenSim's own run's, in a fraction of its time; "
        "--integrator rk-merson uses OpenSim's method too");
    if (cmd->get_name() != chosen) {
        return; // only the chosen subcommand's options are built (see main)
    }
    cmd->add_option("MODEL", run.model_path, "The .osim model file")->required();
    addSimulationOptions(*cmd, run.simulation, shared, "Simulated time [s]");
    cmd->add_option("--excitation", run.excitations,
                    "Replace a control, repeatable, in order: [MUSCLE=]FORM (without MUSCLE, "
                    "every muscle's), FORM one of step:T0,T1,U0,U1 (StepFunction), constant:U, "
                    "linear:T,U;T,U;... (PiecewiseLinearFunction), piecewise-constant:T,U;... "
                    "(PiecewiseConstantFunction), spline:T,U;... (SimmSpline), "
                    "sine:AMPLITUDE,OMEGA,PHASE,OFFSET (Sine, OMEGA in rad/s), "
                    "file:CONTROLS.sto[:METHOD] (a column per muscle, read as OpenSim's "
                    "PrescribedController reads it: METHOD 0 piecewise constant, 1 linear "
                    "(default), 3 cubic, 5 quintic); quote forms with ';'")
        ->expected(1)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    addSetOption(*cmd, run.settings);
    cmd->add_option("--reflex", run.reflexes, musclesim::io::reflexTextHelp())
        ->expected(1)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    cmd->add_option("--clamp-excitation", run.excitation_clamp,
                    "Bound each muscle's summed excitation (control plus reflexes): none "
                    "(OpenSim's: unbounded), unit ([0, 1]) or controls ([min_control, "
                    "max_control])")
        ->capture_default_str();
    cmd->add_option("--out", run.output_path,
                    "Write the outputs: .sto (OpenSim labels) or .csv (short names)");
    cmd->add_option("--plot", run.plot_path,
                    "Write a figure (excitation, joint angle, fiber force) as PNG");
    cmd->add_option("--motion", run.motion_path,
                    "Write the joint angles as an OpenSim motion file (.mot, degrees) that "
                    "OpenSim's GUI plays on the same model (File > Load Motion)");
    cmd->add_option("--animate", run.animation_path,
                    "Write an animated GIF of the arm moving (bodies, joints, each muscle's path "
                    "coloured by its activation; time and joint angles), one frame per 40 ms");
    cmd->add_option("--stills", run.stills_path,
                    "Write five frames of that animation side by side as a PNG (a still for a "
                    "report)");
    cmd->add_flag("--no-equilibrate", no_equilibrate,
                  "Start from the file's default_fiber_length instead of the static equilibrium");
}

void addSweepCommand(CLI::App& app, musclesim::app::SweepCommandOptions& options,
                     SharedSimulationOptions& shared, const std::string& chosen) {
    CLI::App* cmd = app.add_subcommand(
        "sweep", "Run a model many times over a list (--runs) and/or grid (--grid) of parameter "
                 "sets, on several threads, optionally one shard of a larger sweep");
    if (cmd->get_name() != chosen) {
        return; // only the chosen subcommand's options are built (see main)
    }
    musclesim::sweep::SweepOptions& sweep = options.sweep;
    cmd->add_option("MODEL", sweep.model_path, "The .osim model file")->required();
    cmd->add_option(
        "--runs", options.runs_file,
        "CSV of runs: a header of --set names (e.g. biceps.max_isometric_force), "
        "excitation, t_end; one run per row (quote excitations: \"step:0.5,3,0.3,1\"); an "
        "empty field keeps the model's value, or --excitation's and --t-end's");
    cmd->add_option("--grid", options.grids,
                    "NAME=START:STOP:COUNT, repeatable: COUNT values of a --set name; the runs are "
                    "the cross product (with --runs, of its rows too)");
    cmd->add_option("--threads", sweep.threads, "Worker threads, one Simbody system each")
        ->check(kPositiveCount)
        ->capture_default_str();
    cmd->add_option("--shard", options.shard,
                    "K/N: run only the K-th of N contiguous slices (for job arrays)")
        ->capture_default_str();
    cmd->add_option("--out-dir", sweep.output_directory,
                    "Folder for the summary (summary.csv, summary_shard_K_of_N.csv for a shard), "
                    "the completion record, the manifest and runs/<n/1000>/run_<n>.csv; the "
                    "shards of a sweep may share it")
        ->capture_default_str();
    cmd->add_flag("--resume", options.resume,
                  "Run only the runs of the shard missing from its completion record in --out-dir "
                  "(after a kill, preemption or time-out; runs that failed are not run again)");
    cmd->add_option("--save", options.save,
                    "summary (only each run's summary line) or full (also each run's table)")
        ->check(CLI::IsMember({"summary", "full"}))
        ->capture_default_str();
    cmd->add_option("--columns", options.columns,
                    "NAME,...: the outputs each run's table keeps, time always first (names as "
                    "run's .csv header, e.g. elbow_angle,fiber_force); default all");
    addSimulationOptions(*cmd, sweep.simulation, shared,
                         "Simulated time [s] (a t_end column overrides)");
    cmd->add_option(
        "--excitation", sweep.excitation,
        "Every run's excitation unless its row gives one: [MUSCLE=]FORM as run's --excitation");
}

void addSweepMergeCommand(CLI::App& app, musclesim::app::SweepMergeOptions& options,
                          const std::string& chosen) {
    CLI::App* cmd = app.add_subcommand(
        "sweep-merge", "Combine the shards of one sweep (the --out-dir folders of its "
                       "--shard K/N runs) into the summary.csv one process would write, checking "
                       "that every run is there exactly once and all shards are of one sweep");
    if (cmd->get_name() != chosen) {
        return; // only the chosen subcommand's options are built (see main)
    }
    cmd->add_option("DIR", options.folders, "Folders holding the shards' outputs")->required();
    cmd->add_option("--out-dir", options.output_directory,
                    "Folder for the merged summary.csv and its manifest sweep.txt (may be one "
                    "of DIR)")
        ->required();
}

const CLI::Validator kNonNegativeSeconds =
    numberRule([](double v) { return v >= 0.0 && std::isfinite(v); }, ">= 0 s");
const CLI::Validator kFiniteDegrees =
    numberRule([](double v) { return std::isfinite(v); }, "a finite angle in degrees");

/// What stretch and pendulum share: the model (--set, --reflex, a background --excitation,
/// --clamp-excitation), the moved coordinate, the output folder and format, sampling and
/// integration.
void addClinicalTestOptions(CLI::App& cmd, musclesim::app::ClinicalTestOptions& options,
                            SharedSimulationOptions& shared) {
    cmd.add_option("MODEL", options.model_path, "The .osim model file")->required();
    addSetOption(cmd, options.settings);
    cmd.add_option("--reflex", options.reflexes, musclesim::io::reflexTextHelp())
        ->expected(1)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    cmd.add_option("--excitation", options.excitations,
                   "A background excitation, repeatable: [MUSCLE=]FORM as run's --excitation "
                   "(with it every muscle keeps the model's control, those given replaced; "
                   "without, every muscle is relaxed: excitation 0)")
        ->expected(1)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    cmd.add_option("--clamp-excitation", options.excitation_clamp,
                   "Bound each muscle's summed excitation: none, unit ([0, 1]) or controls")
        ->capture_default_str();
    cmd.add_option("--coordinate", options.coordinate,
                   "The coordinate moved (default: the model's only unlocked one)");
    cmd.add_option("--out-dir", options.output_directory, "Folder for the tables and figures")
        ->capture_default_str();
    cmd.add_option("--format", options.format, "The runs' tables: csv or sto")
        ->capture_default_str();
    options.simulation.output_interval_s = musclesim::kClinicalTestOutputInterval_s;
    cmd.add_option("--output-interval", options.simulation.output_interval_s,
                   "Sampling interval of outputs [s]")
        ->check(kPositiveSeconds)
        ->capture_default_str();
    options.simulation.accuracy = musclesim::kDefaultAccuracy; // as run's default
    addAccuracyAndIntegrator(cmd, options.simulation.accuracy, shared);
}

void addStretchCommand(CLI::App& app, musclesim::app::StretchCommandOptions& options,
                       SharedSimulationOptions& shared, const std::string& chosen) {
    CLI::App* cmd = app.add_subcommand(
        "stretch",
        "The virtual clinical stretch test: a motor moves the relaxed joint from --from to --to "
        "at each of --speeds (ramp-and-hold with smooth corners), once with the model's "
        "reflexes removed (passive) and once with them; writes per speed the table of outputs "
        "and torques, a summary (onset angle, peak and plateau reflex torque per speed, and the "
        "onset angle regressed on speed: TSRT and mu) and figures into --out-dir. The arm moves "
        "in a horizontal plane (gravity off) unless --gravity");
    if (cmd->get_name() != chosen) {
        return; // only the chosen subcommand's options are built (see main)
    }
    addClinicalTestOptions(*cmd, options, shared);
    cmd->add_option("--speeds", options.speeds_degps,
                    "Stretch speeds [deg/s], comma-separated, each > 0")
        ->capture_default_str();
    cmd->add_option("--from", options.from_deg, "The angle held first [deg]")
        ->check(kFiniteDegrees)
        ->capture_default_str();
    cmd->add_option("--to", options.to_deg, "The angle held last [deg] (the stretched end)")
        ->check(kFiniteDegrees)
        ->capture_default_str();
    cmd->add_option("--hold-before", options.hold_before_s, "Time held at --from first [s]")
        ->check(kNonNegativeSeconds)
        ->capture_default_str();
    cmd->add_option("--hold-after", options.hold_after_s, "Time held at --to after the move [s]")
        ->check(kNonNegativeSeconds)
        ->capture_default_str();
    cmd->add_option("--corner", options.corner_s,
                    "Duration of each smooth corner of the ramp [s] (speed follows 3x^2 - 2x^3)")
        ->check(kPositiveSeconds)
        ->capture_default_str();
    cmd->add_flag("--gravity", options.gravity,
                  "Keep the model's gravity (default: off, a horizontal-plane test)");
    cmd->add_option("--onset-threshold", options.onset_threshold,
                    "Summed reflex excitation that marks the reflex onset, as an EMG threshold")
        ->check(numberRule([](double v) { return v > 0.0 && std::isfinite(v); }, "> 0"))
        ->capture_default_str();
}

void addPendulumCommand(CLI::App& app, musclesim::app::PendulumCommandOptions& options,
                        SharedSimulationOptions& shared, const std::string& chosen) {
    CLI::App* cmd = app.add_subcommand(
        "pendulum",
        "The pendulum (drop) test: the joint let go at rest from --release under the model's "
        "gravity with the muscles relaxed, once with the model's reflexes removed and once with "
        "them; writes both runs, a summary (first swing, number of swings, resting angle) and a "
        "figure into --out-dir. Pose the other joints with --set (e.g. the study arm's upper arm "
        "horizontal: --set /jointset/shoulder/shoulder_coord_0.default_value=-1.5708)");
    if (cmd->get_name() != chosen) {
        return; // only the chosen subcommand's options are built (see main)
    }
    addClinicalTestOptions(*cmd, options, shared);
    cmd->add_option("--release", options.release_deg, "The angle let go from [deg]")
        ->check(kFiniteDegrees)
        ->required();
    cmd->add_option("--duration", options.duration_s, "Simulated time after the release [s]")
        ->check(kPositiveSeconds)
        ->capture_default_str();
    cmd->add_option("--swing-threshold", options.swing_threshold_deg,
                    "Smallest half-swing counted [deg]")
        ->check(numberRule([](double v) { return v > 0.0 && std::isfinite(v); }, "> 0"))
        ->capture_default_str();
}

/// Applies the shared options that are not SimulationOptions fields.
std::optional<musclesim::ActivationFormulation>
activationFormulationOf(const SharedSimulationOptions& shared) {
    if (shared.activation_formulation.empty()) {
        return std::nullopt;
    }
    return musclesim::parseActivationFormulation(shared.activation_formulation);
}

} // namespace

int main(int argc, char** argv) {
    musclesim::app::recordCommandLine(argc, argv);
    CLI::App app{"musclesim: Millard 2012 equilibrium muscles with first-order activation "
                 "dynamics on Simbody, matching OpenSim 4.5.2. Exit codes: 0 success, 1 bad "
                 "input, 3 a simulation stopped early (the rows so far are written)"};
    app.require_subcommand(1);
    // Only the subcommand named first on the command line gets its options built: the others
    // are listed by name and description (all the top-level --help shows), and a first word
    // that names none is an error whatever options they have. Building every subcommand's
    // options took CLI11 ~1 M instructions, 3% of a default run.
    const std::string chosen = argc > 1 ? argv[1] : "";

    musclesim::app::RunOptions run_options;
    SharedSimulationOptions run_shared;
    bool no_equilibrate = false;
    addRunCommand(app, run_options, run_shared, no_equilibrate, chosen);

    musclesim::app::ModelCommandOptions model_options;
    addModelCommand(app, model_options, chosen);

    musclesim::app::SweepCommandOptions sweep_options;
    SharedSimulationOptions sweep_shared;
    addSweepCommand(app, sweep_options, sweep_shared, chosen);

    musclesim::app::SweepMergeOptions merge_options;
    addSweepMergeCommand(app, merge_options, chosen);

    musclesim::app::StretchCommandOptions stretch_options;
    SharedSimulationOptions stretch_shared;
    addStretchCommand(app, stretch_options, stretch_shared, chosen);

    musclesim::app::PendulumCommandOptions pendulum_options;
    SharedSimulationOptions pendulum_shared;
    addPendulumCommand(app, pendulum_options, pendulum_shared, chosen);

    musclesim::app::StudyOptions study_options;
    SharedSimulationOptions study_shared;
    CLI::App* study = app.add_subcommand(
        "study", "Run the study's three simulations: tables, figures and a summary in results/");
    if (chosen == "study") {
        study->add_option("--out-dir", study_options.output_directory, "Folder for the results")
            ->capture_default_str();
        study->add_option("--model", study_options.model_path, "The study's arm (.osim)")
            ->capture_default_str();
        addAccuracyAndIntegrator(*study, study_options.accuracy, study_shared);
    }

    musclesim::app::DemoOptions demo_options;
    CLI::App* demo = app.add_subcommand(
        "demo", "Print and tabulate activation step responses and the Millard curves");
    if (chosen == "demo") {
        demo->add_option("--out-dir", demo_options.output_directory,
                         "Folder for demo_activation.csv and demo_curves.csv")
            ->capture_default_str();
    }

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // CLI11 prints help (exit 0) or the error; every error is bad input, exit code 1.
        return app.exit(e) == 0 ? 0 : 1;
    }
    try {
        if (app.got_subcommand("run")) {
            run_options.simulation.integrator =
                musclesim::parseIntegratorKind(run_shared.integrator);
            run_options.simulation.equilibrate = !no_equilibrate;
            run_options.activation_formulation = activationFormulationOf(run_shared);
            return musclesim::app::runModel(run_options);
        }
        if (app.got_subcommand("model")) {
            return musclesim::app::runModelCommand(model_options);
        }
        if (app.got_subcommand("sweep")) {
            sweep_options.sweep.simulation.integrator =
                musclesim::parseIntegratorKind(sweep_shared.integrator);
            sweep_options.sweep.activation_formulation = activationFormulationOf(sweep_shared);
            return musclesim::app::runSweepCommand(sweep_options);
        }
        if (app.got_subcommand("sweep-merge")) {
            return musclesim::app::runSweepMergeCommand(merge_options);
        }
        if (app.got_subcommand("stretch")) {
            stretch_options.simulation.integrator =
                musclesim::parseIntegratorKind(stretch_shared.integrator);
            stretch_options.activation_formulation = activationFormulationOf(stretch_shared);
            return musclesim::app::runStretchCommand(stretch_options);
        }
        if (app.got_subcommand("pendulum")) {
            pendulum_options.simulation.integrator =
                musclesim::parseIntegratorKind(pendulum_shared.integrator);
            pendulum_options.activation_formulation = activationFormulationOf(pendulum_shared);
            return musclesim::app::runPendulumCommand(pendulum_options);
        }
        if (study->parsed()) {
            study_options.integrator = musclesim::parseIntegratorKind(study_shared.integrator);
            study_options.activation_formulation = activationFormulationOf(study_shared);
            return musclesim::app::runStudy(study_options);
        }
        if (demo->parsed()) {
            return musclesim::app::runDemo(demo_options);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "musclesim: error: %s\n", e.what());
        return 1;
    }
    return 1;
}
