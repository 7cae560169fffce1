// A ControlSet file (the .xml a ControlSetController's controls_file names; what OpenSim's CMC
// and static optimization write): one ControlLinear or ControlConstant per control, evaluated
// as OpenSim's ControlSetController evaluates them (physics/functions/ControlLinear.h).

#include "musclesim/io/ControlsFile.h"

#include "OsimDocument.h"
#include "OsimElement.h"

#include "musclesim/base/NumberText.h"
#include "musclesim/base/ParameterError.h"
#include "musclesim/physics/functions/ControlLinear.h"

#include <tinyxml2.h>

#include <cmath>

namespace musclesim::io {

using detail::ElementReader;
using detail::OsimContext;
using tinyxml2::XMLElement;

namespace {

/// The properties every OpenSim Control has that only optimizers use (bounds, filtering) or
/// that OpenSim ignores here: read, so a file that has them is accepted, and not applied
/// (OpenSim's ControlSetController applies no bounds and no filter either).
void ignoreOptimizerProperties(ElementReader& r) {
    for (const char* tag : {"is_model_control", "default_min", "default_max", "filter_on",
                            "min_nodes", "max_nodes", "kp", "kv"}) {
        r.ignore(tag);
    }
}

std::shared_ptr<const ExcitationSource> readControlLinear(ElementReader r) {
    ControlLinear::Options options;
    options.extrapolate = r.flag("extrapolate", options.extrapolate);
    options.use_steps = r.flag("use_steps", options.use_steps);
    ignoreOptimizerProperties(r);
    std::vector<double> t, value;
    const XMLElement* nodes = r.child("x_nodes");
    if (nodes) {
        for (const XMLElement* node = nodes->FirstChildElement(); node;
             node = node->NextSiblingElement()) {
            if (std::string(node->Name()) != "ControlLinearNode") {
                r.fail(node, "<x_nodes> of " + detail::describe(r.element()) + " holds <" +
                                 node->Name() + ">; allowed: <ControlLinearNode>");
            }
            ElementReader n(node, r.context());
            t.push_back(n.number("t", 0.0)); // OpenSim's node defaults: t = 0, value = 0
            value.push_back(n.number("value", 0.0));
            n.finish();
        }
    }
    r.finish();
    if (t.empty()) {
        r.fail(nodes ? nodes : r.element(),
               detail::describe(r.element()) +
                   " has no <ControlLinearNode> in <x_nodes>; OpenSim's value would be NaN at "
                   "every time: give at least one node");
    }
    try {
        return std::make_shared<ControlLinear>(std::move(t), std::move(value), options);
    } catch (const InvalidParameterError& e) {
        r.fail(nodes, detail::describe(r.element()) + ": " + e.what());
    }
}

std::shared_ptr<const ExcitationSource> readControlConstant(ElementReader r) {
    const double value = r.number("value", 0.0);
    r.ignore("extrapolate");
    ignoreOptimizerProperties(r);
    r.finish();
    if (!std::isfinite(value)) {
        r.fail(r.element(), detail::describe(r.element()) + ": value = " + formatNumber(value) +
                                "; allowed: a finite number");
    }
    return std::make_shared<ConstantExcitation>(value);
}

/// "BRA.excitation" -> "BRA": OpenSim strips the suffix when the name is longer than it.
std::string actuatorOfControl(const std::string& control_name) {
    const std::string suffix = ".excitation";
    if (control_name.size() > suffix.size() &&
        control_name.compare(control_name.size() - suffix.size(), suffix.size(), suffix) == 0) {
        return control_name.substr(0, control_name.size() - suffix.size());
    }
    return control_name;
}

} // namespace

ControlsByActuator readControlSetFile(const std::string& path) {
    std::string xml;
    try {
        xml = detail::readWholeFile(path, "controls file");
    } catch (const std::exception& e) {
        throw ControlsFileError(e.what());
    }
    tinyxml2::XMLDocument document;
    OsimContext context{path, {}};
    try {
        if (document.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
            throw OsimError(path + ":" + std::to_string(document.ErrorLineNum()) +
                            ": malformed XML (" + document.ErrorName() + ")");
        }
        // OpenSim writes <OpenSimDocument><ControlSet>; a bare <ControlSet> reads the same.
        const XMLElement* root = document.RootElement();
        const XMLElement* set = root && std::string(root->Name()) == "OpenSimDocument"
                                    ? root->FirstChildElement("ControlSet")
                                    : root;
        if (!set || std::string(set->Name()) != "ControlSet") {
            throw OsimError(path + ":" + std::to_string(root ? root->GetLineNum() : 1) +
                            ": not a ControlSet file: it holds no <ControlSet>");
        }
        ElementReader set_reader(set, context);
        ControlsByActuator controls;
        std::map<std::string, const XMLElement*> where;
        for (const XMLElement* e : detail::listObjects(set_reader)) {
            const std::string type = e->Name();
            const std::string name = e->Attribute("name") ? e->Attribute("name") : "";
            if (name.empty()) {
                context.fail(e, "<" + type +
                                    "> has no name; it names the actuator it controls "
                                    "(e.g. name=\"BRA.excitation\")");
            }
            const std::string actuator = actuatorOfControl(name);
            if (where.count(actuator)) {
                context.fail(e, detail::describe(e) + " controls '" + actuator +
                                    "', which the control at line " +
                                    std::to_string(where.at(actuator)->GetLineNum()) +
                                    " already controls");
            }
            where[actuator] = e;
            if (type == "ControlLinear") {
                controls[actuator] = readControlLinear(ElementReader(e, context));
            } else if (type == "ControlConstant") {
                controls[actuator] = readControlConstant(ElementReader(e, context));
            } else {
                context.fail(e, "unsupported control " + detail::describe(e) +
                                    " (musclesim reads ControlLinear and ControlConstant)");
            }
        }
        set_reader.finish();
        if (controls.empty()) {
            context.fail(set, "the ControlSet holds no control");
        }
        return controls;
    } catch (const OsimError& e) {
        throw ControlsFileError(std::string("controls file ") + e.what());
    }
}

} // namespace musclesim::io
