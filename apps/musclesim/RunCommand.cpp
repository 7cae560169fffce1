#include "RunCommand.h"

#include "Outputs.h"
#include "Provenance.h"
#include "musclesim/io/AtomicFile.h"
#include "musclesim/io/ExcitationText.h"
#include "musclesim/io/Motion.h"
#include "musclesim/io/OsimReader.h"
#include "musclesim/io/Plot.h"
#include "musclesim/io/ResultTable.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>

namespace musclesim::app {

int runModel(const RunOptions& options) {
    std::vector<io::PropertySetting> settings;
    for (const std::string& text : options.settings) {
        settings.push_back(io::parsePropertySetting(text));
    }
    ModelSpec spec = io::readOsimFile(options.model_path, settings);
    for (const std::string& excitation : options.excitations) {
        io::applyExcitationText(spec, excitation, "--excitation", options.model_path);
    }
    if (options.activation_formulation) {
        spec.setEveryActivationFormulation(*options.activation_formulation);
    }
    // Where the results go is checked before spending time on the run.
    if (options.output_path) {
        io::requireWritableTablePath(*options.output_path, "--out");
    }
    if (options.plot_path) {
        io::requireOutputFolder(*options.plot_path, "--plot");
    }
    if (options.motion_path) {
        io::requireOutputFolder(*options.motion_path, "--motion");
    }
    const BuiltModel model(spec);
    for (const MuscleSpec& muscle : spec.muscles) { // what drives each muscle, and from where
        std::printf("musclesim: %s excitation: %s\n", muscle.name.c_str(),
                    muscle.excitation ? muscle.excitation->describe().c_str() : "constant 0");
    }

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
    std::printf("musclesim: %s\n", describeStatistics(result).c_str());
    if (!result.completed) {
        std::fprintf(stderr, "musclesim: error: %s\n", result.failure_message.c_str());
        return 3;
    }
    return 0;
}

} // namespace musclesim::app
