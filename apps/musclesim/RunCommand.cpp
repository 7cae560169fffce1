#include "RunCommand.h"

#include "Outputs.h"
#include "musclesim/io/OsimReader.h"
#include "musclesim/physics/ParameterError.h"

#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace musclesim::app {

std::shared_ptr<const ExcitationSource> parseExcitation(const std::string& text) {
    const std::string form = "expected step:T0,T1,U0,U1 (OpenSim's StepFunction: transition start "
                             "and end times in s, start and end values) or constant:U";
    const auto colon = text.find(':');
    const std::string kind = text.substr(0, colon);
    std::vector<double> values;
    if (colon != std::string::npos) {
        std::stringstream stream(text.substr(colon + 1));
        for (std::string field; std::getline(stream, field, ',');) {
            char* end = nullptr;
            const double value = std::strtod(field.c_str(), &end);
            if (field.empty() || *end != '\0') {
                throw std::invalid_argument("--excitation " + text + ": '" + field +
                                            "' is not a number; " + form);
            }
            values.push_back(value);
        }
    }
    if (kind == "step" && values.size() == 4) {
        return std::make_shared<StepExcitation>(
            StepExcitation::Parameters{values[0], values[1], values[2], values[3]});
    }
    if (kind == "constant" && values.size() == 1) {
        return std::make_shared<ConstantExcitation>(values[0]);
    }
    throw std::invalid_argument("--excitation " + text + ": " + form);
}

IntegratorKind parseIntegrator(const std::string& name) {
    for (IntegratorKind kind :
         {IntegratorKind::BogackiShampineRosenbrock, IntegratorKind::BogackiShampine,
          IntegratorKind::RungeKuttaMerson, IntegratorKind::RungeKuttaFeldberg,
          IntegratorKind::RungeKutta3, IntegratorKind::CPodes}) {
        if (name == toString(kind)) {
            return kind;
        }
    }
    throw std::invalid_argument("--integrator " + name +
                                ": allowed: bs23-rosw (default), bs23, rk-merson, "
                                "rk-feldberg, rk3, cpodes");
}

int runModel(const RunOptions& options) {
    std::vector<io::PropertySetting> settings;
    for (const std::string& text : options.settings) {
        settings.push_back(io::parsePropertySetting(text));
    }
    ModelSpec spec = io::readOsimFile(options.model_path, settings);
    if (options.excitation) {
        const auto excitation = parseExcitation(*options.excitation);
        for (MuscleSpec& muscle : spec.muscles) {
            muscle.excitation = excitation;
        }
    }
    if (options.output_path) {
        requireTableExtension(*options.output_path); // before spending time on the run
    }
    const BuiltModel model(spec);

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
        writeTable(result, *options.output_path, spec.name);
        std::printf("wrote %s (%zu rows)\n", options.output_path->c_str(),
                    result.trajectory.getNumRows());
    }
    if (options.plot_path) {
        io::renderPng(makeRunFigure(result.trajectory, spec.name + " (" + options.model_path + ")"),
                      *options.plot_path);
        std::printf("wrote %s\n", options.plot_path->c_str());
    }
    std::printf("musclesim: %s\n", describeStatistics(result).c_str());
    if (!result.completed) {
        std::fprintf(stderr, "musclesim: error: %s\n", result.failure_message.c_str());
        return 3;
    }
    return 0;
}

} // namespace musclesim::app
