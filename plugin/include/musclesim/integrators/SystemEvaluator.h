#pragma once

#include "musclesim/integrators/ExplicitDerivative.h"

#include <Simbody.h>

namespace musclesim::detail {

/// The derivative ẏ = f(t, y) of a Simbody system through one working State. Not part of the
/// public API; the integrators' headers need it by value.
class SystemEvaluator {
public:
    /// `system` must outlive the evaluator and have been realized through Topology.
    explicit SystemEvaluator(const SimTK::System& system) : m_system(system) {}

    /// See BogackiShampineIntegrator::setPrescribedMotionIsSteady.
    void setPrescribedMotionIsSteady(bool steady) { m_prescribed_motion_is_steady = steady; }

    /// Non-null: evaluate() calls it for ẏ and only sets the working state's time and y, for
    /// whoever reads it to realize (ExplicitDerivative.h). Only for a system whose prescribed
    /// motion is steady and whose State has no history. Not owned.
    void setExplicitDerivative(ExplicitDerivative* derivative) { m_derivative = derivative; }

    /// Copies `state` as the working state (with an explicit derivative, into a working state of
    /// the same system only its time and y), applies prescribed motion and realizes it to
    /// Acceleration; the realization count restarts at 1.
    void reset(const SimTK::State& state);

    /// Sets the working state to (t, y), applies prescribed motion unless steady, realizes it to
    /// Acceleration and copies the derivative into `ydot`; false if the evaluation threw
    /// (Simbody's semantics: the caller rejects the step). No allocation. With an explicit
    /// derivative, that computes `ydot`, and the working state is set to (t, y), unrealized,
    /// only when getState() is next called (setting a State's y costs Simbody ~1,500
    /// instructions of invalidation, a quarter of a plain-code evaluation).
    bool evaluate(double t_s, const SimTK::Vector& y, SimTK::Vector& ydot);

    /// As evaluate(), but realizes the working state only through `stage` and copies no
    /// derivative: a report state whose reader needs nothing of a later stage (the muscles'
    /// outputs are complete at Dynamics). Counted as one realization.
    bool realizeThrough(double t_s, const SimTK::Vector& y, SimTK::Stage stage);

    /// Sets the working state to (t, y) for a report whose reader evaluates it by plain code
    /// (ExplicitDerivative.h): not realized, but counted as the evaluation it costs.
    void setReportPoint(double t_s, const SimTK::Vector& y) {
        restore(t_s, y);
        ++m_realizations;
    }

    /// Sets the working state to (t, y) without realizing it: the last accepted state left
    /// behind for a failure report.
    void restore(double t_s, const SimTK::Vector& y);

    /// The working state is an accepted step's end, realized to Acceleration: its auto-update
    /// discrete variables (the history of a Measure::Delay) take their update values, as
    /// Simbody's integrators do after each successful step. Trial and rejected evaluations
    /// never reach the history.
    void commitAcceptedStep() {
        if (!m_derivative) { // (with one the State has no history)
            m_state.autoUpdateDiscreteVariables();
        }
    }

    /// Takes `state` whole as the working state (its discrete variables included): a copy, so
    /// only for states whose history matters.
    void adoptState(const SimTK::State& state) {
        m_state = state;
        m_state_is_behind = false;
    }

    const SimTK::System& getSystem() const { return m_system; }
    const SimTK::State& getState() const {
        if (m_state_is_behind) {
            catchUp();
        }
        return m_state;
    }
    int getNumRealizations() const { return m_realizations; }

private:
    const SimTK::System& m_system;
    bool m_prescribed_motion_is_steady = false;
    ExplicitDerivative* m_derivative = nullptr;
    void catchUp() const;
    // The working state; with an explicit derivative it may lag the last evaluation, whose
    // (t, y) wait in m_next_* until getState() asks (hence mutable).
    mutable SimTK::State m_state;
    mutable bool m_state_is_behind = false;
    double m_next_t_s = 0.0;
    SimTK::Vector m_next_y;
    int m_realizations = 0;
};

} // namespace musclesim::detail
