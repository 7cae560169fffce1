// musclesim.forward: an OpenSim forward-tool setup run as `musclesim forward` runs it.

#include "Bindings.h"
#include "Result.h"

#include "musclesim/io/ForwardTool.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace musclesim::python {

namespace {

/// A Storage table as {label: array} (its columns copied once).
py::dict columnsOf(const io::StorageTable& table) {
    py::dict columns;
    for (std::size_t c = 0; c < table.labels.size(); ++c) {
        py::array_t<double> column(static_cast<py::ssize_t>(table.rows.size()));
        auto values = column.mutable_unchecked<1>();
        for (std::size_t r = 0; r < table.rows.size(); ++r) {
            values(static_cast<py::ssize_t>(r)) = table.rows[r][c];
        }
        columns[py::str(table.labels[c])] = column;
    }
    return columns;
}

py::dict runPythonForward(const std::string& setup_path,
                          const std::optional<std::string>& results_dir, bool write,
                          const std::string& integrator, bool allow_missing_states) {
    io::ForwardSetup setup = io::readForwardSetup(setup_path);
    if (results_dir) {
        setup.results_directory = *results_dir;
    }
    io::ForwardToolOptions options;
    options.integrator = parseIntegratorKind(integrator);
    options.allow_missing_states = allow_missing_states;
    auto run = std::make_shared<io::ForwardToolRun>();
    std::vector<std::string> written;
    {
        py::gil_scoped_release release;
        *run = io::runForwardTool(setup, options);
        if (write) {
            written = io::writeForwardToolResults(setup, *run);
        }
    }
    py::dict out;
    out["states"] = columnsOf(run->states);
    out["controls"] = columnsOf(run->controls);
    out["initial_time"] = run->initial_time_s;
    out["missing_states"] = run->missing_states;
    out["completed"] = run->simulation.completed;
    out["failure_message"] = run->simulation.failure_message;
    out["steps"] = run->simulation.statistics.steps_taken;
    out["written"] = written;
    return out;
}

} // namespace

void bindForward(py::module_& m) {
    m.def("forward", &runPythonForward, py::arg("setup"), py::arg("results_dir") = py::none(),
          py::arg("write") = true, py::arg("integrator") = "rk-merson",
          py::arg("allow_missing_states") = false,
          "Runs an OpenSim forward-tool setup file as `musclesim forward` does: a dict with "
          "'states' and 'controls' ({OpenSim label: array}, a row per integrator step), "
          "'initial_time', 'missing_states', 'completed', 'failure_message', 'steps' and the "
          "files 'written' (none with write=False). Bad input raises InputError.");
}

} // namespace musclesim::python
