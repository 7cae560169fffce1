// Reading a ForwardTool setup file (io/ForwardTool.h): OpenSim 4.5.2's AbstractTool and
// ForwardTool properties and defaults, paths from the setup's folder.

#include "ForwardSetupDocument.h"
#include "OsimDocument.h"

#include "musclesim/io/ForwardTool.h"

#include "musclesim/base/NumberText.h"

#include <cmath>
#include <filesystem>

namespace musclesim::io {

using detail::ElementReader;
using tinyxml2::XMLElement;

namespace {

namespace fs = std::filesystem;

/// What OpenSim does with a path in a setup: relative ones are taken from the setup's folder
/// (the tool changes into it while it runs).
std::string fromSetupFolder(const std::string& setup_file, const std::string& path) {
    if (path.empty() || fs::path(path).is_absolute()) {
        return path;
    }
    const fs::path folder = fs::path(setup_file).parent_path();
    return (folder.empty() ? fs::path(path) : folder / path).lexically_normal().string();
}

/// The trimmed text of an optional child ("" if absent or empty).
std::string textOf(ElementReader& r, const char* tag) {
    return r.text(tag).value_or("");
}

/// Children listed in a set's <objects>, which must be empty for what musclesim does not run.
void requireEmptyObjects(ElementReader& r, const char* tag, const std::string& why) {
    if (const XMLElement* set = r.child(tag)) {
        ElementReader set_reader(set, r.context());
        const auto objects = detail::listObjects(set_reader);
        if (!objects.empty()) {
            r.fail(objects.front(),
                   detail::describe(objects.front()) + " in <" + tag + ">: " + why);
        }
        set_reader.finish();
    }
}

/// Resolves every relative controls_file of the tool's controllers from the setup's folder.
void resolveControlsFiles(XMLElement* set, const std::string& setup_file) {
    XMLElement* objects = set ? set->FirstChildElement("objects") : nullptr;
    for (XMLElement* c = objects ? objects->FirstChildElement() : nullptr; c;
         c = c->NextSiblingElement()) {
        if (XMLElement* file = c->FirstChildElement("controls_file")) {
            std::string name = file->GetText() ? file->GetText() : "";
            name.erase(0, name.find_first_not_of(" \t\r\n"));
            name.erase(name.find_last_not_of(" \t\r\n") + 1);
            if (!name.empty() && name != "Unassigned") {
                file->SetText(fromSetupFolder(setup_file, name).c_str());
            }
        }
    }
}

int countEnabledControllers(const XMLElement* set) {
    int count = 0;
    const XMLElement* objects = set ? set->FirstChildElement("objects") : nullptr;
    for (const XMLElement* c = objects ? objects->FirstChildElement() : nullptr; c;
         c = c->NextSiblingElement()) {
        const XMLElement* disabled = c->FirstChildElement("isDisabled");
        const XMLElement* enabled = c->FirstChildElement("enabled");
        auto is = [](const XMLElement* e, const char* word) {
            std::string text = e && e->GetText() ? e->GetText() : "";
            return text.find(word) != std::string::npos;
        };
        count += !(is(disabled, "true") || is(enabled, "false"));
    }
    return count;
}

/// An OpenSim 1.x setup's top-level controls_file (before document version 10904) becomes a
/// ControlSetController of the tool, as OpenSim's AbstractTool converts it.
void convertTopLevelControlsFile(tinyxml2::XMLDocument& xml, XMLElement* tool) {
    XMLElement* file = tool->FirstChildElement("controls_file");
    if (!file) {
        return;
    }
    XMLElement* set = tool->FirstChildElement("ControllerSet");
    if (!set) {
        set = xml.NewElement("ControllerSet");
        tool->InsertEndChild(set);
    }
    XMLElement* objects = set->FirstChildElement("objects");
    if (!objects) {
        objects = xml.NewElement("objects");
        set->InsertEndChild(objects);
    }
    XMLElement* controller = xml.NewElement("ControlSetController");
    objects->InsertEndChild(controller);
    controller->InsertEndChild(file); // moved, keeping its line
}

} // namespace

ForwardSetup readForwardSetup(const std::string& path) {
    auto document = std::make_shared<detail::ForwardSetupDocument>();
    document->context.source_name = path;
    ForwardSetup setup;
    setup.setup_file = path;
    try {
        const std::string text = detail::readWholeFile(path, "setup file");
        tinyxml2::XMLDocument& xml = document->xml;
        if (xml.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
            throw OsimError(path + ":" + std::to_string(xml.ErrorLineNum()) + ": malformed XML (" +
                            xml.ErrorName() + ")");
        }
        XMLElement* root = xml.RootElement();
        if (!root || std::string(root->Name()) != "OpenSimDocument") {
            throw OsimError(path + ":" + std::to_string(root ? root->GetLineNum() : 1) +
                            ": not an OpenSim setup file: the root element is <" +
                            (root ? root->Name() : "") + ">, not <OpenSimDocument>");
        }
        XMLElement* tool = root->FirstChildElement();
        if (!tool || std::string(tool->Name()) != "ForwardTool") {
            throw OsimError(path + ":" + std::to_string(tool ? tool->GetLineNum() : 1) +
                            ": not a forward-tool setup: the document holds <" +
                            (tool ? tool->Name() : "") +
                            ">; musclesim forward runs a <ForwardTool> (OpenSim's Forward "
                            "Dynamics tool)");
        }
        const int version = root->IntAttribute("Version", 40000);
        if (version < 10904) {
            convertTopLevelControlsFile(xml, tool);
        }
        const detail::OsimContext& context = document->context;
        ElementReader r(tool, context);
        setup.name = r.name();
        if (setup.name.empty()) {
            r.fail(tool, "<ForwardTool> has no name; it names the output files "
                         "(<ForwardTool name=\"arm26\">)");
        }
        const auto model_file = r.text("model_file");
        if (!model_file || model_file->empty()) {
            r.fail(tool->FirstChildElement("model_file") ? tool->FirstChildElement("model_file")
                                                         : tool,
                   "<ForwardTool> names no <model_file>; it needs the .osim file to run");
        }
        setup.model_file = fromSetupFolder(path, *model_file);
        if (r.flag("replace_force_set", false)) { // ForwardTool's default is false
            r.fail(tool->FirstChildElement("replace_force_set"),
                   "replace_force_set true would run the model without its muscles; musclesim "
                   "runs the model's own forces (set it to false)");
        }
        if (!textOf(r, "force_set_files").empty() || !textOf(r, "actuator_set_files").empty()) {
            const XMLElement* at = tool->FirstChildElement("force_set_files");
            r.fail(at ? at : tool->FirstChildElement("actuator_set_files"),
                   "force-set files are not read by musclesim: add their forces to the model "
                   "file");
        }
        if (r.flag("replace_actuator_set", false)) {
            r.fail(tool->FirstChildElement("replace_actuator_set"),
                   "replace_actuator_set true would run the model without its muscles");
        }
        setup.results_directory = fromSetupFolder(path, r.text("results_directory").value_or("./"));
        const XMLElement* precision = tool->FirstChildElement("output_precision");
        const double digits = r.number("output_precision", 8.0);
        if (!(digits >= 1 && digits <= 20 && digits == std::floor(digits))) {
            r.fail(precision, "output_precision = " + formatNumber(digits) +
                                  "; allowed: a whole number of decimals from 1 to 20");
        }
        setup.output_precision = static_cast<int>(digits);
        setup.initial_time_s = r.number("initial_time", 0.0);
        setup.final_time_s = r.number("final_time", 1.0);
        if (!std::isfinite(setup.initial_time_s) || !std::isfinite(setup.final_time_s) ||
            !(setup.final_time_s > setup.initial_time_s)) {
            r.fail(tool->FirstChildElement("final_time") ? tool->FirstChildElement("final_time")
                                                         : tool,
                   "initial_time = " + formatNumber(setup.initial_time_s) +
                       " s, final_time = " + formatNumber(setup.final_time_s) +
                       " s; allowed: finite times with final_time after initial_time");
        }
        setup.solve_for_equilibrium = r.flag("solve_for_equilibrium_for_auxiliary_states", false);
        const double steps = r.number("maximum_number_of_integrator_steps", 20000.0);
        if (!(steps >= 1 && steps <= 1e9 && steps == std::floor(steps))) {
            r.fail(tool->FirstChildElement("maximum_number_of_integrator_steps"),
                   "maximum_number_of_integrator_steps = " + formatNumber(steps) +
                       "; allowed: a whole number from 1 to 1e9");
        }
        setup.maximum_number_of_integrator_steps = static_cast<int>(steps);
        setup.maximum_step_s = r.number("maximum_integrator_step_size", 1.0);
        setup.minimum_step_s = r.number("minimum_integrator_step_size", 1e-8);
        if (!(setup.minimum_step_s >= 0.0 && setup.maximum_step_s > setup.minimum_step_s &&
              std::isfinite(setup.maximum_step_s))) {
            r.fail(tool->FirstChildElement("minimum_integrator_step_size")
                       ? tool->FirstChildElement("minimum_integrator_step_size")
                       : tool,
                   "minimum_integrator_step_size = " + formatNumber(setup.minimum_step_s) +
                       " s, maximum_integrator_step_size = " + formatNumber(setup.maximum_step_s) +
                       " s; allowed: 0 <= minimum < maximum, both finite");
        }
        setup.error_tolerance = r.number("integrator_error_tolerance", 1e-5);
        if (!(setup.error_tolerance > 0.0 && setup.error_tolerance < 1.0)) {
            r.fail(tool->FirstChildElement("integrator_error_tolerance"),
                   "integrator_error_tolerance = " + formatNumber(setup.error_tolerance) +
                       "; allowed: 0 < tolerance < 1");
        }
        requireEmptyObjects(r, "AnalysisSet",
                            "musclesim's forward tool runs no analyses; `musclesim run` writes "
                            "every muscle output (fiber lengths, forces, moment arms)");
        XMLElement* controllers = tool->FirstChildElement("ControllerSet");
        r.child("ControllerSet");
        resolveControlsFiles(controllers, path);
        document->controllers = controllers;
        setup.num_controllers = countEnabledControllers(controllers);
        if (!textOf(r, "external_loads_file").empty()) {
            r.fail(tool->FirstChildElement("external_loads_file"),
                   "external loads are not applied by musclesim; remove external_loads_file");
        }
        r.ignore("external_loads_model_kinematics_file"); // only with external loads
        r.ignore("lowpass_cutoff_frequency_for_load_kinematics");
        const std::string states_file = textOf(r, "states_file");
        setup.states_file = states_file == "Unassigned" ? "" : fromSetupFolder(path, states_file);
        if (r.flag("use_specified_dt", false)) {
            r.fail(tool->FirstChildElement("use_specified_dt"),
                   "use_specified_dt true (stepping at the states file's times) is not "
                   "implemented; set it to false for error-controlled steps");
        }
        r.finish();
    } catch (const OsimError& e) {
        throw ForwardSetupError(e.what());
    }
    setup.document = std::move(document);
    return setup;
}

} // namespace musclesim::io
