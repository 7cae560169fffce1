#include "StretchCommand.h"

#include "CommandLineOptions.h"
#include <memory>

#include "StretchReport.h"
#include "musclesim/base/NumberText.h"
#include "musclesim/io/AtomicFile.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>

namespace musclesim::app {

namespace {
constexpr double kDegToRad = M_PI / 180.0;
} // namespace

std::vector<double> parseSpeedList(const std::string& text, const std::string& option) {
    std::vector<double> speeds_radps;
    std::size_t start = 0;
    while (true) {
        const auto comma = text.find(',', start);
        const std::string item = text.substr(start, comma - start);
        const std::optional<double> value = parseNumber(item);
        if (!value || !std::isfinite(*value) || *value <= 0.0) {
            throw std::invalid_argument(option + " " + text + ": '" + item +
                                        "' is not a speed > 0 deg/s (a speed of zero never "
                                        "stretches); give speeds like 15,30,60");
        }
        speeds_radps.push_back(*value * kDegToRad);
        if (comma == std::string::npos) {
            return speeds_radps;
        }
        start = comma + 1;
    }
}

int runStretchCommand(const StretchCommandOptions& options) {
    const ModelSpec spec = loadModel(options);

    ClinicalStretchOptions test;
    test.coordinate = options.coordinate;
    test.from_rad = options.from_deg * kDegToRad;
    test.to_rad = options.to_deg * kDegToRad;
    test.speeds_radps = parseSpeedList(options.speeds_degps, "--speeds");
    test.hold_before_s = options.hold_before_s;
    test.hold_after_s = options.hold_after_s;
    test.corner_s = options.corner_s;
    test.keep_gravity = options.gravity;
    test.keep_excitations = !options.excitations.empty();
    test.onset_threshold = options.onset_threshold;
    test.simulation = options.simulation;
    const int reflexes = printWhatDrivesTheMuscles(spec, false);
    if (reflexes == 0) {
        std::printf("musclesim: the model has no reflex (add one with --reflex): the test "
                    "measures the passive resistance only\n");
    }

    checkClinicalStretch(spec, test); // bad input refused before anything is written
    const std::filesystem::path directory = prepareOutputFolder(options);
    const bool terminal = isatty(fileno(stderr)) != 0;
    test.progress = [terminal](std::size_t k, std::size_t n, const char* which) {
        // One line per run, so a log (or a scheduler's) shows where a long test is.
        std::fprintf(stderr,
                     terminal ? "\r  speed %zu of %zu, %s run   " : "  speed %zu of %zu, %s run\n",
                     k + 1, n, which);
        std::fflush(stderr);
    };
    const ClinicalStretchResult result = runClinicalStretch(spec, test);
    if (terminal) {
        std::fprintf(stderr, "\r%*s\r", 40, "");
    }

    const std::string title = "Stretch test of " + spec.name + " (" + options.model_path + ")";
    const StretchReportFiles files =
        writeStretchReport(result, directory, "stretch", options.format, title);
    std::printf("\n%s\n", formatStretchSummary(result, title).c_str());
    for (const std::string& path : files.written) {
        std::printf("wrote %s\n", path.c_str());
    }
    if (!result.completed()) {
        for (const StretchTrial& trial : result.trials) {
            for (const SimulationResult* run : {&trial.passive, &trial.reflex}) {
                if (!run->completed) {
                    std::fprintf(stderr, "musclesim: error: at %g deg/s (%s run): %s\n",
                                 trial.speed_radps / kDegToRad,
                                 run == &trial.passive ? "passive" : "reflex",
                                 run->failure_message.c_str());
                }
            }
        }
        return 3;
    }
    return 0;
}

namespace {

CommandAction addStretchOptions(CLI::App& command) {
    auto parsed = std::make_shared<OptionsAndIntegrationChoice<StretchCommandOptions>>();
    StretchCommandOptions& options = parsed->options;
    addClinicalTestOptions(command, options, parsed->choice);
    command
        .add_option("--speeds", options.speeds_degps,
                    "Stretch speeds [deg/s], comma-separated, each > 0")
        ->capture_default_str();
    command.add_option("--from", options.from_deg, "The angle held first [deg]")
        ->check(finiteDegrees())
        ->capture_default_str();
    command.add_option("--to", options.to_deg, "The angle held last [deg] (the stretched end)")
        ->check(finiteDegrees())
        ->capture_default_str();
    command.add_option("--hold-before", options.hold_before_s, "Time held at --from first [s]")
        ->check(nonNegativeSeconds())
        ->capture_default_str();
    command
        .add_option("--hold-after", options.hold_after_s, "Time held at --to after the move [s]")
        ->check(nonNegativeSeconds())
        ->capture_default_str();
    command
        .add_option("--corner", options.corner_s,
                    "Duration of each smooth corner of the ramp [s] (speed follows 3x^2 - 2x^3)")
        ->check(positiveSeconds())
        ->capture_default_str();
    command.add_flag("--gravity", options.gravity,
                     "Keep the model's gravity (default: off, a horizontal-plane test)");
    command
        .add_option("--onset-threshold", options.onset_threshold,
                    "Summed reflex excitation that marks the reflex onset, as an EMG threshold")
        ->check(positiveNumber())
        ->capture_default_str();
    return [parsed] {
        parsed->choice.applyTo(parsed->options.simulation.integrator,
                               parsed->options.activation_formulation);
        return runStretchCommand(parsed->options);
    };
}

} // namespace

const Command kStretchCommand{
    "stretch",
    "The virtual clinical stretch test: a motor moves the relaxed joint from --from to --to at "
    "each of --speeds (ramp-and-hold with smooth corners), once with the model's reflexes removed "
    "(passive) and once with them; writes per speed the table of outputs and torques, a summary "
    "(onset angle, peak and plateau reflex torque per speed, and the onset angle regressed on "
    "speed: TSRT and mu) and figures into --out-dir. The arm moves in a horizontal plane (gravity "
    "off) unless --gravity",
    addStretchOptions};

} // namespace musclesim::app
