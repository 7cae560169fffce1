#include "musclesim/io/ExcitationText.h"

#include "musclesim/base/NumberText.h"
#include "musclesim/base/ParameterError.h"
#include "musclesim/io/ControlsFile.h"
#include "musclesim/physics/functions/ClosedFormFunctions.h"
#include "musclesim/physics/functions/PiecewiseFunctions.h"
#include "musclesim/physics/functions/SimmSpline.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace musclesim::io {

namespace {

std::vector<std::string> split(const std::string& text, char separator) {
    std::vector<std::string> parts;
    std::stringstream stream(text);
    for (std::string part; std::getline(stream, part, separator);) {
        parts.push_back(part);
    }
    return parts;
}

struct ExcitationForm {
    std::string muscle; ///< "" for every muscle
    std::string kind;   ///< "step", "linear", ..., "file"
    std::string body;   ///< what follows the kind's colon
};

ExcitationForm splitForm(const std::string& text) {
    ExcitationForm form;
    const auto colon = text.find(':');
    const auto equals = text.find('=');
    std::string rest = text;
    if (equals != std::string::npos && (colon == std::string::npos || equals < colon)) {
        form.muscle = text.substr(0, equals);
        rest = text.substr(equals + 1);
    }
    const auto kind_end = rest.find(':');
    form.kind = rest.substr(0, kind_end);
    form.body = kind_end == std::string::npos ? "" : rest.substr(kind_end + 1);
    return form;
}

std::vector<double> parseNumbers(const std::string& text, const std::string& context) {
    std::vector<double> values;
    for (const std::string& field : split(text, ',')) {
        const std::optional<double> value = parseNumber(field);
        if (!value) {
            throw std::invalid_argument(context + ": " + describeNotANumber(field) + "; " +
                                        allowedExcitationForms());
        }
        values.push_back(*value);
    }
    return values;
}

/// "T,U;T,U;..." into times and values.
void parsePoints(const std::string& body, const std::string& context, std::vector<double>& t,
                 std::vector<double>& u) {
    for (const std::string& point : split(body, ';')) {
        const std::vector<double> pair = parseNumbers(point, context);
        if (pair.size() != 2) {
            throw std::invalid_argument(context + ": point '" + point +
                                        "' is not T,U (a time in s and a value)");
        }
        t.push_back(pair[0]);
        u.push_back(pair[1]);
    }
}

struct ControlsFileForm {
    std::string path;
    int method = 1; // PrescribedController's default
};

ControlsFileForm parseFileForm(const std::string& body, const std::string& context,
                               const std::string& model_path) {
    ControlsFileForm form;
    std::string name = body;
    const auto colon = body.rfind(':');
    if (colon != std::string::npos) {
        const auto method = parseNumber(body.substr(colon + 1));
        if (!method || *method != static_cast<int>(*method)) {
            throw std::invalid_argument(context + ": METHOD '" + body.substr(colon + 1) +
                                        "' is not an integer (0, 1, 3 or 5)");
        }
        form.method = static_cast<int>(*method);
        name = body.substr(0, colon);
    }
    if (name.empty()) {
        throw std::invalid_argument(context + ": no file named; " + allowedExcitationForms());
    }
    form.path = resolveControlsFile(name, model_path);
    return form;
}

} // namespace

namespace {

/// "T,U;T,U;..." as the times and values of a function through the points.
template <class Function>
std::shared_ptr<const ExcitationSource> makeThroughPoints(const std::string& body,
                                                          const std::string& context) {
    std::vector<double> t, u;
    parsePoints(body, context, t, u);
    return std::make_shared<Function>(t, u);
}

/// `count` comma-separated numbers, or the allowed forms in the message.
std::vector<double> parseNumberList(const std::string& body, std::size_t count,
                                    const std::string& context) {
    const std::vector<double> values =
        body.empty() ? std::vector<double>{} : parseNumbers(body, context);
    if (values.size() != count) {
        throw std::invalid_argument(context + ": " + allowedExcitationForms());
    }
    return values;
}

std::shared_ptr<const ExcitationSource> makeStep(const std::string& body,
                                                 const std::string& context) {
    const std::vector<double> v = parseNumberList(body, 4, context);
    return std::make_shared<StepExcitation>(StepExcitation::Parameters{v[0], v[1], v[2], v[3]});
}

std::shared_ptr<const ExcitationSource> makeConstant(const std::string& body,
                                                     const std::string& context) {
    return std::make_shared<ConstantExcitation>(parseNumberList(body, 1, context)[0]);
}

std::shared_ptr<const ExcitationSource> makeSine(const std::string& body,
                                                 const std::string& context) {
    const std::vector<double> v = parseNumberList(body, 4, context);
    return std::make_shared<SineFunction>(SineFunction::Parameters{v[0], v[1], v[2], v[3]});
}

/// One form: its kind (before the colon), what follows the colon, what it is in OpenSim, and how
/// it is made (null for `file:`, which applyExcitationText reads).
struct FormRow {
    const char* kind;
    const char* arguments;
    const char* opensim;
    std::shared_ptr<const ExcitationSource> (*make)(const std::string& body,
                                                    const std::string& context);
};

const std::vector<FormRow>& formRows() {
    static const std::vector<FormRow> kRows = {
        {"step", "T0,T1,U0,U1", "StepFunction: U0 until T0, U1 from T1 [s]", &makeStep},
        {"constant", "U", "Constant", &makeConstant},
        {"linear", "T,U;T,U;...", "PiecewiseLinearFunction through the points, linear beyond",
         &makeThroughPoints<PiecewiseLinearFunction>},
        {"piecewise-constant", "T,U;...",
         "PiecewiseConstantFunction: each value held until the next time",
         &makeThroughPoints<PiecewiseConstantFunction>},
        {"spline", "T,U;...", "SimmSpline through the points", &makeThroughPoints<SimmSpline>},
        {"sine", "AMPLITUDE,OMEGA,PHASE,OFFSET",
         "Sine: AMPLITUDE sin(OMEGA t + PHASE) + OFFSET, OMEGA in rad/s", &makeSine},
        {"file", "CONTROLS.sto[:METHOD]",
         "a column per muscle, read as OpenSim's PrescribedController reads it: METHOD 0 "
         "piecewise constant, 1 linear (default), 3 cubic, 5 quintic",
         nullptr},
    };
    return kRows;
}

std::shared_ptr<const ExcitationSource> parseFunctionForm(const std::string& text,
                                                          const std::string& where) {
    const ExcitationForm form = splitForm(text);
    const std::string context = where + " " + text;
    for (const FormRow& row : formRows()) {
        if (form.kind == row.kind && row.make) {
            return row.make(form.body, context);
        }
    }
    throw std::invalid_argument(context + ": " + allowedExcitationForms());
}

} // namespace

std::shared_ptr<const ExcitationSource> parseExcitationText(const std::string& text,
                                                            const std::string& where) {
    try {
        return parseFunctionForm(text, where);
    } catch (const InvalidParameterError& e) {
        // The function names its property; say which option or row gave it.
        throw InvalidParameterError(where + " " + text + ": " + e.what());
    }
}

void applyExcitationText(ModelSpec& spec, const std::string& text, const std::string& where,
                         const std::string& model_path) {
    const ExcitationForm form = splitForm(text);
    const std::string context = where + " " + text;
    std::vector<MuscleSpec*> targets;
    for (MuscleSpec& muscle : spec.muscles) {
        if (form.muscle.empty() || muscle.name == form.muscle) {
            targets.push_back(&muscle);
        }
    }
    if (targets.empty()) {
        std::string names;
        for (const MuscleSpec& muscle : spec.muscles) {
            names += (names.empty() ? "" : ", ") + muscle.name;
        }
        throw std::invalid_argument(context + ": the model has no muscle '" + form.muscle +
                                    "' (its muscles: " + names + ")");
    }
    if (form.kind != "file") {
        const auto excitation = parseExcitationText(
            form.muscle.empty() ? text : text.substr(form.muscle.size() + 1), where);
        for (MuscleSpec* muscle : targets) {
            muscle->excitation = excitation;
        }
        return;
    }
    const ControlsFileForm file = parseFileForm(form.body, context, model_path);
    const ControlsByActuator columns = readPrescribedControls(file.path, file.method);
    for (const auto& entry : columns) {
        const std::string& column = entry.first; // not a structured binding: the lambda uses it
        const bool known = std::any_of(spec.muscles.begin(), spec.muscles.end(),
                                       [&](const MuscleSpec& m) { return m.name == column; });
        if (!known && form.muscle.empty()) {
            throw std::invalid_argument(context + ": " + file.path + " has a column '" + column +
                                        "', which is not a muscle of the model");
        }
    }
    for (MuscleSpec* muscle : targets) {
        const auto it = columns.find(muscle->name);
        if (it == columns.end()) {
            throw std::invalid_argument(context + ": " + file.path + " has no column for muscle '" +
                                        muscle->name + "'");
        }
        muscle->excitation = std::make_shared<DescribedExcitation>(
            it->second, it->second->describe() + ", column '" + muscle->name + "' of " + file.path +
                            " (interpolation_method " + std::to_string(file.method) + ")");
    }
}

std::string allowedExcitationForms() {
    std::string text = "allowed: ";
    for (const FormRow& row : formRows()) {
        text += std::string(row.kind) + ":" + row.arguments + ", ";
    }
    return text + "each optionally prefixed MUSCLE=";
}

std::string describeExcitationForms() {
    std::string text;
    for (const FormRow& row : formRows()) {
        text += std::string(text.empty() ? "" : ", ") + row.kind + ":" + row.arguments + " (" +
                row.opensim + ")";
    }
    return text;
}

void checkExcitationText(const std::string& text, const std::string& where) {
    const ExcitationForm form = splitForm(text);
    if (form.kind == "file") {
        if (form.body.empty() || form.body.front() == ':') {
            throw std::invalid_argument(where + " " + text + ": no file named; " +
                                        allowedExcitationForms());
        }
        return;
    }
    parseExcitationText(form.muscle.empty() ? text : text.substr(form.muscle.size() + 1), where);
}

} // namespace musclesim::io
