#pragma once
// `musclesim model MODEL.osim [--set ...] [--out NEW.osim]`: what musclesim reads from a model
// file, every property listed; with --out, the model written as an OpenSim 4.5.2 document with
// the settings applied.

#include "Command.h"
#include <optional>
#include <string>
#include <vector>

namespace musclesim::app {

struct ModelCommandOptions {
    std::string model_path;
    std::vector<std::string> settings;      // "COMPONENT.PROPERTY=VALUE"
    std::optional<std::string> output_path; // .osim
};

/// Exit codes: 0 success; 1 bad input (message on stderr, nothing written).
int runModelCommand(const ModelCommandOptions& options);

/// The command as main's dispatcher lists it (Command.h).
extern const Command kModelCommand;

} // namespace musclesim::app
