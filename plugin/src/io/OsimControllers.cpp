#include "OsimControllers.h"

#include "OsimFunctions.h"

#include "musclesim/base/NumberText.h"
#include "musclesim/base/ParameterError.h"
#include "musclesim/io/ControlsFile.h"
#include "musclesim/io/ReflexText.h"
#include "musclesim/support/Log.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace musclesim::io::detail {

using tinyxml2::XMLElement;

namespace {

/// Actuator name -> its excitation, and the controller element that set it (for messages).
struct Controls {
    std::map<std::string, std::shared_ptr<const ExcitationSource>> excitations;
    std::map<std::string, const XMLElement*> source;
    std::map<std::string, std::string> file; // the controls file a control came from, if any
    std::map<std::string, const OsimContext*> context; // the file the controller is in
};

void addControl(ElementReader& r, Controls& controls, const std::string& actuator,
                std::shared_ptr<const ExcitationSource> excitation, const std::string& file = "") {
    if (controls.source.count(actuator)) {
        const std::string other =
            controls.context.at(actuator)->where(controls.source.at(actuator));
        r.fail(r.element(), "actuator '" + actuator + "' is controlled twice (also at " +
                                other.substr(0, other.size() - 2) +
                                "); musclesim takes one control per muscle");
    }
    controls.source[actuator] = r.element();
    controls.context[actuator] = &r.context();
    controls.excitations[actuator] = std::move(excitation);
    if (!file.empty()) {
        controls.file[actuator] = file;
    }
}

/// The controls file a controller names, resolved as OpenSim does (working folder, then beside
/// the model), or "" if it names none.
std::string resolveNamedControlsFile(ElementReader& r) {
    const auto name = r.text("controls_file");
    if (!name || name->empty()) {
        return "";
    }
    try {
        return resolveControlsFile(*name, r.context().source_name);
    } catch (const ControlsFileError& e) {
        r.fail(r.element()->FirstChildElement("controls_file"), e.what());
    }
}

/// The actuators a controller names by <socket_actuators> (4.x paths) or <actuator_list>.
std::vector<std::string> actuatorsNamedBy(ElementReader& r) {
    const auto names = r.text("socket_actuators");
    const auto old_names = r.text("actuator_list");
    std::istringstream stream(names ? *names : old_names.value_or(""));
    std::vector<std::string> actuators;
    for (std::string name; stream >> name;) {
        actuators.push_back(lastPathComponent(name));
    }
    return actuators;
}

void readPrescribedController(ElementReader r, Controls& controls) {
    if (!r.flag("enabled", true) || r.flag("isDisabled", false)) {
        return; // a disabled controller adds nothing, whatever it holds
    }
    const XMLElement* naming = r.element()->FirstChildElement("socket_actuators");
    naming = naming ? naming : r.element()->FirstChildElement("actuator_list");
    std::vector<std::string> actuators = actuatorsNamedBy(r);
    std::vector<std::shared_ptr<const ExcitationSource>> functions;
    if (const XMLElement* set = r.child("FunctionSet")) {
        ElementReader set_reader(set, r.context());
        for (const XMLElement* f : listObjects(set_reader)) {
            functions.push_back(readOsimFunction(ElementReader(f, r.context())));
        }
        set_reader.finish();
    }
    if (functions.size() != actuators.size()) {
        r.fail(naming ? naming : r.element(),
               describe(r.element()) + " names " + std::to_string(actuators.size()) +
                   " actuator(s) but has " + std::to_string(functions.size()) +
                   " control function(s); it needs one per actuator");
    }
    // A controls file adds a function per column (OpenSim's rules: a column for an actuator
    // that already has a function is ignored; any other actuator joins the controller).
    const std::size_t named = actuators.size(); // the rest come from the controls file
    const std::string file = resolveNamedControlsFile(r);
    const XMLElement* method_element = r.element()->FirstChildElement("interpolation_method");
    const double method = r.number("interpolation_method", 1.0);
    if (!file.empty()) {
        if (method != std::floor(method)) {
            r.fail(method_element, describe(r.element()) + ": interpolation_method = " +
                                       formatNumber(method) + " is not an integer");
        }
        ControlsByActuator columns;
        try {
            columns = readPrescribedControls(file, static_cast<int>(method));
        } catch (const ControlsFileError& e) {
            r.fail(r.element()->FirstChildElement("controls_file"), e.what());
        }
        logMessage(LogLevel::Info, describe(r.element()) + ": controls from " + file +
                                       " (interpolation_method " +
                                       std::to_string(static_cast<int>(method)) + ")");
        for (auto& [actuator, function] : columns) {
            if (std::find(actuators.begin(), actuators.end(), actuator) == actuators.end()) {
                actuators.push_back(actuator);
                functions.push_back(std::make_shared<DescribedExcitation>(
                    function, function->describe() + ", column '" + actuator + "' of " + file +
                                  " (interpolation_method " +
                                  std::to_string(static_cast<int>(method)) + ")"));
            }
        }
    }
    r.finish();
    for (std::size_t k = 0; k < actuators.size(); ++k) {
        addControl(r, controls, actuators[k], functions[k], k >= named ? file : "");
    }
}

void readControlSetController(ElementReader r, Controls& controls) {
    if (!r.flag("enabled", true) || r.flag("isDisabled", false)) {
        return; // a disabled controller adds nothing, whatever it holds
    }
    // Its controls name the actuators they drive (OpenSim connects each by its control's name);
    // the actuators it lists only join them, and one without a control gets nothing from it.
    actuatorsNamedBy(r);
    const auto name = r.text("controls_file");
    if (r.child("ControlSet")) {
        r.fail(r.element(),
               describe(r.element()) +
                   " holds an inline ControlSet; musclesim reads a ControlSetController's "
                   "controls from its controls_file (a .sto table or a ControlSet .xml)");
    }
    if (!name || name->empty()) {
        // OpenSim disables such a controller with a warning; so does musclesim.
        logMessage(LogLevel::Warning, r.context().where(r.element()) + describe(r.element()) +
                                          " names no controls_file: it controls nothing");
        r.finish();
        return;
    }
    const std::string file = resolveNamedControlsFile(r);
    ControlsByActuator columns;
    try {
        columns = readControlSetControls(file);
    } catch (const ControlsFileError& e) {
        r.fail(r.element()->FirstChildElement("controls_file"), e.what());
    }
    logMessage(LogLevel::Info, describe(r.element()) + ": controls from " + file +
                                   (file.find(".sto") == std::string::npos
                                        ? " (ControlSet: its ControlLinear nodes)"
                                        : " (linear, extrapolated beyond its times)"));
    r.finish();
    for (auto& [actuator, function] : columns) {
        addControl(r, controls, actuator,
                   std::make_shared<DescribedExcitation>(
                       function, function->describe() + ", column '" + actuator + "' of " + file +
                                     " (ControlSetController: linear, extrapolated)"),
                   file);
    }
}

/// Reflexes found in the ControllerSet, by muscle name.
using ReflexesByMuscle =
    std::map<std::string, std::vector<std::pair<ReflexSpec, const XMLElement*>>>;

/// OpenSim's example ToyReflexController (physics/reflexes/ReflexLaw.h ToyReflexLaw): a gain
/// (default 1) on every muscle it names.
void readToyReflexController(ElementReader r, ReflexesByMuscle& reflexes) {
    if (!r.flag("enabled", true) || r.flag("isDisabled", false)) {
        return; // a disabled controller adds nothing, whatever it holds
    }
    const std::vector<std::string> actuators = actuatorsNamedBy(r);
    const XMLElement* gain_element = r.element()->FirstChildElement("gain");
    ToyReflexLaw::Parameters parameters;
    parameters.gain = r.number("gain", parameters.gain);
    std::shared_ptr<const ReflexLaw> law;
    try {
        law = std::make_shared<ToyReflexLaw>(parameters);
    } catch (const InvalidParameterError& e) {
        r.fail(gain_element ? gain_element : r.element(), describe(r.element()) + ": " + e.what());
    }
    if (actuators.empty()) {
        r.fail(r.element(), describe(r.element()) + " names no actuator: it controls nothing");
    }
    for (const std::string& actuator : actuators) {
        reflexes[actuator].push_back({{r.name(), law}, r.element()});
    }
    r.finish();
}

/// musclesim's own reflex element (OpenSim 4.5.2 does not load it; docs/REFLEXES.md): any law
/// of physics/reflexes/ReflexLaw.h with the --reflex form's keys, a delay and a lag in seconds.
///     <MusclesimReflex name="spastic">
///         <actuator_list>biceps</actuator_list>
///         <law>tsrt</law>
///         <parameters>threshold_deg=85,stretch=decreasing,mu_s=0.25</parameters>
///         <delay>0.03</delay>
///         <lag>0</lag>
///     </MusclesimReflex>
void readMusclesimReflex(ElementReader r, const ModelSpec& model, ReflexesByMuscle& reflexes) {
    if (!r.flag("enabled", true)) {
        return;
    }
    const std::vector<std::string> actuators = actuatorsNamedBy(r);
    const XMLElement* law_element = r.element()->FirstChildElement("law");
    const auto law_name = r.text("law");
    if (!law_name) {
        r.fail(r.element(), describe(r.element()) +
                                " has no <law> (allowed: toy, tsrt, muscle, falisse, spindle)");
    }
    const XMLElement* parameters_element = r.element()->FirstChildElement("parameters");
    const std::string parameters = r.text("parameters").value_or("");
    std::shared_ptr<const ReflexLaw> law;
    try {
        law = makeReflexLaw(*law_name, parameters, model, describe(r.element()));
    } catch (const std::invalid_argument& e) {
        r.fail(parameters_element ? parameters_element : law_element, e.what());
    }
    const XMLElement* delay_element = r.element()->FirstChildElement("delay");
    const double delay_s = r.number("delay", 0.0);
    if (!(delay_s >= 0.0) || !std::isfinite(delay_s)) {
        r.fail(delay_element, describe(r.element()) + ": delay = " + formatNumber(delay_s) +
                                  "; allowed: a delay >= 0 s");
    }
    const XMLElement* lag_element = r.element()->FirstChildElement("lag");
    const double lag_s = r.number("lag", 0.0);
    if (!(lag_s >= 0.0) || !std::isfinite(lag_s)) {
        r.fail(lag_element, describe(r.element()) + ": lag = " + formatNumber(lag_s) +
                                "; allowed: a time constant >= 0 s");
    }
    if (actuators.empty()) {
        r.fail(r.element(), describe(r.element()) + " names no actuator: it controls nothing");
    }
    for (const std::string& actuator : actuators) {
        reflexes[actuator].push_back({{r.name(), law, delay_s, lag_s}, r.element()});
    }
    r.finish();
}

} // namespace

void readControllerSet(const std::vector<ControllerSetSource>& sets,
                       const std::map<std::string, const XMLElement*>& muscles, ModelSpec& model) {
    Controls controls;
    ReflexesByMuscle reflexes;
    for (const auto& [set, context_pointer] : sets) {
        if (!set) {
            continue;
        }
        const OsimContext& context = *context_pointer;
        ElementReader set_reader(set, context);
        for (const XMLElement* e : listObjects(set_reader)) {
            const std::string type = e->Name();
            if (type == "PrescribedController") {
                readPrescribedController(ElementReader(e, context), controls);
            } else if (type == "ControlSetController") {
                readControlSetController(ElementReader(e, context), controls);
            } else if (type == "ToyReflexController") {
                readToyReflexController(ElementReader(e, context), reflexes);
            } else if (type == "MusclesimReflex") {
                readMusclesimReflex(ElementReader(e, context), model, reflexes);
            } else {
                set_reader.fail(e, "unsupported controller " + describe(e) +
                                       " (musclesim reads PrescribedController, "
                                       "ControlSetController, ToyReflexController and its own "
                                       "MusclesimReflex)");
            }
        }
        set_reader.finish();
        for (const auto& [name, muscle_reflexes] : reflexes) { // those of this set, and earlier
            if (!muscles.count(name)) {
                context.fail(muscle_reflexes.front().second,
                             describe(muscle_reflexes.front().second) + " names actuator '" + name +
                                 "', which is not a muscle of the model");
            }
        }
    }
    for (const auto& [name, excitation] : controls.excitations) {
        if (!muscles.count(name)) {
            const auto file = controls.file.find(name);
            controls.context.at(name)->fail(controls.source.at(name),
                                            "the controller names actuator '" + name + "'" +
                                                (file == controls.file.end() ? std::string()
                                                 : file->second.find(".sto") != std::string::npos
                                                     ? " (a column of " + file->second + ")"
                                                     : " (a control of " + file->second + ")") +
                                                ", which is not a muscle of the model");
        }
    }
    for (MuscleSpec& muscle : model.muscles) {
        const auto found = reflexes.find(muscle.name);
        if (found != reflexes.end()) {
            for (const auto& [reflex, element] : found->second) {
                muscle.reflexes.push_back(reflex);
            }
        }
        const auto it = controls.excitations.find(muscle.name);
        muscle.excitation = it != controls.excitations.end()
                                ? it->second
                                : std::make_shared<ConstantExcitation>(0.0);
    }
}

} // namespace musclesim::io::detail
