#pragma once
// An .osim document as a whole: parsing one (OpenSim 4 or later), finding its model, reading a
// whole file, and printing a document in the layout OpenSim 4.5.2 writes. Internal to the io
// library (the reader and the writer share it).

#include "OsimControllers.h"
#include "OsimElement.h"

#include <tinyxml2.h>

#include <string>

namespace musclesim::io::detail {

/// Parses `xml` into `document` and returns its <OpenSimDocument> root. Throws OsimError with
/// the line for malformed XML, another root, or a document older than OpenSim 4.
tinyxml2::XMLElement* parseOpenSimDocument(tinyxml2::XMLDocument& document, const std::string& xml,
                                           const std::string& source_name);

/// The root's <Model>; throws OsimError if it holds none.
tinyxml2::XMLElement* modelElementOf(tinyxml2::XMLElement* root, const std::string& source_name);

/// The bytes of the file at `path`; throws OsimError "<path>: cannot open the <what>".
std::string readWholeFile(const std::string& path, const char* what);

/// Reads a <Model> element (settings already applied) into a validated ModelSpec; the
/// controllers of `added_controllers` (a tool's) join the model's own.
ModelSpec readModelElement(const tinyxml2::XMLElement* model, const OsimContext& context,
                           const std::vector<ControllerSetSource>& added_controllers = {});
/// parseOsimText with a tool's controllers added to the model's.
ModelSpec parseOsimTextWithControllers(const std::string& xml, const std::string& source_name,
                                       const std::vector<PropertySetting>& settings,
                                       const std::vector<ControllerSetSource>& added_controllers);

/// `document` in OpenSim's layout: the XML declaration, one element per line indented by tabs,
/// a comment on its own line, an element holding only text on one line (the text verbatim),
/// an empty element as `<tag />` (an empty list of names as `<tag></tag>`), and a final
/// newline. A file OpenSim wrote prints back to
/// the same bytes.
std::string printOpenSimDocument(const tinyxml2::XMLDocument& document);

} // namespace musclesim::io::detail
