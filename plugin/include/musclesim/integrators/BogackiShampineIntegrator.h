#pragma once

#include "musclesim/integrators/SystemEvaluator.h"

#include <Simbody.h>

#include <limits>

namespace musclesim {

/// musclesim's own error-controlled integrator for Simbody systems: the Bogacki–Shampine 3(2)
/// Runge–Kutta pair (the method of MATLAB's ode23), first-same-as-last, with Simbody's step-size
/// controller and an infinity error norm.
///
/// Why it exists: the study's damped Millard muscle makes the arm mildly stiff (a fiber relaxation
/// rate of a few hundred 1/s), so every explicit method takes steps limited by stability, not
/// accuracy, and cost is set by how many derivative evaluations a step needs and what each step
/// costs besides them. This integrator evaluates three derivatives per step, keeps every vector it
/// needs preallocated (no allocation per step), and has no interpolation, event or projection
/// machinery: see benchmarks/RESULTS.md for what that buys against Simbody's integrators at equal
/// error.
///
/// What it supports: systems without constraint equations and without quaternions (no projection
/// is needed: nQErr = nUErr = nUDotErr = 0) and without event triggers; prescribed motion (a
/// `Motion`) is applied at every stage unless it is declared steady. The constructor refuses
/// anything else, naming the reason.
///
/// Semantics kept from Simbody (docs/PHYSICS.md §10): an exception while evaluating a trial stage
/// rejects the step as if its error were infinite (step ×0.1); a step that can no longer advance
/// time throws std::runtime_error.
class BogackiShampineIntegrator {
public:
    /// `system` must outlive the integrator and have been realized through Topology.
    explicit BogackiShampineIntegrator(const SimTK::System& system);

    /// Relative accuracy in (0, 1): no component of the local error estimate, divided by
    /// max(1, |y_i|), may exceed it. Default 1e-3 (Simbody's default). Simbody's integrators use
    /// a weighted RMS over the state instead, which prescribed (error-free) components dilute;
    /// compare the two at equal error, not at equal setting (benchmarks/RESULTS.md).
    void setAccuracy(double accuracy);
    double getAccuracy() const { return m_accuracy; }
    /// The first trial step [s]; default 0.01 s (Simbody's: the system's time scale / 10).
    void setInitialStepSize(double step_s);
    /// No step longer than this [s] (default: unlimited), e.g. shorter than a sensor delay.
    void setMaximumStepSize(double step_s);

    /// A promise that every prescribed motion in the system is steady — does not depend on time
    /// or on the state, as Motion::Steady (a locked coordinate) — so applying it once in
    /// initialize() is exact and every stage can skip System::prescribe(). Default false (apply
    /// it at every stage). It saves about a third of each evaluation with a Release Simbody.
    void setPrescribedMotionIsSteady(bool steady) {
        m_evaluator.setPrescribedMotionIsSteady(steady);
    }

    /// Non-null: every evaluation after initialize() computes ẏ with it instead of realizing
    /// the State (integrators/ExplicitDerivative.h), and getState() is then at the current time
    /// and y but not realized. Only with steady prescribed motion and no State history. Not
    /// owned; it must outlive the integrator's use of it.
    void setExplicitDerivative(ExplicitDerivative* derivative) {
        m_evaluator.setExplicitDerivative(derivative);
    }

    /// Starts from `state` (copied; prescribed motion applied) at its time; realizes it to
    /// Acceleration. Throws std::invalid_argument for a system this integrator cannot handle.
    void initialize(const SimTK::State& state);

    /// Takes one successful step, ending exactly at `t_stop_s` if that is reached first (a step
    /// within 1e-3 of its size of `t_stop_s` is stretched onto it). Returns the new time [s].
    /// Afterwards getState() is realized to Acceleration (without an explicit derivative).
    double step(double t_stop_s);

    /// The current state, realized through Acceleration (without an explicit derivative).
    const SimTK::State& getState() const { return m_evaluator.getState(); }
    double getTime() const { return getState().getTime(); }
    /// y and ẏ = f(t, y) of the current state (ẏ is the next step's first stage).
    const SimTK::Vector& getY() const { return m_y; }
    const SimTK::Vector& getYDot() const { return m_k1; }

    /// The size of the last accepted step [s] and of the next trial step [s].
    double getLastStepSize() const { return m_last_step_s; }
    double getNextStepSize() const { return m_next_step_s; }
    int getNumStepsTaken() const { return m_steps_taken; }
    int getNumStepsAttempted() const { return m_steps_attempted; }
    int getNumRealizations() const { return m_evaluator.getNumRealizations(); }

private:
    detail::SystemEvaluator m_evaluator;
    double m_accuracy = 1e-3;
    double m_next_step_s = 0.01;
    double m_max_step_s = std::numeric_limits<double>::infinity();
    double m_last_step_s = 0.0;
    // y_n, its derivative k1 (FSAL), the stages, the trial solution and the error estimate.
    SimTK::Vector m_y, m_k1, m_k2, m_k3, m_k4, m_stage, m_trial, m_error;
    int m_steps_taken = 0;
    int m_steps_attempted = 0;
};

} // namespace musclesim
