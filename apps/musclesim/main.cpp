// musclesim: the command-line app. Argument parsing and dispatch only; the work is in the
// commands and the library.

#include "DemoCommand.h"
#include "RunCommand.h"
#include "StudyCommand.h"
#include "SweepCommand.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

namespace {

/// The options run and sweep share: duration, sampling, accuracy and integrator.
void addSimulationOptions(CLI::App& cmd, musclesim::SimulationOptions& sim, std::string& integrator,
                          const std::string& t_end_help) {
    // With bs23-rosw, 1e-7 is the cheapest setting whose errors stay below OpenSim's own at its
    // forward-tool setting 1e-5 (benchmarks/RESULTS.md); rk-merson at 1e-5 repeats OpenSim.
    sim.accuracy = 1e-7;
    cmd.add_option("--t-end", sim.t_end_s, t_end_help)
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd.add_option("--output-interval", sim.output_interval_s, "Sampling interval of outputs [s]")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd.add_option("--accuracy", sim.accuracy, "Integrator relative accuracy, in (0, 1)")
        ->check(CLI::Range(1e-15, 0.999999))
        ->capture_default_str();
    cmd.add_option("--integrator", integrator,
                   "bs23-rosw (musclesim's Bogacki-Shampine switching to a Rosenbrock-W method "
                   "where the model is stiff), bs23 (without switching), or Simbody's rk-merson "
                   "(OpenSim's), rk-feldberg, rk3, cpodes")
        ->capture_default_str();
}

void addRunCommand(CLI::App& app, musclesim::app::RunOptions& run, std::string& integrator,
                   bool& no_equilibrate) {
    CLI::App* cmd = app.add_subcommand(
        "run", "Simulate an OpenSim model file (.osim), muscles equilibrated at t = 0 as "
               "OpenSim's Manager does. By default with bs23-rosw at accuracy 1e-7: closer to "
               "the exact solution than OpenSim's own run at its 1e-5, at a tenth of its time; "
               "--integrator rk-merson --accuracy 1e-5 repeats OpenSim step for step");
    cmd->add_option("MODEL", run.model_path, "The .osim model file")->required();
    addSimulationOptions(*cmd, run.simulation, integrator, "Simulated time [s]");
    cmd->add_option("--excitation", run.excitation,
                    "Replace every muscle's control: step:T0,T1,U0,U1 (OpenSim StepFunction) or "
                    "constant:U");
    cmd->add_option(
        "--set", run.settings,
        "COMPONENT.PROPERTY=VALUE, repeatable: COMPONENT a name or path, PROPERTY an "
        "OpenSim property (nested with dots), VALUE as in the .osim (vectors "
        "space-separated), e.g. biceps.max_isometric_force=109, "
        "biceps.ActiveForceLengthCurve.minimum_value=0.1, "
        "/jointset/elbow/elbow_coord_0.default_value=1.2, radius.mass_center=\"0 0.08 0\"");
    cmd->add_option("--out", run.output_path,
                    "Write the outputs: .sto (OpenSim labels) or .csv (short names)");
    cmd->add_option("--plot", run.plot_path,
                    "Write a figure (excitation, joint angle, fiber force) as PNG");
    cmd->add_flag("--no-equilibrate", no_equilibrate,
                  "Start from the file's default_fiber_length instead of the static equilibrium");
}

void addSweepCommand(CLI::App& app, musclesim::app::SweepOptions& sweep, std::string& integrator) {
    CLI::App* cmd = app.add_subcommand(
        "sweep", "Run a model many times over a list (--runs) and/or grid (--grid) of parameter "
                 "sets, on several threads, optionally one shard of a larger sweep");
    cmd->add_option("MODEL", sweep.model_path, "The .osim model file")->required();
    cmd->add_option("--runs", sweep.runs_file,
                    "CSV of runs: a header of --set names (e.g. biceps.max_isometric_force), "
                    "excitation, t_end; one run per row (quote excitations: \"step:0.5,3,0.3,1\")");
    cmd->add_option("--grid", sweep.grids,
                    "NAME=START:STOP:COUNT, repeatable: COUNT values of a --set name; the runs are "
                    "the cross product (with --runs, of its rows too)");
    cmd->add_option("--threads", sweep.threads, "Worker threads, one Simbody system each")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--shard", sweep.shard,
                    "K/N: run only the K-th of N contiguous slices (for job arrays)")
        ->capture_default_str();
    cmd->add_option("--out-dir", sweep.output_directory, "Folder for run_<n>.csv and summary.csv")
        ->capture_default_str();
    addSimulationOptions(*cmd, sweep.simulation, integrator,
                         "Simulated time [s] (a t_end column overrides)");
    cmd->add_option(
        "--excitation", sweep.excitation,
        "Every run's excitation unless its row gives one: step:T0,T1,U0,U1 or constant:U");
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"musclesim: Millard 2012 equilibrium muscles with first-order activation "
                 "dynamics on Simbody, matching OpenSim 4.5.2"};
    app.require_subcommand(1);

    musclesim::app::RunOptions run_options;
    std::string integrator = "bs23-rosw";
    bool no_equilibrate = false;
    addRunCommand(app, run_options, integrator, no_equilibrate);

    musclesim::app::SweepOptions sweep_options;
    std::string sweep_integrator = "bs23-rosw";
    addSweepCommand(app, sweep_options, sweep_integrator);

    musclesim::app::StudyOptions study_options;
    CLI::App* study = app.add_subcommand(
        "study", "Run the study's three simulations: tables, figures and a summary in results/");
    study->add_option("--out-dir", study_options.output_directory, "Folder for the results")
        ->capture_default_str();
    study->add_option("--model", study_options.model_path, "The study's arm (.osim)")
        ->capture_default_str();
    study->add_option("--accuracy", study_options.accuracy, "Integrator accuracy")
        ->check(CLI::Range(1e-15, 0.999999))
        ->capture_default_str();
    std::string study_integrator = "bs23-rosw";
    study->add_option("--integrator", study_integrator, "As for run")->capture_default_str();

    musclesim::app::DemoOptions demo_options;
    CLI::App* demo = app.add_subcommand(
        "demo", "Print and tabulate activation step responses and the Millard curves");
    demo->add_option("--out-dir", demo_options.output_directory,
                     "Folder for demo_activation.csv and demo_curves.csv")
        ->capture_default_str();

    CLI11_PARSE(app, argc, argv);
    try {
        if (app.got_subcommand("run")) {
            run_options.simulation.integrator = musclesim::app::parseIntegrator(integrator);
            run_options.simulation.equilibrate = !no_equilibrate;
            return musclesim::app::runModel(run_options);
        }
        if (app.got_subcommand("sweep")) {
            sweep_options.simulation.integrator = musclesim::app::parseIntegrator(sweep_integrator);
            return musclesim::app::runSweep(sweep_options);
        }
        if (study->parsed()) {
            study_options.integrator = musclesim::app::parseIntegrator(study_integrator);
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
