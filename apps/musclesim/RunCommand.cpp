#include "RunCommand.h"

#include "CommandLineOptions.h"
#include "Outputs.h"
#include "Provenance.h"
#include "musclesim/io/Animation.h"
#include "musclesim/io/AtomicFile.h"
#include "musclesim/io/ExcitationText.h"
#include "musclesim/io/Motion.h"
#include "musclesim/io/Plot.h"
#include "musclesim/io/ResultTable.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>

namespace musclesim::app {

void requireAnimationPath(const std::string& path, const std::string& extension,
                          const std::string& option, const ModelSpec& spec) {
    const std::string given = std::filesystem::path(path).extension().string();
    if (given != extension) {
        throw std::invalid_argument(option + " " + path + ": '" + given + "' is not what " +
                                    option + " writes; give a " + extension + " file");
    }
    io::requireOutputFolder(path, option);
    io::requireSomethingToDraw(spec);
}

/// Five frames evenly spread over the animation, first and last included.
std::vector<std::size_t> evenlySpreadFrames(const io::Animation& animation) {
    std::vector<std::size_t> frames;
    const std::size_t last = animation.frames.size() - 1;
    for (std::size_t k = 0; k < 5; ++k) {
        frames.push_back(k * last / 4);
    }
    frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
    return frames;
}

int runModel(const RunOptions& options) {
    const ModelSpec spec = loadModel(options);
    // Where the results go is checked before spending time on the run.
    std::vector<io::NamedPath> outputs;
    for (const auto& [option, path] :
         {std::pair{"--out", &options.output_path}, std::pair{"--plot", &options.plot_path},
          std::pair{"--motion", &options.motion_path},
          std::pair{"--animate", &options.animation_path},
          std::pair{"--stills", &options.stills_path}}) {
        if (*path) {
            outputs.push_back({option, **path});
        }
    }
    io::requireDistinctFiles(outputs, {{"the model", options.model_path}});
    if (options.output_path) {
        io::requireWritableTablePath(*options.output_path, "--out");
    }
    if (options.plot_path) {
        io::requireOutputFolder(*options.plot_path, "--plot");
    }
    if (options.motion_path) {
        io::requireOutputFolder(*options.motion_path, "--motion");
    }
    if (options.animation_path) {
        requireAnimationPath(*options.animation_path, ".gif", "--animate", spec);
    }
    if (options.stills_path) {
        requireAnimationPath(*options.stills_path, ".png", "--stills", spec);
    }
    const BuiltModel model(spec);
    printWhatDrivesTheMuscles(spec, true);

    SimulationOptions simulation = options.simulation;
    const bool terminal = isatty(fileno(stderr)) != 0;
    if (terminal) {
        simulation.progress = [](double t, double t_end) {
            std::fprintf(stderr, "\r  t = %6.2f / %.2f s (%3.0f%%)", t, t_end, 100.0 * t / t_end);
            std::fflush(stderr);
        };
    }
    const SimulationResult result = simulate(model, simulation);
    if (terminal) {
        std::fprintf(stderr, "\r%*s\r", 40, "");
    }

    if (options.output_path) {
        io::writeResultTable(result, *options.output_path, spec.name,
                             describeProvenance(options.model_path));
        std::printf("wrote %s (%zu rows)\n", options.output_path->c_str(),
                    result.trajectory.getNumRows());
    }
    if (options.plot_path) {
        io::renderPng(makeRunFigure(result.trajectory, spec.name + " (" + options.model_path + ")"),
                      *options.plot_path);
        std::printf("wrote %s\n", options.plot_path->c_str());
    }
    if (options.motion_path) {
        io::writeMotion(result.trajectory, *options.motion_path, spec.name);
        std::printf("wrote %s\n", options.motion_path->c_str());
    }
    if ((options.animation_path || options.stills_path) && result.trajectory.getNumRows() > 0) {
        const io::Animation animation = io::makeArmAnimation(model, result.trajectory, spec.name);
        if (options.animation_path) {
            io::renderAnimatedGif(animation, *options.animation_path);
            std::printf("wrote %s (%zu frames)\n", options.animation_path->c_str(),
                        animation.frames.size());
        }
        if (options.stills_path) {
            io::renderFrameStrip(animation, evenlySpreadFrames(animation), *options.stills_path);
            std::printf("wrote %s\n", options.stills_path->c_str());
        }
    }
    std::printf("musclesim: %s\n", describeStatistics(result).c_str());
    if (!result.completed) {
        std::fprintf(stderr, "musclesim: error: %s\n", result.failure_message.c_str());
        return 3;
    }
    return 0;
}

namespace {

CommandAction addRunOptions(CLI::App& command) {
    struct Parsed {
        RunOptions run;
        IntegrationChoiceText choice;
        bool no_equilibrate = false;
    };
    auto parsed = std::make_shared<Parsed>();
    RunOptions& run = parsed->run;
    command.add_option("MODEL", run.model_path, "The .osim model file")->required();
    addSimulationOptions(command, run.simulation, parsed->choice, "Simulated time [s]");
    addRepeatableOption(command, "--excitation", run.excitations,
                        "Replace a control, repeatable, in order: [MUSCLE=]FORM (without MUSCLE, "
                        "every muscle's), FORM one of " +
                            io::describeExcitationForms() + "; quote forms with ';'");
    addSetOption(command, run.settings);
    addReflexOption(command, run.reflexes);
    command
        .add_option("--clamp-excitation", run.excitation_clamp,
                    "Bound each muscle's summed excitation (control plus reflexes): none "
                    "(OpenSim's: unbounded), unit ([0, 1]) or controls ([min_control, "
                    "max_control])")
        ->capture_default_str();
    command.add_option("--out", run.output_path,
                       "Write the outputs: .sto (OpenSim labels) or .csv (short names)");
    command.add_option("--plot", run.plot_path,
                       "Write a figure (excitation, joint angle, fiber force) as PNG");
    command.add_option("--motion", run.motion_path,
                       "Write the joint angles as an OpenSim motion file (.mot, degrees) that "
                       "OpenSim's GUI plays on the same model (File > Load Motion)");
    command.add_option("--animate", run.animation_path,
                       "Write an animated GIF of the arm moving (bodies, joints, each muscle's "
                       "path coloured by its activation; time and joint angles), one frame per "
                       "40 ms");
    command.add_option("--stills", run.stills_path,
                       "Write five frames of that animation side by side as a PNG (a still for a "
                       "report)");
    command.add_flag("--no-equilibrate", parsed->no_equilibrate,
                     "Start from the file's default_fiber_length instead of the static "
                     "equilibrium");
    return [parsed] {
        parsed->choice.applyTo(parsed->run.simulation.integrator,
                               parsed->run.activation_formulation);
        parsed->run.simulation.equilibrate = !parsed->no_equilibrate;
        return runModel(parsed->run);
    };
}

} // namespace

const Command kRunCommand{
    "run",
    "Simulate an OpenSim model file (.osim), muscles equilibrated at t = 0 as OpenSim's Manager "
    "does. By default --integrator auto (there bs23-rosw) at OpenSim's accuracy 1e-5: errors no "
    "larger than OpenSim's own run's, in a fraction of its time; --integrator rk-merson uses "
    "OpenSim's method too",
    addRunOptions};

} // namespace musclesim::app
