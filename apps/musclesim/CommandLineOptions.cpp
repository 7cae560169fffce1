#include "CommandLineOptions.h"

#include "musclesim/base/NumberText.h"
#include "musclesim/io/ReflexText.h"
#include "musclesim/simulation/ClinicalTestDefaults.h"

#include <cmath>

namespace musclesim::app {

CLI::Validator numberRule(bool (*allowed)(double), const std::string& rule) {
    return CLI::Validator(
        [allowed, rule](std::string& text) -> std::string {
            const std::optional<double> value = parseNumber(text);
            if (!value) {
                return describeNotANumber(text);
            }
            if (!allowed(*value)) {
                return text + " is not allowed; it must be " + rule;
            }
            return "";
        },
        rule);
}

CLI::Validator positiveSeconds() {
    return numberRule([](double v) { return v > 0.0 && std::isfinite(v); }, "> 0 s");
}
CLI::Validator nonNegativeSeconds() {
    return numberRule([](double v) { return v >= 0.0 && std::isfinite(v); }, ">= 0 s");
}
CLI::Validator positiveNumber() {
    return numberRule([](double v) { return v > 0.0 && std::isfinite(v); }, "> 0");
}
CLI::Validator finiteDegrees() {
    return numberRule([](double v) { return std::isfinite(v); }, "a finite angle in degrees");
}
CLI::Validator wholeNumberFromOne() {
    return numberRule([](double v) { return v >= 1.0 && v == std::floor(v); },
                      "a whole number >= 1");
}
CLI::Validator accuracyRule() {
    return numberRule([](double v) { return v >= kMinAccuracy && v <= kMaxAccuracy; },
                      "from " + formatNumber(kMinAccuracy) + " to " + formatNumber(kMaxAccuracy));
}

IntegratorKind IntegrationChoiceText::integratorKind() const {
    return parseIntegratorKind(integrator);
}

std::optional<ActivationFormulation> IntegrationChoiceText::activationFormulation() const {
    if (activation_formulation.empty()) {
        return std::nullopt;
    }
    return parseActivationFormulation(activation_formulation);
}

void addIntegrationOptions(CLI::App& command, double& accuracy, IntegrationChoiceText& choice) {
    command
        .add_option("--accuracy", accuracy,
                    "Relative accuracy, from 1e-10 to 1e-3 (the settings the accuracy study "
                    "calibrates), the same for every integrator: each is given "
                    "the tolerance at which it is at least as accurate as rk-merson (OpenSim's) at "
                    "this setting, in fiber force and joint angle (benchmarks/accuracy_study.md); "
                    "the default is OpenSim's forward-tool setting")
        ->check(accuracyRule())
        ->capture_default_str();
    command
        .add_option("--integrator", choice.integrator,
                    "auto (bs23-rosw at accuracy 1e-7 and looser, rk-merson tighter: the faster at "
                    "that accuracy), bs23-rosw (musclesim's Bogacki-Shampine switching to a "
                    "Rosenbrock-W method where the model is stiff), bs23 (without switching), or "
                    "Simbody's rk-merson (OpenSim's), rk-feldberg, rk3, cpodes")
        ->capture_default_str();
    command.add_option("--activation-formulation", choice.activation_formulation,
                       "Every muscle's activation dynamics: opensim45 (OpenSim 4.5.2's code, the "
                       "default), clamped_excitation (OpenSim's documentation: excitation clamped "
                       "to [a_min, 1]) or normalized_activation (the study's Eq. 2-4)");
}

void addSimulationOptions(CLI::App& command, SimulationOptions& simulation,
                          IntegrationChoiceText& choice, const std::string& t_end_help) {
    // OpenSim's forward-tool setting: calibrated, bs23-rosw's errors at it are no larger than
    // OpenSim's own run's (AccuracyCalibration.h).
    simulation.accuracy = kDefaultAccuracy;
    command.add_option("--t-end", simulation.t_end_s, t_end_help)
        ->check(positiveSeconds())
        ->capture_default_str();
    command
        .add_option("--output-interval", simulation.output_interval_s,
                    "Sampling interval of outputs [s]")
        ->check(positiveSeconds())
        ->capture_default_str();
    addIntegrationOptions(command, simulation.accuracy, choice);
}

void addSetOption(CLI::App& command, std::vector<std::string>& settings) {
    command.add_option(
        "--set", settings,
        "COMPONENT.PROPERTY=VALUE, repeatable: COMPONENT a name or path, PROPERTY an "
        "OpenSim property (nested with dots), VALUE as in the .osim (vectors "
        "space-separated), e.g. biceps.max_isometric_force=109, "
        "biceps.ActiveForceLengthCurve.minimum_value=0.1, "
        "/jointset/elbow/elbow_coord_0.default_value=1.2, radius.mass_center=\"0 0.08 0\"");
}

CLI::Option* addRepeatableOption(CLI::App& command, const std::string& name,
                                 std::vector<std::string>& values, const std::string& help) {
    return command.add_option(name, values, help)
        ->expected(1)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

void addReflexOption(CLI::App& command, std::vector<std::string>& reflexes) {
    addRepeatableOption(command, "--reflex", reflexes, io::reflexTextHelp());
}

void addClinicalTestOptions(CLI::App& command, ClinicalTestOptions& options,
                            IntegrationChoiceText& choice) {
    command.add_option("MODEL", options.model_path, "The .osim model file")->required();
    addSetOption(command, options.settings);
    addReflexOption(command, options.reflexes);
    addRepeatableOption(command, "--excitation", options.excitations,
                        "A background excitation, repeatable: [MUSCLE=]FORM as run's --excitation "
                        "(with it every muscle keeps the model's control, those given replaced; "
                        "without, every muscle is relaxed: excitation 0)");
    command
        .add_option("--clamp-excitation", options.excitation_clamp,
                    "Bound each muscle's summed excitation: none, unit ([0, 1]) or controls")
        ->capture_default_str();
    command.add_option("--coordinate", options.coordinate,
                       "The coordinate moved (default: the model's only unlocked one)");
    command.add_option("--out-dir", options.output_directory, "Folder for the tables and figures")
        ->capture_default_str();
    command.add_option("--format", options.format, "The runs' tables: csv or sto")
        ->capture_default_str();
    options.simulation.output_interval_s = kClinicalTestOutputInterval_s;
    command
        .add_option("--output-interval", options.simulation.output_interval_s,
                    "Sampling interval of outputs [s]")
        ->check(positiveSeconds())
        ->capture_default_str();
    options.simulation.accuracy = kDefaultAccuracy; // as run's default
    addIntegrationOptions(command, options.simulation.accuracy, choice);
}

} // namespace musclesim::app
