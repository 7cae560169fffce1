#include "ModelOptions.h"

#include "musclesim/io/AtomicFile.h"
#include "musclesim/io/ExcitationText.h"
#include "musclesim/io/OsimReader.h"
#include "musclesim/io/ReflexText.h"

#include <cstdio>
#include <stdexcept>

namespace musclesim::app {

ModelSpec loadModel(const ModelOptions& options) {
    std::vector<io::PropertySetting> settings;
    for (const std::string& text : options.settings) {
        settings.push_back(io::parsePropertySetting(text));
    }
    ModelSpec spec = io::readOsimFile(options.model_path, settings);
    for (const std::string& excitation : options.excitations) {
        io::applyExcitationText(spec, excitation, "--excitation", options.model_path);
    }
    for (const std::string& reflex : options.reflexes) {
        io::applyReflexText(spec, reflex, "--reflex");
    }
    spec.setEveryExcitationClamp(parseExcitationClamp(options.excitation_clamp));
    if (options.activation_formulation) {
        spec.setEveryActivationFormulation(*options.activation_formulation);
    }
    spec.validate(); // the reflexes' coordinates, and what they need of their muscles
    return spec;
}

int printWhatDrivesTheMuscles(const ModelSpec& spec, bool with_excitations) {
    int reflexes = 0;
    for (const MuscleSpec& muscle : spec.muscles) {
        if (with_excitations) {
            std::printf("musclesim: %s excitation: %s\n", muscle.name.c_str(),
                        muscle.excitation ? muscle.excitation->describe().c_str() : "constant 0");
        }
        for (const ReflexSpec& reflex : muscle.reflexes) {
            std::printf("musclesim: %s reflex '%s': %s, delay %g ms, lag %g ms\n",
                        muscle.name.c_str(), reflex.name.c_str(), reflex.law->describe().c_str(),
                        reflex.delay_s * 1000.0, reflex.lag_s * 1000.0);
            ++reflexes;
        }
    }
    return reflexes;
}

std::filesystem::path prepareOutputFolder(const ClinicalTestOptions& options) {
    if (options.format != "csv" && options.format != "sto") {
        throw std::invalid_argument("--format " + options.format + ": allowed: csv or sto");
    }
    const std::filesystem::path directory(options.output_directory);
    std::filesystem::create_directories(directory);
    io::requireOutputFolder((directory / "summary.md").string(), "--out-dir");
    return directory;
}

} // namespace musclesim::app
