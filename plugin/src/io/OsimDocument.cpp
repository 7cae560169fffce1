// Parsing an .osim document and finding its model; reading a whole file.

#include "OsimDocument.h"

#include "OsimUpgrade.h"

#include "musclesim/io/InputFile.h"
#include "musclesim/support/Log.h"

namespace musclesim::io::detail {

using tinyxml2::XMLElement;

XMLElement* parseOpenSimDocument(tinyxml2::XMLDocument& document, const std::string& xml,
                                 const std::string& source_name) {
    if (document.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
        // tinyxml2's text is "Error=... ErrorID=... Line number=N: <detail>"; keep the detail.
        std::string detail = document.ErrorStr();
        const auto colon = detail.find(": ");
        detail = colon == std::string::npos ? detail : detail.substr(colon + 2);
        throw OsimError(source_name + ":" + std::to_string(document.ErrorLineNum()) +
                        ": malformed XML (" + document.ErrorName() + "): " + detail);
    }
    XMLElement* root = document.RootElement();
    if (!root || std::string(root->Name()) != "OpenSimDocument") {
        throw OsimError(source_name + ":" + std::to_string(root ? root->GetLineNum() : 1) +
                        ": not an OpenSim model: the root element is <" +
                        (root ? root->Name() : "") + ">, not <OpenSimDocument>");
    }
    const int version = root->IntAttribute("Version", 0);
    if (version < 40000 && root->FirstChildElement("Model")) {
        for (const std::string& note :
             upgradeOpenSim3Model(root, root->FirstChildElement("Model"), version, source_name)) {
            logMessage(LogLevel::Info, note);
        }
    } else if (version < 40000) {
        throw OsimError(source_name + ":" + std::to_string(root->GetLineNum()) +
                        ": written by OpenSim 3.x or older (Version=\"" +
                        (root->Attribute("Version") ? root->Attribute("Version") : "") +
                        "\"); musclesim reads the OpenSim 4 format: open and save the model in "
                        "OpenSim 4");
    }
    return root;
}

std::string readWholeFile(const std::string& path, const char* what) {
    try {
        return readInputFile(path, what);
    } catch (const InputFileError& e) {
        throw OsimError(e.what());
    }
}

XMLElement* modelElementOf(XMLElement* root, const std::string& source_name) {
    XMLElement* model = root->FirstChildElement("Model");
    if (!model) {
        throw OsimError(source_name + ":" + std::to_string(root->GetLineNum()) +
                        ": <OpenSimDocument> holds no <Model>");
    }
    return model;
}

} // namespace musclesim::io::detail
