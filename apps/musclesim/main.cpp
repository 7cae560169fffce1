// musclesim: the command-line app. Argument parsing and dispatch only; the work is in the
// commands and the library.

#include "DemoCommand.h"
#include "StudyCommand.h"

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

    musclesim::app::StudyOptions study_options;
    CLI::App* study = app.add_subcommand(
        "study", "Run the study's three simulations and summarize elbow angle and fiber force");
    study
        ->add_option("--out-dir", study_options.output_directory,
                     "Folder for study_sim1.csv, study_sim2.csv, study_sim3.csv")
        ->capture_default_str();
    study->add_option("--accuracy", study_options.accuracy, "Integrator accuracy")
        ->check(CLI::Range(1e-14, 0.1))
        ->capture_default_str();

    CLI11_PARSE(app, argc, argv);
    try {
        if (demo->parsed()) {
            return musclesim::app::runDemo(demo_options);
        }
        if (study->parsed()) {
            return musclesim::app::runStudy(study_options);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "musclesim: error: %s\n", e.what());
        return 1;
    }
    return 1;
}
