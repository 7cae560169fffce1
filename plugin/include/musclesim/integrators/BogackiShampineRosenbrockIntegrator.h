#pragma once

#include "musclesim/integrators/BogackiShampineIntegrator.h"
#include "musclesim/integrators/StiffnessSwitchingPolicy.h"
#include "musclesim/integrators/SystemEvaluator.h"

#include <Simbody.h>

#include <limits>

#include <vector>

namespace musclesim {

namespace detail {
struct ClippedStep;
}

/// musclesim's stiffness-switching integrator: the Bogacki–Shampine 3(2) pair
/// (BogackiShampineIntegrator) while the system is not stiff, and the Rosenbrock-W method
/// ROS34PW2 (Rang & Angermann 2005: 4 stages, order 3, embedded order 2, L-stable, stiffly
/// accurate) while stiffness limits the explicit steps — LSODA's idea with one-step methods.
///
/// Why: the study arm's damped fiber relaxes at ~500 1/s, so once the arm settles (study
/// simulation 1 from 3 s on) the explicit pair is held to ~5 ms steps by stability alone, and
/// spends more than half its evaluations simulating an arm at rest. The W-method is stable there
/// at any step, so its steps are set by accuracy.
///
/// How it switches. Explicit → W: every 10 explicit steps one extra evaluation advances a
/// nonlinear power iteration (as RKC estimates its spectral radius) to an estimate ρ of the
/// largest eigenvalue; when h·ρ > 1.5 (the pair is stable to ~2.5) on 15 steps not cut short by a
/// sample time, with no run of 6 other steps between them (Hairer's count in DOPRI5), stability
/// limits the step and the W-method is tried. W → explicit: W pays only while its steps are long
/// enough to cover its cost, (4 + n/10) evaluations per step (n Jacobian columns every 10 steps)
/// against the explicit pair's 3 at its stable step min(h, 1.5/ρ_J) (ρ_J: the Jacobian's
/// spectral radius by power iteration); after 5 W steps in a row that do not pay it switches
/// back, and a try that ends that way doubles the wait before the next (up to 4×). So a moving
/// arm whose fiber is stiff stays explicit (W's steps are accuracy-limited too), a settled one
/// goes to W. Both methods control the same error norm to the same accuracy, so switching changes
/// cost, not accuracy.
///
/// The W-method's Jacobian is a forward difference of the whole state (n evaluations), refreshed
/// every 10 accepted steps and after a rejected one (setJacobianRefreshInterval).
///
/// Sampling: explicit steps end at every sample time (like BogackiShampineIntegrator); W steps
/// run freely and samples inside a step are the cubic Hermite interpolant of its ends (third
/// order, as the method), realized through the report stage (one realization each, counted):
/// Acceleration by default, Dynamics when the caller reads nothing later (setReportStage),
/// which saves the forward dynamics of every such sample.
///
/// Supports what BogackiShampineIntegrator supports (no constraints, no events), with the same
/// failure semantics: a throwing trial stage rejects the step (×0.1); a step that can no longer
/// advance throws std::runtime_error, leaving the last accepted state in getState().
class BogackiShampineRosenbrockIntegrator {
public:
    /// Which method to use: switching (default), or one of the two throughout (for comparison
    /// and for systems known to be stiff or not).
    enum class Mode { Switching, ExplicitOnly, RosenbrockOnly };

    /// `system` must outlive the integrator and have been realized through Topology.
    explicit BogackiShampineRosenbrockIntegrator(const SimTK::System& system);

    /// As BogackiShampineIntegrator::setAccuracy (the same error norm in both methods).
    void setAccuracy(double accuracy);
    /// The first trial step [s]; default 0.01 s.
    void setInitialStepSize(double step_s);
    /// No step of either method longer than this [s] (default: unlimited).
    void setMaximumStepSize(double step_s);
    /// The state carries a history (a Measure::Delay's): a report interpolated inside a W step
    /// is realized on a copy of the integrator's state, so it reads the history as the
    /// integrator has it (a State copy per such report; off by default).
    void setStateHasHistory(bool has_history) { m_state_has_history = has_history; }
    /// As BogackiShampineIntegrator::setPrescribedMotionIsSteady.
    void setPrescribedMotionIsSteady(bool steady);
    /// As BogackiShampineIntegrator::setExplicitDerivative, for both methods' evaluations; an
    /// interpolated report is then only set to its (t, y), not realized (its reader computes
    /// by plain code too).
    void setExplicitDerivative(ExplicitDerivative* derivative);
    void setMode(Mode mode) { m_mode = mode; }
    /// The Jacobian is recomputed after this many accepted W steps (and after a rejected one);
    /// default 10. 1 makes the W-method a Rosenbrock method proper (third order); a lagged
    /// Jacobian costs order (about second order measured on the arm) but far fewer evaluations,
    /// and the error control holds the accuracy either way.
    void setJacobianRefreshInterval(int steps);
    /// No step passes this time [s]; default: unbounded (W steps may pass the last sample,
    /// which is then interpolated).
    void setFinalTime(double t_final_s);
    /// The stage an interpolated report is realized through, Stage::Time to
    /// Stage::Acceleration (the default); states at step ends are realized through
    /// Acceleration whatever it is (not realized at all with an explicit derivative).
    void setReportStage(SimTK::Stage stage);

    /// Starts from `state` (copied; prescribed motion applied) at its time, in the explicit
    /// method (in the W-method for Mode::RosenbrockOnly). Throws std::invalid_argument for a
    /// system it cannot handle.
    void initialize(const SimTK::State& state);

    /// Advances to exactly `t_report_s` (> the current report time) and returns the state there:
    /// an integrator state realized through Acceleration if a step ended there (at (t, y), not
    /// realized, with an explicit derivative), else the interpolated state realized through the
    /// report stage (not realized, with an explicit derivative). Calls `after_step(state)` after
    /// every accepted step, if given.
    template <class AfterStep>
    const SimTK::State& advanceTo(double t_report_s, AfterStep&& after_step);
    const SimTK::State& advanceTo(double t_report_s) {
        return advanceTo(t_report_s, [](const SimTK::State&) {});
    }

    /// The last state returned by advanceTo (or the initial state), realized as advanceTo
    /// says; after a failure, the last accepted state (not realized).
    const SimTK::State& getState() const;

    int getNumStepsTaken() const { return m_explicit_steps_done + explicitSteps() + m_w_steps; }
    int getNumStepsAttempted() const;
    /// Every realization: explicit stages, W stages, Jacobian columns and interpolated samples.
    int getNumRealizations() const;
    int getNumRosenbrockSteps() const { return m_w_steps; }
    int getNumJacobians() const { return m_jacobians; }
    int getNumSwitches() const { return m_switches; }
    bool isInRosenbrockPhase() const { return m_in_w_phase; }

private:
    int explicitSteps() const { return m_explicit.getNumStepsTaken(); }
    /// One explicit step towards t_stop; returns true if it called for the W-method.
    bool explicitStep(double t_stop_s);
    /// One accepted W step (retrying rejected ones), not past m_final_time_s; may set
    /// m_switch_back_pending.
    void rosenbrockStep();
    /// One trial W step of size h from (m_t_s, m_y): stages into m_k, the solution into m_trial;
    /// returns the error norm (infinity if an evaluation threw).
    double attemptRosenbrockStep(double h);
    /// Makes the trial (evaluated at its end into m_stage_f) the current point.
    void acceptRosenbrockStep(const detail::ClippedStep& step, double norm);
    /// Updates m_probed_radius_per_s with one extra evaluation (see the .cpp).
    void probeSpectralRadius();
    void enterRosenbrockPhase();
    void enterExplicitPhase();
    void computeJacobian();
    /// (I − h γ J) factored in place with partial pivoting, into m_lu / m_pivots.
    void factorIterationMatrix(double h);
    /// Solves (I − h γ J) x = b in place.
    void solveIterationMatrix(double* b) const;
    /// The interpolated state at t_s in the last W step, realized; returns it.
    const SimTK::State& interpolateTo(double t_s);

    BogackiShampineIntegrator m_explicit;
    detail::SystemEvaluator m_evaluator;        // the W-method's working state
    detail::SystemEvaluator m_report_evaluator; // interpolated samples
    Mode m_mode = Mode::Switching;
    double m_initial_step_s = 0.01;
    double m_max_step_s = std::numeric_limits<double>::infinity();
    bool m_state_has_history = false;
    bool m_reports_by_derivative = false; // an explicit derivative is set: reports not realized
    double m_final_time_s = SimTK::Infinity;
    SimTK::Stage m_report_stage = SimTK::Stage::Acceleration;

    bool m_in_w_phase = false;
    bool m_switch_back_pending = false; // acted on once no sample lies in the last W step
    bool m_go_stiff_pending = false;    // acted on once the explicit step's sample is reported
    const SimTK::State* m_report_state = nullptr; // what getState() returns
    StiffnessSwitchingPolicy m_policy;
    double m_probed_radius_per_s = 0.0; // the explicit phase's spectral radius estimate [1/s]
    SimTK::Vector m_probe_direction;

    // The W-method: current (t, y, f), the previous accepted point for interpolation, the next
    // step size, the Jacobian (row-major n×n), its spectral radius [1/s], and work vectors.
    double m_t_s = 0.0, m_t_previous_s = 0.0, m_h_s = 0.01, m_spectral_radius_per_s = 0.0;
    SimTK::Vector m_y, m_f, m_y_previous, m_f_previous, m_stage, m_stage_f, m_trial, m_error,
        m_interpolated;
    SimTK::Vector m_k[4];
    std::vector<double> m_jacobian, m_lu, m_work;
    std::vector<int> m_pivots;
    int m_steps_since_jacobian = 0;
    int m_jacobian_refresh_steps = 10;

    // Statistics carried over from the explicit method's earlier phases.
    int m_explicit_steps_done = 0, m_explicit_attempts_done = 0, m_explicit_realizations_done = 0;
    int m_w_steps = 0, m_w_attempts = 0, m_jacobians = 0, m_switches = 0;
};

template <class AfterStep>
const SimTK::State& BogackiShampineRosenbrockIntegrator::advanceTo(double t_report_s,
                                                            AfterStep&& after_step) {
    for (;;) {
        if (!m_in_w_phase) {
            if (m_explicit.getTime() >= t_report_s) {
                m_report_state = &m_explicit.getState();
                return *m_report_state;
            }
            if (m_go_stiff_pending) {
                enterRosenbrockPhase();
                continue;
            }
            m_go_stiff_pending = explicitStep(t_report_s);
            after_step(m_explicit.getState());
            continue;
        }
        if (m_t_s >= t_report_s) {
            return interpolateTo(t_report_s);
        }
        if (m_switch_back_pending) {
            enterExplicitPhase();
            continue;
        }
        rosenbrockStep();
        after_step(m_evaluator.getState());
    }
}

} // namespace musclesim
