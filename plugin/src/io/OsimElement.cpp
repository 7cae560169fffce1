#include "OsimElement.h"

#include "musclesim/base/NumberText.h"

#include <sstream>

namespace musclesim::io::detail {

using tinyxml2::XMLElement;

std::string OsimContext::where(const XMLElement* element) const {
    const auto it = set_origin.find(element);
    if (it != set_origin.end()) {
        return "--set " + it->second + ": ";
    }
    return source_name + ":" + std::to_string(element ? element->GetLineNum() : 0) + ": ";
}

void OsimContext::fail(const XMLElement* element, const std::string& message) const {
    throw OsimError(where(element) + message);
}

bool isIgnorableTag(const std::string& tag) {
    static const std::set<std::string> kIgnorable = {
        // Geometry and appearance.
        "FrameGeometry",
        "attached_geometry",
        "Appearance",
        "WrapObjectSet",
        "visible_object",
        "VisibleObject",
        "geometry",
        "display_preference",
        "color",
        "scale_factors",
        "socket_frame",
        "default_color",
        // Bookkeeping of lists and documents.
        "groups",
        "credits",
        "publications",
        "length_units",
        "force_units",
        // Sets that do not change the dynamics by themselves.
        "MarkerSet",
        "ContactGeometrySet",
        "ProbeSet",
    };
    return kIgnorable.count(tag) > 0;
}

std::string lastPathComponent(const std::string& path) {
    const auto slash = path.rfind('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string describe(const XMLElement* element) {
    const char* name = element->Attribute("name");
    if (name) {
        return std::string(element->Name()) + " '" + name + "'";
    }
    return "<" + std::string(element->Name()) + ">";
}

ElementReader::ElementReader(const XMLElement* element, const OsimContext& context)
    : m_element(element), m_context(context) {}

std::string ElementReader::name() const {
    const char* n = m_element->Attribute("name");
    return n ? n : "";
}

const XMLElement* ElementReader::child(const char* tag) {
    const XMLElement* c = m_element->FirstChildElement(tag);
    if (c) {
        if (c->NextSiblingElement(tag)) {
            fail(c->NextSiblingElement(tag),
                 "<" + std::string(tag) + "> appears twice in " + describe(m_element));
        }
        m_read.insert(c);
    }
    return c;
}

void ElementReader::ignore(const char* tag) {
    child(tag);
}

namespace {
std::string trimmed(const char* text) {
    std::string s = text ? text : "";
    const auto first = s.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) {
        return "";
    }
    return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

bool parseDouble(const std::string& token, double& value) {
    if (token.empty()) {
        return false;
    }
    const std::optional<double> parsed = parseNumber(token); // locale-independent
    value = parsed.value_or(0.0);
    return parsed.has_value();
}
} // namespace

std::optional<double> ElementReader::number(const char* tag) {
    const XMLElement* c = child(tag);
    if (!c) {
        return std::nullopt;
    }
    const std::string text = trimmed(c->GetText());
    double value = 0.0;
    if (!parseDouble(text, value)) {
        fail(c, "<" + std::string(tag) + "> of " + describe(m_element) + " is '" + text + "', " +
                    whyNotANumber(text));
    }
    return value;
}

double ElementReader::number(const char* tag, double default_value) {
    return number(tag).value_or(default_value);
}

std::optional<bool> ElementReader::flag(const char* tag) {
    const XMLElement* c = child(tag);
    if (!c) {
        return std::nullopt;
    }
    const std::string text = trimmed(c->GetText());
    if (text == "true") {
        return true;
    }
    if (text == "false") {
        return false;
    }
    fail(c, "<" + std::string(tag) + "> of " + describe(m_element) + " is '" + text +
                "'; allowed: true or false");
}

bool ElementReader::flag(const char* tag, bool default_value) {
    return flag(tag).value_or(default_value);
}

std::optional<std::string> ElementReader::text(const char* tag) {
    const XMLElement* c = child(tag);
    if (!c) {
        return std::nullopt;
    }
    return trimmed(c->GetText());
}

std::vector<double> ElementReader::numberList(const char* tag) {
    const XMLElement* c = child(tag);
    if (!c) {
        return {};
    }
    std::istringstream stream(trimmed(c->GetText()));
    std::vector<double> values;
    std::string token;
    while (stream >> token) {
        double value = 0.0;
        if (!parseDouble(token, value)) {
            fail(c, "<" + std::string(tag) + "> of " + describe(m_element) + " has '" + token +
                        "', " + whyNotANumber(token));
        }
        values.push_back(value);
    }
    return values;
}

std::vector<double> ElementReader::numbers(const char* tag, std::size_t count,
                                           const std::vector<double>& default_value) {
    const XMLElement* c = child(tag);
    if (!c) {
        return default_value;
    }
    const std::vector<double> values = numberList(tag);
    if (values.size() != count) {
        fail(c, "<" + std::string(tag) + "> of " + describe(m_element) + " has " +
                    std::to_string(values.size()) + " numbers ('" + trimmed(c->GetText()) +
                    "'); expected " + std::to_string(count) + ", space-separated");
    }
    return values;
}

Vec3d ElementReader::vec3(const char* tag, const Vec3d& default_value) {
    const auto v = numbers(tag, 3, {default_value[0], default_value[1], default_value[2]});
    return {v[0], v[1], v[2]};
}

void ElementReader::finish() const {
    for (const XMLElement* c = m_element->FirstChildElement(); c; c = c->NextSiblingElement()) {
        if (!m_read.count(c) && !isIgnorableTag(c->Name())) {
            const bool from_setting = m_context.set_origin.count(c) > 0;
            fail(c, std::string(from_setting ? "unknown property " : "unsupported element ") + "<" +
                        c->Name() + "> in " + describe(m_element) +
                        (from_setting ? ""
                                      : " (it would change the dynamics, and musclesim does "
                                        "not model it)"));
        }
    }
}

std::vector<const XMLElement*> listObjects(ElementReader& list) {
    std::vector<const XMLElement*> result;
    const XMLElement* objects = list.child("objects");
    if (!objects) {
        return result;
    }
    for (const XMLElement* c = objects->FirstChildElement(); c; c = c->NextSiblingElement()) {
        result.push_back(c);
    }
    return result;
}

} // namespace musclesim::io::detail
