#pragma once
/** @file
ExplicitDerivative: ẏ = f(t, y) of a Simbody System computed without realizing a State.

musclesim's own integrators (BogackiShampineIntegrator, BogackiShampineRosenbrockIntegrator) spend
nearly all their time in trial evaluations whose State nobody reads: only ẏ goes on. A model that
can compute ẏ by itself (model/PinTreeDynamics.h) hands them one of these; every evaluation then
calls it instead of System::realize(), and the working State is only set to (t, y), to be realized
by whoever reads it (a reported sample, a failure report).

y and ẏ are laid out as the System's State has them ([q, u, z]).
*/

namespace musclesim {

class ExplicitDerivative {
public:
    virtual ~ExplicitDerivative() = default;

    /// Writes ẏ at (t, y) into `ydot`; false if the model cannot be evaluated there (Simbody's
    /// semantics for a throwing realization: the integrator rejects the step). Not const: an
    /// implementation keeps its working storage (no allocation per call), so one integrator,
    /// on one thread, calls it.
    virtual bool evaluate(double t_s, const double* y, double* ydot) = 0;
};

} // namespace musclesim
