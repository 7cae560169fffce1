// OpenSim 2.x-3.x model documents upgraded as OpenSim 4.5.2 upgrades them on load (the version
// thresholds are OpenSim's: XMLDocument's list and each class's updateFromXMLNode).

#include "OsimUpgrade.h"

#include "OsimElement.h"
#include "OsimPropertyTable.h"

#include "musclesim/base/NumberText.h"

#include <map>
#include <set>
#include <sstream>

namespace musclesim::io::detail {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

namespace {

/// Old type names OpenSim 4.5.2 still reads, and the names it reads them as.
const std::map<std::string, std::string>& typeAliases() {
    static const std::map<std::string, std::string> kAliases = {
        {"ActuatorSet", "ForceSet"},
        {"MuscleWrap", "PathWrap"},
        {"MuscleWrapSet", "PathWrapSet"},
        {"MusclePoint", "PathPoint"},
        {"MuscleViaPoint", "ConditionalPathPoint"},
        {"MovingMusclePoint", "MovingPathPoint"},
        {"MusclePointSet", "PathPointSet"},
        {"NaturalCubicSpline", "SimmSpline"},
        {"natCubicSpline", "SimmSpline"},
    };
    return kAliases;
}

class Upgrade {
public:
    Upgrade(XMLElement* model, int version, const std::string& source_name)
        : m_model(model), m_document(model->GetDocument()), m_version(version),
          m_source(source_name) {}

    std::vector<std::string> run() {
        renameAliases(m_model);
        XMLElement* bodies = m_model->FirstChildElement("BodySet");
        if (m_version < 30501 && bodies) {
            moveGroundOut(bodies);
            moveJointsOut(bodies);
        }
        forEachDescendant(m_model, [&](XMLElement* e) { upgradeElement(e); });
        return m_notes;
    }

private:
    [[noreturn]] void fail(const XMLElement* at, const std::string& message) const {
        throw OsimError(m_source + ":" + std::to_string(at ? at->GetLineNum() : 0) + ": " +
                        message + " (in upgrading this OpenSim " +
                        std::to_string(m_version / 10000) + ".x document)");
    }

    template <class Visit> static void forEachDescendant(XMLElement* element, Visit&& visit) {
        for (XMLElement* c = element->FirstChildElement(); c;) {
            XMLElement* next = c->NextSiblingElement(); // visit may move or delete c
            visit(c);
            forEachDescendant(c, visit);
            c = next;
        }
    }

    static std::string textOf(const XMLElement* e) { return e && e->GetText() ? e->GetText() : ""; }

    XMLElement* newElement(const char* tag, const std::string& text = "") {
        XMLElement* e = m_document->NewElement(tag);
        if (!text.empty()) {
            e->SetText(text.c_str());
        }
        return e;
    }

    /// The numbers of `text` written as OpenSim's upgrade writes them: C++'s default stream
    /// form, 6 significant digits.
    std::string sixDigits(const XMLElement* at, const std::string& text, std::size_t count) {
        std::istringstream in(text);
        std::string word, out;
        std::size_t n = 0;
        while (in >> word) {
            const auto value = parseNumber(word);
            if (!value) {
                fail(at, "'" + word + "' in <" + at->Name() + "> is " + whyNotANumber(word));
            }
            out += (n++ ? " " : "") + formatNumber(*value, 6);
        }
        if (n != count) {
            fail(at, "<" + std::string(at->Name()) + "> holds " + std::to_string(n) +
                         " numbers; it needs " + std::to_string(count));
        }
        return out;
    }

    void renameAliases(XMLElement* element) {
        forEachDescendant(element, [&](XMLElement* e) {
            const auto alias = typeAliases().find(e->Name());
            if (alias != typeAliases().end()) {
                e->SetName(alias->second.c_str());
            }
        });
    }

    /// Every member of `set` (a set's <objects>, or the set itself in the oldest files).
    static std::vector<XMLElement*> membersOf(XMLElement* set) {
        XMLElement* list = set->FirstChildElement("objects");
        std::vector<XMLElement*> members;
        for (XMLElement* e = (list ? list : set)->FirstChildElement(); e;
             e = e->NextSiblingElement()) {
            if (std::string(e->Name()) != "groups" && std::string(e->Name()) != "objects") {
                members.push_back(e);
            }
        }
        return members;
    }

    static XMLElement* objectsOf(XMLElement* set) {
        XMLElement* list = set->FirstChildElement("objects");
        if (!list) {
            list = set->GetDocument()->NewElement("objects");
            set->InsertFirstChild(list);
        }
        return list;
    }

    /// The body named ground becomes <Ground> (before BodySet), keeping its wrap objects and
    /// display; its mass, inertia and empty <Joint> are dropped.
    void moveGroundOut(XMLElement* bodies) {
        for (XMLElement* body : membersOf(bodies)) {
            if (textOrEmpty(body->Attribute("name")) != "ground") {
                continue;
            }
            XMLElement* ground = newElement("Ground");
            ground->SetAttribute("name", "ground");
            for (const char* kept : {"VisibleObject", "WrapObjectSet"}) {
                if (XMLElement* e = body->FirstChildElement(kept)) {
                    ground->InsertEndChild(e);
                }
            }
            if (tinyxml2::XMLNode* before = bodies->PreviousSibling()) {
                m_model->InsertAfterChild(before, ground);
            } else {
                m_model->InsertFirstChild(ground);
            }
            body->Parent()->DeleteChild(body);
        }
    }

    static std::string textOrEmpty(const char* text) { return text ? text : ""; }

    /// Each body's joint moves into a new JointSet after BodySet, with its frames (OpenSim's
    /// Model and Joint updateFromXMLNode for < 30501 and < 30505).
    void moveJointsOut(XMLElement* bodies) {
        XMLElement* joint_set = newElement("JointSet");
        joint_set->SetAttribute("name", "jointset");
        XMLElement* joints = newElement("objects");
        joint_set->InsertEndChild(joints);
        m_model->InsertAfterChild(bodies, joint_set);
        for (XMLElement* body : membersOf(bodies)) {
            const std::string child = textOrEmpty(body->Attribute("name"));
            XMLElement* holder = body->FirstChildElement("Joint");
            XMLElement* joint = holder ? holder->FirstChildElement() : nullptr;
            if (!joint) {
                fail(holder ? holder : body, "body '" + child + "' has no joint to its parent");
            }
            joints->InsertEndChild(joint);
            body->DeleteChild(holder);
            addFrames(joint, child);
        }
    }

    void addFrames(XMLElement* joint, const std::string& child) {
        XMLElement* parent_body = joint->FirstChildElement("parent_body");
        if (!parent_body) {
            fail(joint, describe(joint) + " names no <parent_body>");
        }
        const std::string parent = lastPathComponent(textOf(parent_body));
        const auto vector = [&](const char* tag) {
            XMLElement* e = joint->FirstChildElement(tag);
            const std::string text = e ? sixDigits(e, textOf(e), 3) : "0 0 0";
            if (e) {
                joint->DeleteChild(e);
            }
            return text;
        };
        const std::string parent_translation = vector("location_in_parent");
        const std::string parent_orientation = vector("orientation_in_parent");
        // "location"/"orientation" before 30500, "location_in_child"/"orientation_in_child" after.
        std::string child_translation =
            vector(m_version < 30500 ? "location" : "location_in_child");
        std::string child_orientation =
            vector(m_version < 30500 ? "orientation" : "orientation_in_child");
        joint->DeleteChild(parent_body);

        XMLElement* frames = newElement("frames");
        const auto frame = [&](const std::string& body, const std::string& translation,
                               const std::string& orientation) {
            XMLElement* f = newElement("PhysicalOffsetFrame");
            f->SetAttribute("name", (body + "_offset").c_str());
            f->InsertEndChild(
                newElement("socket_parent", body == "ground" ? "/ground" : "/bodyset/" + body));
            f->InsertEndChild(newElement("translation", translation));
            f->InsertEndChild(newElement("orientation", orientation));
            frames->InsertEndChild(f);
        };
        frame(parent, parent_translation, parent_orientation);
        frame(child, child_translation, child_orientation);
        std::string parent_socket = parent + "_offset", child_socket = child + "_offset";
        if (XMLElement* reverse = joint->FirstChildElement("reverse")) {
            if (textOf(reverse).find("true") != std::string::npos) {
                std::swap(parent_socket, child_socket); // OpenSim swaps the two connectees
            }
            joint->DeleteChild(reverse);
        }
        joint->InsertFirstChild(newElement("socket_child_frame", child_socket));
        joint->InsertFirstChild(newElement("socket_parent_frame", parent_socket));

        if (XMLElement* set = joint->FirstChildElement("CoordinateSet")) {
            XMLElement* coordinates = newElement("coordinates");
            for (XMLElement* c : membersOf(set)) {
                coordinates->InsertEndChild(c);
            }
            joint->InsertAfterChild(joint->FirstChildElement("socket_child_frame"), coordinates);
            joint->DeleteChild(set);
        }
        joint->InsertEndChild(frames);
    }

    /// The per-class conversions of one element.
    void upgradeElement(XMLElement* e) {
        const std::string type = e->Name();
        if (type == "Body" && m_version < 30500) {
            mergeInertia(e);
        }
        if (type == "TransformAxis") {
            unwrapFunction(e);
        }
        if ((type == "PathPoint" || type == "ConditionalPathPoint") && m_version < 30505) {
            bodyToFrameSocket(e);
        }
        if (type == "ConditionalPathPoint" && m_version < 30505) {
            coordinateToSocket(e);
        }
        if (type == "MovingPathPoint") {
            fail(e, "a MovingPathPoint is not upgraded (musclesim reads PathPoints and "
                    "ConditionalPathPoints)");
        }
        if (type == "GeometryPath" && !e->Attribute("name")) {
            e->SetAttribute("name", "path");
        }
        if (XMLElement* disabled = e->FirstChildElement("isDisabled"); disabled && isForce(e)) {
            const bool off = textOf(disabled).find("true") != std::string::npos;
            e->InsertAfterChild(disabled, newElement("appliesForce", off ? "false" : "true"));
            e->DeleteChild(disabled);
        }
        if (isMuscle(type)) {
            upgradeMuscle(e);
        }
        removeWhatOpenSimIgnores(e);
    }

    static bool isMuscle(const std::string& type) {
        return type == "Thelen2003Muscle" || type == "Millard2012EquilibriumMuscle";
    }
    static bool isForce(const XMLElement* e) {
        const XMLElement* parent = e->Parent() ? e->Parent()->ToElement() : nullptr;
        const XMLElement* set =
            parent && std::string(parent->Name()) == "objects" && parent->Parent()
                ? parent->Parent()->ToElement()
                : parent;
        return set && std::string(set->Name()) == "ForceSet";
    }

    void mergeInertia(XMLElement* body) {
        static const char* const kParts[] = {"inertia_xx", "inertia_yy", "inertia_zz",
                                             "inertia_xy", "inertia_xz", "inertia_yz"};
        static const char* const kDefaults[] = {"1", "1", "1", "0", "0", "0"};
        if (!body->FirstChildElement("inertia_xx") && body->FirstChildElement("inertia")) {
            return;
        }
        std::string merged;
        XMLElement* first = nullptr;
        for (int k = 0; k < 6; ++k) {
            XMLElement* part = body->FirstChildElement(kParts[k]);
            merged += (k ? " " : "") + (part ? sixDigits(part, textOf(part), 1) : kDefaults[k]);
            if (part && !first) {
                first = part;
            } else if (part) {
                body->DeleteChild(part);
            }
        }
        XMLElement* inertia = newElement("inertia", merged);
        if (first) {
            body->InsertAfterChild(first, inertia);
            body->DeleteChild(first);
        } else {
            body->InsertEndChild(inertia);
        }
    }

    /// <function><LinearFunction>...</LinearFunction></function>: the older spelling of the
    /// function property, <LinearFunction name="function">.
    void unwrapFunction(XMLElement* axis) {
        XMLElement* wrapper = axis->FirstChildElement("function");
        XMLElement* function = wrapper ? wrapper->FirstChildElement() : nullptr;
        if (!function) {
            return; // an empty <function/>: the reader applies OpenSim's default
        }
        function->SetAttribute("name", "function");
        axis->InsertAfterChild(wrapper, function);
        axis->DeleteChild(wrapper);
    }

    void bodyToFrameSocket(XMLElement* point) {
        XMLElement* body = point->FirstChildElement("body");
        if (!body) {
            return;
        }
        const std::string name = lastPathComponent(textOf(body));
        point->InsertFirstChild(
            newElement("socket_parent_frame", name == "ground" ? "/ground" : "/bodyset/" + name));
        point->DeleteChild(body);
    }

    /// A conditional point's coordinate name becomes its coordinate socket (OpenSim writes the
    /// joint's path; the reader needs the name).
    void coordinateToSocket(XMLElement* point) {
        XMLElement* coordinate = point->FirstChildElement("coordinate");
        if (!coordinate) {
            coordinate = point->FirstChildElement("coordinates"); // 2.0's spelling
        }
        if (!coordinate) {
            return;
        }
        point->InsertAfterChild(coordinate,
                                newElement("socket_coordinate", trimmed(textOf(coordinate))));
        point->DeleteChild(coordinate);
    }

    void upgradeMuscle(XMLElement* muscle) {
        if (m_version <= 20301) {
            if (XMLElement* old = muscle->FirstChildElement("pennation_angle")) {
                old->SetName("pennation_angle_at_optimal");
            }
        }
        if (m_version < 30513) {
            // The muscle's own control range applies instead (Thelen's min_control is a_min).
            const auto removeIf = [&](const char* tag, double value) {
                XMLElement* e = muscle->FirstChildElement(tag);
                const auto number = e ? parseNumber(trimmed(textOf(e))) : std::nullopt;
                if (number && *number == value) {
                    muscle->DeleteChild(e);
                }
            };
            removeIf("min_control", 0.0);
            removeIf("max_control", 1.0);
        }
    }

    static std::string trimmed(const std::string& text) {
        const auto first = text.find_first_not_of(" \t\r\n");
        const auto last = text.find_last_not_of(" \t\r\n");
        return first == std::string::npos ? "" : text.substr(first, last - first + 1);
    }

    /// OpenSim reads an element's declared properties and ignores every other child; musclesim's
    /// reader refuses what it does not know, so for the types it reads those children go, each
    /// kind said once.
    void removeWhatOpenSimIgnores(XMLElement* e) {
        static const std::set<std::string> kPruned = {"Body",
                                                      "PinJoint",
                                                      "Coordinate",
                                                      "PathPoint",
                                                      "Thelen2003Muscle",
                                                      "Millard2012EquilibriumMuscle",
                                                      "PhysicalOffsetFrame"};
        const std::vector<std::string>* order = propertyOrderOf(e->Name());
        if (!order || !kPruned.count(e->Name())) {
            return;
        }
        const std::set<std::string> known(order->begin(), order->end());
        for (XMLElement* c = e->FirstChildElement(); c;) {
            XMLElement* next = c->NextSiblingElement();
            const std::string tag = c->Name();
            if (!known.count(tag) && !isIgnorableTag(tag) && tag != "socket_parent_frame" &&
                tag != "socket_child_frame") {
                const std::string note = std::string(e->Name()) + " <" + tag + ">";
                // motion_type is OpenSim's own to drop (it derives the motion type).
                if (tag != "motion_type" && m_said.insert(note).second) {
                    m_notes.push_back(m_source + ": " + note +
                                      " is not an OpenSim 4 property: ignored, as OpenSim 4.5.2 "
                                      "ignores it");
                }
                e->DeleteChild(c);
            }
            c = next;
        }
    }

    XMLElement* m_model;
    XMLDocument* m_document;
    int m_version;
    std::string m_source;
    std::vector<std::string> m_notes;
    std::set<std::string> m_said;
};

} // namespace

std::vector<std::string> upgradeOpenSim3Model(XMLElement* root, XMLElement* model, int version,
                                              const std::string& source_name) {
    if (version < kOldestUpgradedVersion) {
        throw OsimError(source_name + ":" + std::to_string(root->GetLineNum()) +
                        ": written by OpenSim 1.x (Version=\"" + std::to_string(version) +
                        "\"); musclesim upgrades OpenSim 2.x and 3.x documents (Version 20000 "
                        "and newer): open and save the model in OpenSim 4");
    }
    std::vector<std::string> notes = Upgrade(model, version, source_name).run();
    root->SetAttribute("Version", kUpgradedVersion);
    return notes;
}

} // namespace musclesim::io::detail
