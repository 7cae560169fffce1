// musclesim: the command-line app. Argument parsing and dispatch only; the work is in the
// commands and the library.

#include "DemoCommand.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
    CLI::App app{"musclesim: Millard 2012 equilibrium muscles with first-order activation "
                 "dynamics on Simbody, matching OpenSim 4.5.2"};
    app.require_subcommand(1);

    musclesim::app::DemoOptions demo_options;
    CLI::App* demo = app.add_subcommand(
        "demo", "Print and tabulate activation step responses and the Millard curves");
    demo->add_option("--out-dir", demo_options.output_directory,
                     "Folder for demo_activation.csv and demo_curves.csv")
        ->capture_default_str();

    CLI11_PARSE(app, argc, argv);
    try {
        if (demo->parsed()) {
            return musclesim::app::runDemo(demo_options);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "musclesim: error: %s\n", e.what());
        return 1;
    }
    return 1;
}
