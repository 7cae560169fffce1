#include "ForwardCommand.h"

#include "CommandLineOptions.h"
#include "Outputs.h"

#include "musclesim/io/ForwardTool.h"

#include <unistd.h>

#include <cstdio>
#include <memory>

namespace musclesim::app {

int runForwardCommand(const ForwardCommandOptions& options) {
    io::ForwardSetup setup = io::readForwardSetup(options.setup_path);
    if (options.results_directory) {
        setup.results_directory = *options.results_directory;
    }
    io::ForwardToolOptions tool;
    for (const std::string& text : options.settings) {
        tool.settings.push_back(io::parsePropertySetting(text));
    }
    tool.allow_missing_states = options.allow_missing_states;
    tool.integrator = parseIntegratorKind(options.integrator);
    const bool terminal = isatty(fileno(stderr)) != 0;
    if (terminal) {
        auto last_percent = std::make_shared<int>(-1);
        tool.progress = [last_percent](double t, double t_end) {
            const int percent = static_cast<int>(100.0 * t / t_end);
            if (percent != *last_percent) {
                *last_percent = percent;
                std::fprintf(stderr, "\r  t = %8.4f / %.4f s (%3d%%)", t, t_end, percent);
                std::fflush(stderr);
            }
        };
    }
    std::printf("forward %s: model %s, t = %g to %g s, %s at tolerance %g, %d controller(s) "
                "added, initial states %s\n",
                setup.name.c_str(), setup.model_file.c_str(), setup.initial_time_s,
                setup.final_time_s, options.integrator.c_str(), setup.error_tolerance,
                setup.num_controllers,
                setup.states_file.empty() ? "the model's defaults" : setup.states_file.c_str());
    const io::ForwardToolRun run = io::runForwardTool(setup, tool);
    if (terminal) {
        std::fprintf(stderr, "\r%*s\r", 44, "");
    }
    if (run.initial_time_s != setup.initial_time_s) {
        std::printf("started at t = %g s, the states file's row at or before initial_time\n",
                    run.initial_time_s);
    }
    std::printf("%s\n", describeStatistics(run.simulation).c_str());
    for (const std::string& path : io::writeForwardToolResults(setup, run)) {
        std::printf("wrote %s (%zu rows)\n", path.c_str(), run.states.rows.size());
    }
    if (!run.simulation.completed) {
        std::fprintf(stderr, "musclesim: error: %s\n", run.simulation.failure_message.c_str());
        return 3;
    }
    return 0;
}

namespace {

CommandAction addForwardOptions(CLI::App& command) {
    auto options = std::make_shared<ForwardCommandOptions>();
    command.add_option("SETUP", options->setup_path, "The ForwardTool setup file (.xml)")
        ->required();
    addSetOption(command, options->settings);
    command.add_option("--results-dir", options->results_directory,
                       "Write the results here instead of the setup's results_directory");
    command
        .add_option("--integrator", options->integrator,
                    "rk-merson (OpenSim's, at the setup's integrator_error_tolerance as it is), "
                    "or auto, bs23-rosw, bs23, rk-feldberg, rk3, cpodes (the tolerance then an "
                    "accuracy calibrated to rk-merson's)")
        ->capture_default_str();
    command.add_flag("--allow-missing-states", options->allow_missing_states,
                     "Start a state the states file lacks from the model's default (OpenSim "
                     "does so with a warning) instead of refusing the file");
    return [options] { return runForwardCommand(*options); };
}

} // namespace

const Command kForwardCommand{
    "forward",
    "Run an OpenSim forward-tool setup (what opensim-cmd run-tool SETUP.xml runs): its model, "
    "span, integrator settings, controllers (a ControlSetController with a ControlSet .xml or "
    "a .sto) and initial states file; writes <name>_states.sto, <name>_controls.sto and "
    "<name>_states_degrees.mot into its results_directory, a row per integrator step",
    addForwardOptions};

} // namespace musclesim::app
