#pragma once
// Reading OpenSim's Function elements (a PrescribedController's ControlFunctions, a
// MultiplierFunction's inner function) into excitation sources. Internal to the io library.

#include "OsimElement.h"

#include "musclesim/physics/Excitation.h"

#include <memory>

namespace musclesim::io::detail {

/// The function `r`'s element describes (StepFunction, Constant, LinearFunction,
/// PolynomialFunction, Sine, MultiplierFunction, PiecewiseConstantFunction,
/// PiecewiseLinearFunction, SimmSpline and its old names, GCVSpline), validated; fails with the
/// element's line for an unknown type or a bad property.
std::shared_ptr<const ExcitationSource> readOsimFunction(ElementReader r);

} // namespace musclesim::io::detail
