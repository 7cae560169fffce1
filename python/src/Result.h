#pragma once
// The Python module's Result (a run's outputs, whose columns NumPy views without copying) and
// its errors: InputError for bad input, SimulationError for a run that stopped early.

#include "musclesim/simulation/Simulation.h"

#include <pybind11/pybind11.h>

#include <memory>

namespace musclesim::python {

namespace py = pybind11;

/// A run's outputs, shared with the arrays that view them.
struct Result {
    SimulationResult run;
};

/// Registers InputError and SimulationError and how the library's exceptions become them.
void bindErrors(py::module_& m);
void bindResult(py::module_& m);

/// Raises SimulationError with the run's failure message, its `result` the rows so far.
[[noreturn]] void raiseSimulationError(const std::shared_ptr<Result>& result);

} // namespace musclesim::python
