// musclesim: the command-line app. The dispatcher only: each command's file adds its options
// and does its work (Command.h); this lists them, parses and runs the one named.
//
// Exit codes, the same for every command: 0 success; 1 bad input (the message names the option,
// file or line); 3 a simulation stopped early (its rows so far are written).

#include "Command.h"
#include "DemoCommand.h"
#include "ForwardCommand.h"
#include "ModelCommand.h"
#include "PendulumCommand.h"
#include "Provenance.h"
#include "RunCommand.h"
#include "StretchCommand.h"
#include "StudyCommand.h"
#include "SweepCommand.h"
#include "SweepMergeCommand.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <string>

namespace {

/// In the order the top-level --help lists them.
const musclesim::app::Command* const kCommands[] = {
    &musclesim::app::kRunCommand,     &musclesim::app::kModelCommand,
    &musclesim::app::kSweepCommand,   &musclesim::app::kSweepMergeCommand,
    &musclesim::app::kStretchCommand, &musclesim::app::kPendulumCommand,
    &musclesim::app::kForwardCommand, &musclesim::app::kStudyCommand,
    &musclesim::app::kDemoCommand,
};

} // namespace

int main(int argc, char** argv) {
    musclesim::app::recordCommandLine(argc, argv);
    CLI::App app{"musclesim: Millard 2012 equilibrium muscles with first-order activation "
                 "dynamics on Simbody, matching OpenSim 4.5.2. Exit codes: 0 success, 1 bad "
                 "input, 3 a simulation stopped early (the rows so far are written)"};
    app.require_subcommand(1);
    // Only the command named first on the command line gets its options built: the others are
    // listed by name and description (all the top-level --help shows), and a first word that
    // names none is an error whatever options they have.
    const std::string chosen = argc > 1 ? argv[1] : "";
    if (chosen.empty() || chosen[0] != '-') {
        bool known = false;
        std::string names;
        for (const musclesim::app::Command* command : kCommands) {
            known = known || chosen == command->name;
            names += std::string(names.empty() ? "" : ", ") + command->name;
        }
        if (!known) {
            std::fprintf(stderr,
                         "musclesim: error: %s; the commands are %s (musclesim --help says "
                         "what each does)\n",
                         chosen.empty() ? "give a command"
                                        : ("'" + chosen + "' is not a command").c_str(),
                         names.c_str());
            return 1;
        }
    }
    musclesim::app::CommandAction action;
    for (const musclesim::app::Command* command : kCommands) {
        CLI::App* subcommand = app.add_subcommand(command->name, command->description);
        if (chosen == command->name) {
            action = command->add_options(*subcommand);
        }
    }

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // CLI11 prints help (exit 0) or the error; every error is bad input, exit code 1.
        return app.exit(e) == 0 ? 0 : 1;
    }
    try {
        return action ? action() : 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "musclesim: error: %s\n", e.what());
        return 1;
    }
}
