#pragma once
// One subcommand of the app as main.cpp's dispatcher sees it: its name, the line the top-level
// --help lists for it, and how it adds its options. Each command's file defines its own
// (RunCommand.cpp defines kRunCommand, ...); main.cpp lists them. A new command is a file with
// its options, its work and its Command, and one line in that list.

#include <functional>

namespace CLI {
class App;
}

namespace musclesim::app {

/// What a command does once its options are parsed; returns the process's exit code. Throwing
/// std::exception means bad input (main prints the message and exits with 1).
using CommandAction = std::function<int()>;

struct Command {
    const char* name;
    const char* description;
    /// Adds the command's options to `command` and returns the action that runs it with them
    /// (the parsed values live in the action). Called only for the command named on the command
    /// line, so a run builds one command's options, not every command's.
    CommandAction (*add_options)(CLI::App& command);
};

} // namespace musclesim::app
