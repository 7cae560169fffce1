#include "ModelCommand.h"

#include "CommandLineOptions.h"

#include "musclesim/io/AtomicFile.h"
#include "musclesim/io/ModelListing.h"
#include "musclesim/io/OsimWriter.h"

#include <cstdio>
#include <memory>

namespace musclesim::app {

int runModelCommand(const ModelCommandOptions& options) {
    std::vector<io::PropertySetting> settings;
    for (const std::string& text : options.settings) {
        settings.push_back(io::parsePropertySetting(text));
    }
    if (!options.output_path) {
        std::fputs(io::listModelProperties(io::readOsimFile(options.model_path, settings)).c_str(),
                   stdout);
        return 0;
    }
    io::requireOutputFolder(*options.output_path, "--out");
    const io::WrittenModel written =
        io::writeOsimFile(options.model_path, settings, *options.output_path);
    for (const std::string& note : written.notes) {
        std::fprintf(stderr, "musclesim: %s\n", note.c_str());
    }
    std::fprintf(stderr, "wrote %s (%s: %zu muscle(s), %zu setting(s) applied)\n",
                 options.output_path->c_str(), written.model.name.c_str(),
                 written.model.muscles.size(), settings.size());
    return 0;
}

namespace {

CommandAction addModelOptions(CLI::App& command) {
    auto options = std::make_shared<ModelCommandOptions>();
    command.add_option("MODEL", options->model_path, "The .osim model file")->required();
    addSetOption(command, options->settings);
    command.add_option("--out", options->output_path,
                       "Write the model here (.osim, in OpenSim's layout; not the input file)");
    return [options] { return runModelCommand(*options); };
}

} // namespace

const Command kModelCommand{
    "model",
    "List every property musclesim reads from a model file (defaults included), or with --out "
    "write the model, --set settings applied, as an OpenSim 4.5.2 document that OpenSim opens",
    addModelOptions};

} // namespace musclesim::app
