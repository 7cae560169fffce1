#include "OsimFunctions.h"

#include "musclesim/base/ParameterError.h"
#include "musclesim/physics/functions/ClosedFormFunctions.h"
#include "musclesim/physics/functions/PiecewiseFunctions.h"
#include "musclesim/physics/functions/SimmSpline.h"
#include "musclesim/simbody/GcvSpline.h"

#include <cmath>
#include <functional>
#include <map>
#include <string>

namespace musclesim::io::detail {

using tinyxml2::XMLElement;

namespace {

using FunctionReader = std::function<std::shared_ptr<const ExcitationSource>(ElementReader&)>;

std::shared_ptr<const ExcitationSource> readStep(ElementReader& r) {
    StepExcitation::Parameters p;
    p.transition_start_time_s = r.number("transition_start_time", p.transition_start_time_s);
    p.transition_end_time_s = r.number("transition_end_time", p.transition_end_time_s);
    p.start_value = r.number("start_value", p.start_value);
    p.end_value = r.number("end_value", p.end_value);
    return std::make_shared<StepExcitation>(p);
}

std::shared_ptr<const ExcitationSource> readSine(ElementReader& r) {
    SineFunction::Parameters p;
    p.amplitude = r.number("amplitude", p.amplitude);
    p.omega = r.number("omega", p.omega);
    p.phase = r.number("phase", p.phase);
    p.offset = r.number("offset", p.offset);
    return std::make_shared<SineFunction>(p);
}

std::shared_ptr<const ExcitationSource> readMultiplier(ElementReader& r) {
    const XMLElement* holder = r.child("function");
    const XMLElement* inner = holder ? holder->FirstChildElement() : nullptr;
    if (!inner) {
        r.fail(holder ? holder : r.element(),
               describe(r.element()) + " has no <function> to multiply; it needs one");
    }
    if (inner->NextSiblingElement()) {
        r.fail(inner->NextSiblingElement(),
               describe(r.element()) + " has more than one function in <function>");
    }
    return std::make_shared<MultiplierFunction>(readOsimFunction(ElementReader(inner, r.context())),
                                                r.number("scale", 1.0));
}

std::shared_ptr<const ExcitationSource> readGcvSpline(ElementReader& r) {
    const XMLElement* half_order_element = r.element()->FirstChildElement("half_order");
    const double half_order = r.number("half_order", 0.0);
    if (half_order != std::floor(half_order) || half_order < 1 || half_order > 4) {
        r.fail(half_order_element ? half_order_element : r.element(),
               describe(r.element()) + ": half_order = " + formatNumber(half_order) +
                   (half_order_element ? "" : " (OpenSim's default when absent)") +
                   " is out of range; allowed: 1 (linear), 2 (cubic), 3 (quintic), 4 (heptic)");
    }
    // OpenSim ignores weights (it always fits with unit weights): refuse others rather than
    // ignore them silently. The coefficients are OpenSim's output, recomputed by the fit.
    if (const XMLElement* weights = r.element()->FirstChildElement("weights")) {
        for (double w : r.numberList("weights")) {
            if (w != 1.0) {
                r.fail(weights, describe(r.element()) + " has weight " + formatNumber(w) +
                                    "; OpenSim fits GCV splines with unit weights whatever this "
                                    "says, so musclesim takes only 1s here");
            }
        }
    }
    r.ignore("coefficients");
    return std::make_shared<GcvSpline>(static_cast<int>(half_order), r.numberList("x"),
                                       r.numberList("y"), r.number("error_variance", 0.0));
}

const std::map<std::string, FunctionReader>& functionReaders() {
    static const std::map<std::string, FunctionReader> readers = {
        {"StepFunction", readStep},
        {"Constant",
         [](ElementReader& r) {
             return std::make_shared<ConstantExcitation>(r.number("value", 0.0));
         }},
        {"LinearFunction",
         [](ElementReader& r) {
             return std::make_shared<LinearFunction>(r.element()->FirstChildElement("coefficients")
                                                         ? r.numberList("coefficients")
                                                         : std::vector<double>{1.0, 0.0});
         }},
        {"PolynomialFunction",
         [](ElementReader& r) {
             return std::make_shared<PolynomialFunction>(
                 r.element()->FirstChildElement("coefficients") ? r.numberList("coefficients")
                                                                : std::vector<double>{1.0});
         }},
        {"Sine", readSine},
        {"MultiplierFunction", readMultiplier},
        {"PiecewiseConstantFunction",
         [](ElementReader& r) {
             return std::make_shared<PiecewiseConstantFunction>(r.numberList("x"),
                                                                r.numberList("y"));
         }},
        {"PiecewiseLinearFunction",
         [](ElementReader& r) {
             return std::make_shared<PiecewiseLinearFunction>(r.numberList("x"), r.numberList("y"));
         }},
        // OpenSim renames its older names for the same spline on load.
        {"SimmSpline",
         [](ElementReader& r) {
             return std::make_shared<SimmSpline>(r.numberList("x"), r.numberList("y"));
         }},
        {"NaturalCubicSpline",
         [](ElementReader& r) {
             return std::make_shared<SimmSpline>(r.numberList("x"), r.numberList("y"));
         }},
        {"natCubicSpline",
         [](ElementReader& r) {
             return std::make_shared<SimmSpline>(r.numberList("x"), r.numberList("y"));
         }},
        {"GCVSpline", readGcvSpline},
    };
    return readers;
}

std::string listFunctionTypes() {
    std::string text;
    for (const auto& [type, reader] : functionReaders()) {
        text += (text.empty() ? "" : ", ") + type;
    }
    return text;
}

} // namespace

std::shared_ptr<const ExcitationSource> readOsimFunction(ElementReader r) {
    const std::string type = r.element()->Name();
    const auto& readers = functionReaders();
    const auto it = readers.find(type);
    if (it == readers.end()) {
        r.fail(r.element(), "unsupported control function " + describe(r.element()) +
                                " (musclesim reads " + listFunctionTypes() + ")");
    }
    std::shared_ptr<const ExcitationSource> function;
    try {
        function = it->second(r);
    } catch (const InvalidParameterError& e) {
        r.fail(r.element(), e.what()); // the message names the property; add the line
    }
    r.finish();
    return function;
}

} // namespace musclesim::io::detail
