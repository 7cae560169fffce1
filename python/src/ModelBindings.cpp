// Model and its simulate(), and integrator_tolerance: one run of a model file from Python.

#include "Bindings.h"
#include "Model.h"
#include "Result.h"

#include "musclesim/base/NumberText.h"
#include "musclesim/io/ExcitationText.h"
#include "musclesim/io/ReflexText.h"
#include "musclesim/simulation/AccuracyCalibration.h"

#include <pybind11/stl.h>

#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace musclesim::python {

namespace {

std::shared_ptr<Result> simulateModel(const Model& model, double t_end,
                                      const py::object& excitation,
                                      const std::vector<std::string>& reflexes,
                                      const std::string& integrator, double accuracy,
                                      double output_interval, const std::string& clamp,
                                      bool calibrate_accuracy) {
    ModelSpec spec = model.spec();
    if (py::isinstance<py::str>(excitation)) {
        io::applyExcitationText(spec, excitation.cast<std::string>(), "excitation", model.path());
    } else if (!excitation.is_none()) {
        // (times, values): a piecewise-linear function, as OpenSim's PiecewiseLinearFunction.
        std::pair<std::vector<double>, std::vector<double>> pair;
        try {
            pair = excitation.cast<std::pair<std::vector<double>, std::vector<double>>>();
        } catch (const py::cast_error&) {
            throw std::invalid_argument(
                "excitation: " + std::string(py::repr(excitation)) +
                " is neither a form (a str such as 'step:0.5,0.6,0.05,1') nor (times, values), "
                "two sequences of numbers");
        }
        std::string text = "linear:";
        char point[64];
        for (std::size_t k = 0; k < pair.first.size(); ++k) {
            std::snprintf(point, sizeof point, "%s%.17g,%.17g", k ? ";" : "", pair.first[k],
                          k < pair.second.size() ? pair.second[k] : 0.0);
            text += point;
        }
        if (pair.first.size() != pair.second.size()) {
            throw std::invalid_argument("excitation: " + std::to_string(pair.first.size()) +
                                        " times but " + std::to_string(pair.second.size()) +
                                        " values; give one value per time");
        }
        io::applyExcitationText(spec, text, "excitation", model.path());
    }
    for (const std::string& reflex : reflexes) {
        io::applyReflexText(spec, reflex, "reflex");
    }
    spec.setEveryExcitationClamp(parseExcitationClamp(clamp));
    spec.validate();
    SimulationOptions options;
    options.t_end_s = t_end;
    options.integrator = parseIntegratorKind(integrator);
    options.accuracy = accuracy;
    options.calibrate_accuracy = calibrate_accuracy;
    options.output_interval_s = output_interval;
    auto result = std::make_shared<Result>();
    {
        py::gil_scoped_release release; // another Python thread runs meanwhile
        const BuiltModel built(spec);
        result->run = simulate(built, options);
    }
    if (!result->run.completed) {
        raiseSimulationError(result);
    }
    return result;
}

/// Model.simulate's docstring; the auto integrator's switch point comes from the library.
const std::string& simulateDoc() {
    static const std::string kDoc = std::string(
        "Simulates as `musclesim run` does, muscles equilibrated at t = 0.\n\n"
        "t_end: simulated time [s]. excitation: every muscle's control, a form of run's "
        "--excitation (" +
        io::describeExcitationForms() +
        "; each with an optional 'MUSCLE=' prefix) or "
        "(times, values) for a piecewise-linear control; None keeps the model's. reflexes: "
        "run's --reflex forms. integrator: auto (default: bs23-rosw at accuracy " +
        formatNumber(kAutomaticTightestLowOrderAccuracy) +
        " and looser, rk-merson tighter), bs23-rosw, bs23, rk-merson (OpenSim's), "
        "rk-feldberg, rk3, cpodes. accuracy: relative, in (0, 1), what rk-merson reaches at "
        "that setting whichever integrator runs (see integrator_tolerance). output_interval: "
        "[s]. "
        "clamp_excitation: none, unit or controls. calibrate_accuracy=False gives the "
        "integrator the accuracy as its own tolerance (for calibrating).\n\n"
        "The GIL is released while it runs. Raises InputError for bad input and "
        "SimulationError (its `result` the rows so far) for a run that stops early.");
    return kDoc;
}

} // namespace

void bindModel(py::module_& m) {
    py::class_<Model>(m, "Model", "An OpenSim model file (.osim) as musclesim reads it.")
        .def(py::init<std::string>(), py::arg("path"),
             "Reads the model file; raises InputError naming the file, line and element for "
             "anything musclesim does not read.")
        .def("set", &Model::set, py::arg("name"), py::arg("value"),
             "Sets a property as `musclesim run --set NAME=VALUE` does (e.g. "
             "'biceps.max_isometric_force', 150); raises InputError with the app's message for "
             "an unknown name or a bad value, and keeps the model as it was.")
        .def("get", &Model::get, py::arg("name"),
             "The property's value as `musclesim model` lists it, typed: a float, a bool, a str, a "
             "list of floats (a vector such as model.gravity), or None (a curve property the "
             "curve derives from its others).")
        .def_property_readonly("properties", &Model::listing,
                               "Every property musclesim reads, one 'NAME = VALUE' a line.")
        .def_property_readonly("path", &Model::path)
        .def("simulate", &simulateModel, py::arg("t_end") = 10.0,
             py::arg("excitation") = py::none(), py::arg("reflexes") = std::vector<std::string>{},
             py::arg("integrator") = toString(kDefaultIntegrator),
             py::arg("accuracy") = kDefaultAccuracy, py::arg("output_interval") = 0.01,
             py::arg("clamp_excitation") = "none", py::arg("calibrate_accuracy") = true,
             simulateDoc().c_str());

    m.def(
        "integrator_tolerance",
        [](const std::string& integrator, double accuracy) {
            return calcIntegratorTolerance(parseIntegratorKind(integrator), accuracy);
        },
        py::arg("integrator"), py::arg("accuracy"),
        "The error tolerance the integrator is given for the accuracy setting: each "
        "integrator's is calibrated so that at every setting its errors are no larger than "
        "rk-merson's at the same setting (benchmarks/accuracy_study.md).");
}

} // namespace musclesim::python
