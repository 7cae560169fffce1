#pragma once
/** @file
Writes models as OpenSim 4.5.2 documents: a model file with `--set` settings applied, in the
layout OpenSim writes (tabs, a description comment above each property it wrote, `<tag />` for
empty elements), so that OpenSim opens it and a researcher can move a changed model between
tools.

The document is the input's with the settings applied, not one rebuilt from musclesim's
ModelSpec: what musclesim ignores because it does not change the dynamics (geometry,
markers, appearance) is kept. A property a setting creates goes where OpenSim writes it among
its object's properties, its number in OpenSim's form (17 significant digits); it carries no
description comment (OpenSim adds its own when it saves the model). A relative `controls_file`
is rewritten relative to the new file's folder so it names the same controls. A file OpenSim
wrote, written with no settings, comes out byte for byte the same.
*/

#include "musclesim/io/OsimReader.h"

#include <string>
#include <vector>

namespace musclesim::io {

struct WrittenModel {
    std::string text;               ///< the written document
    ModelSpec model;                ///< the model it describes (what a reader of it gets)
    std::vector<std::string> notes; ///< what was changed besides the settings, one line each
};

/// `xml` (the model file `source_name`) with `settings` applied, checked by reading it (throws
/// OsimError as parseOsimText does), printed for the file `destination_path`.
WrittenModel writeOsimText(const std::string& xml, const std::string& source_name,
                           const std::vector<PropertySetting>& settings,
                           const std::string& destination_path);

/// Writes `model_path` with `settings` applied to `out_path` (atomically: a reader never sees a
/// half-written file). Throws OsimError for a bad model or setting, and when `out_path` names
/// `model_path` itself (the original would be lost); std::runtime_error if it cannot be written.
WrittenModel writeOsimFile(const std::string& model_path,
                           const std::vector<PropertySetting>& settings,
                           const std::string& out_path);

} // namespace musclesim::io
