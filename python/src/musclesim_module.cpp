// The musclesim Python module: a model file read as `musclesim run` reads it (same --set names,
// same excitation and reflex forms, same messages), simulated with the GIL released, its result as
// NumPy arrays that view the C++ table without copying.

#include "musclesim/io/ControlsFile.h"
#include "musclesim/io/ExcitationText.h"
#include "musclesim/io/ModelListing.h"
#include "musclesim/io/OsimReader.h"
#include "musclesim/io/ReflexText.h"
#include "musclesim/io/ResultTable.h"
#include "musclesim/simulation/Simulation.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace py = pybind11;

namespace musclesim::python {

namespace {

/// A model file and the settings applied to it, re-read on every change so a bad setting fails
/// where it is made, with the reader's message.
class Model {
public:
    explicit Model(std::string path) : m_path(std::move(path)) {
        m_spec = io::readOsimFile(m_path);
    }

    void set(const std::string& name, const py::object& value) {
        std::string text = py::str(value);
        if (py::isinstance<py::bool_>(value)) {
            text = value.cast<bool>() ? "true" : "false";
        } else if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
            text.clear();
            for (const py::handle item : value) {
                text += (text.empty() ? "" : " ") + std::string(py::str(item));
            }
        }
        std::vector<io::PropertySetting> settings = m_settings;
        settings.push_back(io::parsePropertySetting(name + "=" + text));
        m_spec = io::readOsimFile(m_path, settings); // throws, naming the setting, if it is bad
        m_settings = std::move(settings);
    }

    /// The value `musclesim model` lists for `name` (a float where it is a number).
    py::object get(const std::string& name) const {
        std::istringstream listing(io::listModelProperties(m_spec));
        const std::string prefix = name + " = ";
        for (std::string line; std::getline(listing, line);) {
            if (line.rfind(prefix, 0) == 0) {
                const std::string value = line.substr(prefix.size());
                try {
                    std::size_t used = 0;
                    const double number = std::stod(value, &used);
                    if (used == value.size()) {
                        return py::float_(number);
                    }
                } catch (const std::exception&) {
                }
                return py::str(value);
            }
        }
        throw std::invalid_argument("model '" + m_spec.name + "' has no property '" + name +
                                    "' (`musclesim model " + m_path + "` lists them all)");
    }

    std::string listing() const { return io::listModelProperties(m_spec); }
    const std::string& path() const { return m_path; }
    const ModelSpec& spec() const { return m_spec; }

private:
    std::string m_path;
    std::vector<io::PropertySetting> m_settings;
    ModelSpec m_spec;
};

/// A run's outputs, shared with the arrays that view them.
struct Result {
    SimulationResult run;
};

py::array columnView(const std::shared_ptr<Result>& result, std::size_t column) {
    const Trajectory& t = result->run.trajectory;
    const auto rows = static_cast<py::ssize_t>(t.getNumRows());
    const auto stride = static_cast<py::ssize_t>(t.getNumColumns() * sizeof(double));
    // The array keeps the result alive; it is read-only (the table is the run's record).
    py::array view(py::dtype::of<double>(), {rows}, {stride}, t.getValues().data() + column,
                   py::cast(result));
    py::detail::array_proxy(view.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return view;
}

py::object g_simulation_error;

std::shared_ptr<Result> simulateModel(const Model& model, double t_end,
                                      const py::object& excitation,
                                      const std::vector<std::string>& reflexes,
                                      const std::string& integrator, double accuracy,
                                      double output_interval, const std::string& clamp) {
    ModelSpec spec = model.spec();
    if (py::isinstance<py::str>(excitation)) {
        io::applyExcitationText(spec, excitation.cast<std::string>(), "excitation", model.path());
    } else if (!excitation.is_none()) {
        // (times, values): a piecewise-linear function, as OpenSim's PiecewiseLinearFunction.
        const auto pair = excitation.cast<std::pair<std::vector<double>, std::vector<double>>>();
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
    options.output_interval_s = output_interval;
    auto result = std::make_shared<Result>();
    {
        py::gil_scoped_release release; // another Python thread runs meanwhile
        const BuiltModel built(spec);
        result->run = simulate(built, options);
    }
    if (!result->run.completed) {
        py::object error = g_simulation_error(py::str(result->run.failure_message));
        error.attr("result") = py::cast(result);
        PyErr_SetObject(g_simulation_error.ptr(), error.ptr());
        throw py::error_already_set();
    }
    return result;
}

} // namespace

} // namespace musclesim::python

PYBIND11_MODULE(musclesim, m) {
    using namespace musclesim;
    using namespace musclesim::python;
    m.doc() = "musclesim: Millard 2012 equilibrium muscles with first-order activation dynamics on "
              "Simbody, matching OpenSim 4.5.2 (the musclesim app's physics, from Python).";

    static py::exception<std::invalid_argument> input_error(m, "InputError", PyExc_ValueError);
    input_error.doc() = "Bad input: a model file, property, value, excitation or option musclesim "
                        "refuses; the message is the app's.";
    g_simulation_error =
        py::exception<std::runtime_error>(m, "SimulationError", PyExc_RuntimeError);
    g_simulation_error.attr("__doc__") =
        "A run that stopped early (the integrator could not go on); its message says when and "
        "why, and its `result` attribute holds the rows computed so far.";
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) {
                std::rethrow_exception(p);
            }
        } catch (const io::OsimError& e) { // a model file musclesim does not read
            PyErr_SetString(input_error.ptr(), e.what());
        } catch (const io::ControlsFileError& e) { // a controls file it cannot use
            PyErr_SetString(input_error.ptr(), e.what());
        } catch (const std::invalid_argument& e) { // the parsers' and the checks'
            PyErr_SetString(input_error.ptr(), e.what());
        } catch (const MuscleCannotEquilibrateError& e) { // no run at all
            PyErr_SetString(g_simulation_error.ptr(), e.what());
        }
    });

    py::class_<Result, std::shared_ptr<Result>>(m, "Result", "A run's outputs, every sample.")
        .def_property_readonly(
            "columns", [](const Result& r) { return r.run.trajectory.getColumnNames(); },
            "The short column names (the .csv header).")
        .def_property_readonly(
            "opensim_labels", [](const Result& r) { return r.run.trajectory.getOpenSimLabels(); },
            "OpenSim's labels of the same columns (the .sto header).")
        .def_property_readonly(
            "time", [](const std::shared_ptr<Result>& r) { return columnView(r, 0); },
            "The sample times [s], a read-only NumPy view (no copy).")
        .def(
            "__getitem__",
            [](const std::shared_ptr<Result>& r, const std::string& name) {
                return columnView(r, r->run.trajectory.findColumn(name));
            },
            py::arg("column"), "A column by short name, a read-only NumPy view (no copy).")
        .def("__len__", [](const Result& r) { return r.run.trajectory.getNumRows(); })
        .def_property_readonly("completed", [](const Result& r) { return r.run.completed; })
        .def_property_readonly("failure_message",
                               [](const Result& r) { return r.run.failure_message; })
        .def(
            "write",
            [](const Result& r, const std::string& path) {
                io::requireWritableTablePath(path, "write");
                io::writeResultTable(r.run, path, "musclesim");
            },
            py::arg("path"), "Writes the table as the app does: .sto (OpenSim's) or .csv.")
        .def(
            "to_pandas",
            [](const std::shared_ptr<Result>& r) {
                py::module_ pandas = py::module_::import("pandas");
                py::dict columns;
                for (std::size_t c = 0; c < r->run.trajectory.getNumColumns(); ++c) {
                    columns[py::str(r->run.trajectory.getColumnNames()[c])] = columnView(r, c);
                }
                return pandas.attr("DataFrame")(columns);
            },
            "A pandas DataFrame of every column (needs pandas).");

    py::class_<Model>(m, "Model", "An OpenSim model file (.osim) as musclesim reads it.")
        .def(py::init<std::string>(), py::arg("path"),
             "Reads the model file; raises InputError naming the file, line and element for "
             "anything musclesim does not read.")
        .def("set", &Model::set, py::arg("name"), py::arg("value"),
             "Sets a property as `musclesim run --set NAME=VALUE` does (e.g. "
             "'biceps.max_isometric_force', 150); raises InputError with the app's message for "
             "an unknown name or a bad value, and keeps the model as it was.")
        .def("get", &Model::get, py::arg("name"),
             "The property's value as `musclesim model` lists it (a float where it is a number).")
        .def_property_readonly("properties", &Model::listing,
                               "Every property musclesim reads, one 'NAME = VALUE' a line.")
        .def_property_readonly("path", &Model::path)
        .def("simulate", &simulateModel, py::arg("t_end") = 10.0,
             py::arg("excitation") = py::none(), py::arg("reflexes") = std::vector<std::string>{},
             py::arg("integrator") = "bs23-rosw", py::arg("accuracy") = 1e-7,
             py::arg("output_interval") = 0.01, py::arg("clamp_excitation") = "none",
             "Simulates as `musclesim run` does, muscles equilibrated at t = 0.\n\n"
             "t_end: simulated time [s]. excitation: every muscle's control, a form of run's "
             "--excitation ('step:T0,T1,U0,U1', 'constant:U', 'linear:T,U;...', 'spline:...', "
             "'sine:...', 'file:CONTROLS.sto', each with an optional 'MUSCLE=' prefix) or "
             "(times, values) for a piecewise-linear control; None keeps the model's. reflexes: "
             "run's --reflex forms. integrator: bs23-rosw (default), bs23, rk-merson (OpenSim's), "
             "rk-feldberg, rk3, cpodes. accuracy: relative, in (0, 1). output_interval: [s]. "
             "clamp_excitation: none, unit or controls.\n\n"
             "The GIL is released while it runs. Raises InputError for bad input and "
             "SimulationError (its `result` the rows so far) for a run that stops early.");
}
