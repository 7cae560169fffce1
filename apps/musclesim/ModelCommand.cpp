#include "ModelCommand.h"

#include "musclesim/io/ModelListing.h"
#include "musclesim/io/OsimWriter.h"

#include <cstdio>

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

} // namespace musclesim::app
