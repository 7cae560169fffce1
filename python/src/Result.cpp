#include "Result.h"

#include "musclesim/io/ControlsFile.h"
#include "musclesim/io/ForwardTool.h"
#include "musclesim/io/OsimReader.h"
#include "musclesim/io/ResultTable.h"
#include "musclesim/physics/MillardMuscle.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <stdexcept>

namespace musclesim::python {

namespace {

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

} // namespace

void raiseSimulationError(const std::shared_ptr<Result>& result) {
    py::object error = g_simulation_error(py::str(result->run.failure_message));
    error.attr("result") = py::cast(result);
    PyErr_SetObject(g_simulation_error.ptr(), error.ptr());
    throw py::error_already_set();
}

void bindErrors(py::module_& m) {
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
        } catch (const io::ForwardSetupError& e) { // a forward-tool setup it cannot run
            PyErr_SetString(input_error.ptr(), e.what());
        } catch (const std::invalid_argument& e) { // the parsers' and the checks'
            PyErr_SetString(input_error.ptr(), e.what());
        } catch (const MuscleCannotEquilibrateError& e) { // no run at all
            PyErr_SetString(g_simulation_error.ptr(), e.what());
        }
    });
}

void bindResult(py::module_& m) {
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
}

} // namespace musclesim::python
