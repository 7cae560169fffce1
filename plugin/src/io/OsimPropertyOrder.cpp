// Inserting a property where OpenSim 4.5.2 writes it among its object's children, by the order
// of OsimPropertyTable.

#include "OsimPropertyOrder.h"

#include "OsimPropertyTable.h"

#include <algorithm>
#include <cstring>
#include <vector>

namespace musclesim::io::detail {

using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

namespace {

constexpr const char* kAllDefaultsComment =
    "All properties of this object have their default values.";

} // namespace

void insertProperty(XMLElement* object, XMLElement* property) {
    for (XMLNode* c = object->FirstChild(); c; c = c->NextSibling()) {
        if (c->ToComment() && std::strcmp(c->Value(), kAllDefaultsComment) == 0) {
            object->DeleteChild(c);
            break;
        }
    }
    const std::vector<std::string>* order = propertyOrderOf(object->Name());
    const auto rank = [&](const char* tag) {
        const auto it = std::find(order->begin(), order->end(), tag);
        return it == order->end() ? -1 : static_cast<int>(it - order->begin());
    };
    const int own_rank = order ? rank(property->Name()) : -1;
    if (own_rank >= 0) {
        for (XMLElement* c = object->FirstChildElement(); c; c = c->NextSiblingElement()) {
            if (rank(c->Name()) > own_rank) {
                // Before `c` and the comment OpenSim writes above it.
                XMLNode* before = c->PreviousSibling();
                while (before && before->ToComment()) {
                    before = before->PreviousSibling();
                }
                if (before) {
                    object->InsertAfterChild(before, property);
                } else {
                    object->InsertFirstChild(property);
                }
                return;
            }
        }
    }
    object->InsertEndChild(property);
}

} // namespace musclesim::io::detail
