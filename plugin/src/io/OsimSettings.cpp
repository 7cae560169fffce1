// --set COMPONENT.PROPERTY=VALUE: parsing, and applying a setting to an .osim document before it
// is read.

#include "OsimSettings.h"

#include "OsimPropertyOrder.h"

#include "musclesim/base/NumberText.h"

#include <sstream>

#include <vector>

namespace musclesim::io {

using tinyxml2::XMLElement;

PropertySetting parsePropertySetting(const std::string& text) {
    const auto equals = text.find('=');
    const std::string target = text.substr(0, equals);
    // The component ends at the first '.' after its last '/' (paths contain no dots).
    const auto last_slash = target.rfind('/');
    const auto dot = target.find('.', last_slash == std::string::npos ? 0 : last_slash);
    if (equals == std::string::npos || dot == std::string::npos || dot == 0 ||
        dot + 1 >= target.size()) {
        throw OsimError(
            "--set " + text +
            ": expected COMPONENT.PROPERTY=VALUE, e.g. biceps.max_isometric_force=109 or "
            "/jointset/elbow/elbow_coord_0.default_value=1.2");
    }
    PropertySetting setting;
    setting.text = text;
    setting.component = target.substr(0, dot);
    setting.value = text.substr(equals + 1);
    std::string rest = target.substr(dot + 1);
    for (std::size_t start = 0;;) {
        const auto next = rest.find('.', start);
        const std::string part = rest.substr(start, next - start);
        if (part.empty()) {
            throw OsimError("--set " + text + ": empty property name in '" + rest + "'");
        }
        setting.property_path.push_back(part);
        if (next == std::string::npos) {
            break;
        }
        start = next + 1;
    }
    return setting;
}

namespace detail {

namespace {

/// Elements below `scope` with the given name attribute, looking through unnamed list elements
/// (<objects>, <coordinates>, <frames>) but not into named components other than matches.
void findNamed(XMLElement* scope, const std::string& name, bool recurse_into_named,
               std::vector<XMLElement*>& found) {
    for (XMLElement* c = scope->FirstChildElement(); c; c = c->NextSiblingElement()) {
        const char* n = c->Attribute("name");
        if (n && name == n) {
            found.push_back(c);
        }
        if (!n || recurse_into_named) {
            findNamed(c, name, recurse_into_named, found);
        }
    }
}

/// The component path of `e`: the names of its named ancestors below the Model.
std::string pathOf(const XMLElement* e) {
    std::string path;
    for (; e && std::string(e->Name()) != "Model";
         e = e->Parent() ? e->Parent()->ToElement() : nullptr) {
        if (const char* name = e->Attribute("name")) {
            path = "/" + std::string(name) + path;
        }
    }
    return path;
}

XMLElement* resolveComponent(XMLElement* model, const PropertySetting& s) {
    std::vector<XMLElement*> found;
    if (s.component[0] == '/') {
        // A path: each segment names a component directly inside the previous one (through lists).
        XMLElement* scope = model;
        std::size_t start = 1;
        while (start <= s.component.size()) {
            const auto next = s.component.find('/', start);
            const std::string segment = s.component.substr(start, next - start);
            std::vector<XMLElement*> matches;
            findNamed(scope, segment, false, matches);
            if (matches.size() != 1) {
                throw OsimError("--set " + s.text + ": no component '" + segment + "' in '" +
                                s.component.substr(0, start - 1 == 0 ? 1 : start - 1) + "'");
            }
            scope = matches[0];
            if (next == std::string::npos) {
                break;
            }
            start = next + 1;
        }
        return scope;
    }
    findNamed(model, s.component, true, found);
    if (found.empty() && s.component == "model") {
        return model; // the Model's own properties, listed as model.PROPERTY (ModelListing)
    }
    if (found.empty()) {
        throw OsimError("--set " + s.text + ": the model has no component named '" + s.component +
                        "'");
    }
    if (found.size() > 1) {
        std::string paths;
        for (const XMLElement* e : found) {
            paths += " " + pathOf(e);
        }
        throw OsimError("--set " + s.text + ": '" + s.component +
                        "' names several components; use a path:" + paths);
    }
    return found[0];
}

/// `value` as OpenSim writes numbers (17 significant digits, space-separated) when it is one or
/// more numbers, so a written model holds what OpenSim would save; any other text unchanged.
std::string inOpenSimsNumberForm(const std::string& value) {
    std::istringstream words(value);
    std::string word, formatted;
    while (words >> word) {
        const auto number = parseNumber(word);
        if (!number) {
            return value;
        }
        formatted += (formatted.empty() ? "" : " ") + formatNumber(*number, 17);
    }
    return formatted.empty() ? value : formatted;
}

} // namespace

/// A joint's `parent_frame` or `child_frame`, as the listing names them (ModelListing): the
/// offset frame its socket names, among the joint's <frames>; nullptr if it has none such.
XMLElement* jointFrame(XMLElement* joint, const std::string& which) {
    const XMLElement* socket = joint->FirstChildElement(("socket_" + which).c_str());
    XMLElement* frames = joint->FirstChildElement("frames");
    if (!socket || !socket->GetText() || !frames) {
        return nullptr;
    }
    const std::string name = socket->GetText();
    for (XMLElement* f = frames->FirstChildElement(); f; f = f->NextSiblingElement()) {
        if (f->Attribute("name") && name == f->Attribute("name")) {
            return f;
        }
    }
    return nullptr;
}

void applySetting(tinyxml2::XMLDocument& document, XMLElement* model, const PropertySetting& s,
                  OsimContext& context) {
    XMLElement* element = resolveComponent(model, s);
    std::size_t first = 0;
    if (s.property_path.size() == 2 &&
        (s.property_path[0] == "parent_frame" || s.property_path[0] == "child_frame")) {
        if (XMLElement* frame = jointFrame(element, s.property_path[0])) {
            element = frame; // JOINT.parent_frame.translation: the frame's own property
            first = 1;
        }
    }
    for (std::size_t k = first; k < s.property_path.size(); ++k) {
        const std::string& tag = s.property_path[k];
        if (isIgnorableTag(tag)) {
            throw OsimError("--set " + s.text + ": <" + tag +
                            "> does not affect the simulation and musclesim ignores it");
        }
        XMLElement* next = element->FirstChildElement(tag.c_str());
        if (!next) {
            // Absent: the property is at its default in the file. Create it; if musclesim does
            // not know it, the read refuses it as an unknown property.
            next = document.NewElement(tag.c_str());
            insertProperty(element, next);
        }
        element = next;
    }
    if (element->FirstChildElement()) {
        throw OsimError("--set " + s.text + ": <" + s.property_path.back() +
                        "> is an object, not a value; name one of its properties");
    }
    element->SetText(inOpenSimsNumberForm(s.value).c_str());
    context.set_origin[element] = s.text;
}

} // namespace detail
} // namespace musclesim::io
