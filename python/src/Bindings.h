#pragma once
// What each of the module's files adds to it (musclesim_module.cpp calls them in turn).

#include <pybind11/pybind11.h>

namespace musclesim::python {

namespace py = pybind11;

/// Model (read, set, get, properties, simulate) and integrator_tolerance.
void bindModel(py::module_& m);
/// musclesim.sweep.
void bindSweep(py::module_& m);
/// musclesim.stretch_test and musclesim.pendulum_test.
void bindClinicalTests(py::module_& m);
/// musclesim.forward.
void bindForward(py::module_& m);

} // namespace musclesim::python
