#pragma once

namespace musclesim {

/// When BogackiShampineRosenbrockIntegrator changes method: plain bookkeeping over the step sizes and
/// spectral-radius estimates the integrator reports, with no system or state, so the rules can
/// be tested on synthetic sequences. The values and their reasons are in
/// BogackiShampineRosenbrockIntegrator's class comment.
///
/// Explicit → W: after an explicit step of size h not cut short by a sample time, with the probed
/// spectral radius ρ, h ρ > 1.5 counts as a stiff step; 6 other steps in a row reset the count;
/// 15 × backoff stiff steps ask for the W-method. W → explicit: a W step of size h costs
/// (4 + n / refresh) / h evaluations per second against the explicit pair's 3 / min(h, 1.5 / ρ_J);
/// 5 costly W steps in a row ask for the explicit pair. A W stretch of at most 10 steps doubles
/// the backoff (up to 4); a longer one resets it to 1.
class StiffnessSwitchingPolicy {
public:
    /// The explicit pair is stable to h ρ ≈ 2.5; this is the product from which stability, not
    /// accuracy, limits its step.
    static constexpr double kExplicitStableProduct = 1.5;
    static constexpr int kStiffSteps = 15;
    static constexpr int kNonStiffRun = 6;
    static constexpr int kCostlyRun = 5;
    static constexpr int kMaxBackoff = 4;
    /// One spectral-radius probe every this many explicit steps.
    static constexpr int kProbeInterval = 10;
    /// Evaluations per step: the explicit pair's (first same as last) and the W-method's before
    /// its n Jacobian columns (four stages, one of them the previous step's end, plus the new end).
    static constexpr double kExplicitEvaluationsPerStep = 3.0;
    static constexpr double kRosenbrockEvaluationsPerStep = 4.0;

    /// Forgets everything (a new integration).
    void reset();

    /// Called before each explicit step's stiffness check; true every kProbeInterval-th call,
    /// starting with the first: the integrator then refreshes its estimate of ρ.
    bool isProbeDue();
    /// After an explicit step of `step_s` that was not cut short by a sample time, with the
    /// current estimate ρ [1/s]; true when the W-method should be tried.
    bool onExplicitStep(double step_s, double spectral_radius_per_s);

    /// The W-method starts.
    void onEnterRosenbrock();
    /// After an accepted W step of `step_s` on `n_states` states whose Jacobian (spectral radius
    /// ρ_J [1/s]) is refreshed every `jacobian_refresh_steps`; true when the explicit pair should
    /// take over.
    bool onRosenbrockStep(double step_s, int n_states, int jacobian_refresh_steps,
                          double jacobian_radius_per_s);
    /// The explicit pair takes over after a W stretch that ended with a step of `last_step_s`;
    /// returns its first trial step [s]: min(h, 1.5 / ρ_J), the step at which it is stable.
    double onEnterExplicit(double last_step_s, double jacobian_radius_per_s);

    int getBackoff() const { return m_backoff; }
    /// The explicit pair's stable step 1.5 / ρ [s] (ρ floored so it is never infinite or NaN).
    static double calcExplicitStableStep(double spectral_radius_per_s);

private:
    int m_stiff_count = 0, m_nonstiff_run = 0, m_steps_since_probe = 0;
    int m_costly_run = 0, m_w_steps_this_phase = 0, m_backoff = 1;
};

} // namespace musclesim
