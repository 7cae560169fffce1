#pragma once
// The options several commands share, each written once: number rules stated the way their
// messages read, the model's --set/--excitation/--reflex/--clamp-excitation, the simulation's
// --t-end/--output-interval/--accuracy/--integrator/--activation-formulation, and what the
// clinical tests (stretch, pendulum) take. Only the commands' files include this (and CLI11).

#include "ModelOptions.h"
#include "musclesim/simulation/Simulation.h"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace musclesim::app {

/// A number option's rule, stated the way the message reads: "--t-end: -1 is not allowed; it
/// must be > 0 s". (CLI11's own range checks print the double's full range, 300 digits.)
CLI::Validator numberRule(bool (*allowed)(double), const std::string& rule);
CLI::Validator positiveSeconds();    // > 0 s, finite
CLI::Validator nonNegativeSeconds(); // >= 0 s, finite
CLI::Validator positiveNumber();     // > 0, finite
CLI::Validator finiteDegrees();
CLI::Validator wholeNumberFromOne(); // a count: 1, 2, ...
CLI::Validator accuracyRule();       // in (0, 1)

/// --integrator and --activation-formulation as given, turned into their kinds once parsed
/// (the parse errors name the value and what is allowed).
struct IntegrationChoiceText {
    std::string integrator = toString(kDefaultIntegrator);
    std::string activation_formulation; // "" for each muscle's own

    IntegratorKind integratorKind() const;
    std::optional<ActivationFormulation> activationFormulation() const;
    /// Sets both once the command line is parsed.
    void applyTo(IntegratorKind& chosen_integrator,
                 std::optional<ActivationFormulation>& chosen_formulation) const {
        chosen_integrator = integratorKind();
        chosen_formulation = activationFormulation();
    }
};

/// What a command's action holds: its options and the integration choice given with them.
template <class Options> struct OptionsAndIntegrationChoice {
    Options options;
    IntegrationChoiceText choice;
};

/// --accuracy, --integrator and --activation-formulation.
void addIntegrationOptions(CLI::App& command, double& accuracy, IntegrationChoiceText& choice);

/// --t-end (described by `t_end_help`), --output-interval and the integration options;
/// `simulation.accuracy` starts at kDefaultAccuracy.
void addSimulationOptions(CLI::App& command, SimulationOptions& simulation,
                          IntegrationChoiceText& choice, const std::string& t_end_help);

/// --set COMPONENT.PROPERTY=VALUE, repeatable.
void addSetOption(CLI::App& command, std::vector<std::string>& settings);

/// --reflex [MUSCLE=]LAW:KEY=VALUE,..., repeatable (its help lists every law and key).
void addReflexOption(CLI::App& command, std::vector<std::string>& reflexes);

/// A repeatable option taking one value per use (--excitation).
CLI::Option* addRepeatableOption(CLI::App& command, const std::string& name,
                                 std::vector<std::string>& values, const std::string& help);

/// What stretch and pendulum share: the model (--set, --reflex, a background --excitation,
/// --clamp-excitation), the moved coordinate, the output folder and format, sampling and
/// integration.
void addClinicalTestOptions(CLI::App& command, ClinicalTestOptions& options,
                            IntegrationChoiceText& choice);

} // namespace musclesim::app
