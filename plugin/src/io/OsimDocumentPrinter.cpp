// Printing an .osim document in OpenSim 4.5.2's layout. tinyxml2's own printer indents with
// spaces and writes empty elements as `<tag/>`; OpenSim (SimTK::Xml) writes tabs and
// `<tag />`, and a written model should look like one OpenSim saved.

#include "OsimDocument.h"

#include <string>

namespace musclesim::io::detail {

using tinyxml2::XMLNode;

namespace {

/// XML's escapes for text and attribute values (`quote` also escapes '"').
void appendEscaped(std::string& out, const char* text, bool quote) {
    for (const char* c = text; *c; ++c) {
        switch (*c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            if (quote) {
                out += "&quot;";
                break;
            }
            [[fallthrough]];
        default:
            out += *c;
        }
    }
}

bool isBlank(const char* text) {
    for (const char* c = text; *c; ++c) {
        if (*c != ' ' && *c != '\t' && *c != '\n' && *c != '\r') {
            return false;
        }
    }
    return true;
}

void printNode(const XMLNode* node, int depth, std::string& out);

/// OpenSim writes an empty list of names (a TransformAxis's coordinates, a controller's
/// actuators) as an empty text, `<tag></tag>`, and an empty object as `<tag />`; tinyxml2 reads
/// both as an element without children.
bool isEmptyNameList(const tinyxml2::XMLElement* element) {
    const std::string name = element->Name();
    const tinyxml2::XMLElement* parent =
        element->Parent() ? element->Parent()->ToElement() : nullptr;
    return name == "socket_actuators" ||
           (name == "coordinates" && parent && std::string(parent->Name()) == "TransformAxis");
}

void printElement(const tinyxml2::XMLElement* element, int depth, std::string& out) {
    out.append(depth, '\t');
    out += '<';
    out += element->Name();
    for (const tinyxml2::XMLAttribute* a = element->FirstAttribute(); a; a = a->Next()) {
        out += ' ';
        out += a->Name();
        out += "=\"";
        appendEscaped(out, a->Value(), true);
        out += '"';
    }
    const XMLNode* first = element->FirstChild();
    if (!first) {
        if (isEmptyNameList(element)) {
            out += "></";
            out += element->Name();
            out += ">\n";
        } else {
            out += " />\n";
        }
        return;
    }
    if (first->ToText() && !first->NextSibling()) {
        out += '>';
        appendEscaped(out, first->Value(), false);
        out += "</";
        out += element->Name();
        out += ">\n";
        return;
    }
    out += ">\n";
    for (const XMLNode* child = first; child; child = child->NextSibling()) {
        printNode(child, depth + 1, out);
    }
    out.append(depth, '\t');
    out += "</";
    out += element->Name();
    out += ">\n";
}

void printNode(const XMLNode* node, int depth, std::string& out) {
    if (const auto* element = node->ToElement()) {
        printElement(element, depth, out);
    } else if (const auto* comment = node->ToComment()) {
        out.append(depth, '\t');
        out += "<!--";
        out += comment->Value();
        out += "-->\n";
    } else if (const auto* text = node->ToText()) {
        // Text beside elements (hand-written files): kept on its own line unless blank.
        if (!isBlank(text->Value())) {
            out.append(depth, '\t');
            appendEscaped(out, text->Value(), false);
            out += '\n';
        }
    } else if (const auto* declaration = node->ToDeclaration()) {
        out += "<?";
        out += declaration->Value();
        out += "?>\n";
    } else if (const auto* unknown = node->ToUnknown()) {
        out += "<!";
        out += unknown->Value();
        out += ">\n";
    }
}

} // namespace

std::string printOpenSimDocument(const tinyxml2::XMLDocument& document) {
    std::string out;
    const XMLNode* first = document.FirstChild();
    if (!first || !first->ToDeclaration()) {
        out += "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n";
    }
    for (const XMLNode* node = first; node; node = node->NextSibling()) {
        printNode(node, 0, out);
    }
    return out;
}

} // namespace musclesim::io::detail
