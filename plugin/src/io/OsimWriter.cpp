#include "musclesim/io/OsimWriter.h"

#include "OsimDocument.h"
#include "OsimSettings.h"

#include "musclesim/io/AtomicFile.h"
#include "musclesim/io/ControlsFile.h"

#include <filesystem>
#include <system_error>

namespace musclesim::io {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

namespace {

/// Every <controls_file> below `element`.
void findControlsFiles(XMLElement* element, std::vector<XMLElement*>& found) {
    for (XMLElement* c = element->FirstChildElement(); c; c = c->NextSiblingElement()) {
        if (std::string(c->Name()) == "controls_file") {
            found.push_back(c);
        } else {
            findControlsFiles(c, found);
        }
    }
}

/// A relative controls_file found from `source_name` is named relative to `destination_path`'s
/// folder instead, so the written model reads the same controls wherever it is written.
void keepControlsFilesFound(XMLElement* model, const std::string& source_name,
                            const std::string& destination_path, std::vector<std::string>& notes) {
    std::vector<XMLElement*> files;
    findControlsFiles(model, files);
    for (XMLElement* e : files) {
        const std::string name = e->GetText() ? e->GetText() : "";
        if (name.empty() || fs::path(name).is_absolute()) {
            continue;
        }
        const fs::path found = fs::absolute(resolveControlsFile(name, source_name));
        const fs::path folder = fs::absolute(fs::path(destination_path)).parent_path();
        const std::string renamed = found.lexically_relative(folder).generic_string();
        if (!renamed.empty() && renamed != name) {
            e->SetText(renamed.c_str());
            notes.push_back("controls_file '" + name + "' written as '" + renamed +
                            "': the same file, named from " + folder.string());
        }
    }
}

bool sameFile(const std::string& a, const std::string& b) {
    std::error_code error;
    if (fs::exists(b, error)) {
        return fs::equivalent(a, b, error);
    }
    return fs::weakly_canonical(a, error) == fs::weakly_canonical(b, error);
}

} // namespace

WrittenModel writeOsimText(const std::string& xml, const std::string& source_name,
                           const std::vector<PropertySetting>& settings,
                           const std::string& destination_path) {
    tinyxml2::XMLDocument document;
    XMLElement* root = detail::parseOpenSimDocument(document, xml, source_name);
    XMLElement* model = detail::modelElementOf(root, source_name);
    detail::OsimContext context{source_name, {}};
    for (const PropertySetting& setting : settings) {
        detail::applySetting(document, model, setting, context);
    }
    WrittenModel written;
    written.model = detail::readModelElement(model, context);
    keepControlsFilesFound(model, source_name, destination_path, written.notes);
    written.text = detail::printOpenSimDocument(document);
    return written;
}

WrittenModel writeOsimFile(const std::string& model_path,
                           const std::vector<PropertySetting>& settings,
                           const std::string& out_path) {
    if (sameFile(model_path, out_path)) {
        throw OsimError("--out " + out_path + ": that is the model file itself; write the " +
                        "changed model to another file so the original is kept");
    }
    WrittenModel written =
        writeOsimText(readOsimFileText(model_path), model_path, settings, out_path);
    writeTextFileAtomically(out_path, written.text);
    return written;
}

} // namespace musclesim::io
