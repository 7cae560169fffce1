#pragma once
// `musclesim demo`: a short tour of the activation dynamics and the Millard curves, printed and
// written as CSV tables.

#include "Command.h"
#include <string>

namespace musclesim::app {

struct DemoOptions {
    std::string output_directory = "results"; // where the CSV tables go
};

/// Runs the demo; returns the process exit code. Throws std::runtime_error if a file cannot be
/// written.
int runDemo(const DemoOptions& options);

/// The command as main's dispatcher lists it (Command.h).
extern const Command kDemoCommand;

} // namespace musclesim::app
