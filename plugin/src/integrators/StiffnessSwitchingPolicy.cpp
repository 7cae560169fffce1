#include "musclesim/integrators/StiffnessSwitchingPolicy.h"

#include <algorithm>

namespace musclesim {

void StiffnessSwitchingPolicy::reset() {
    *this = StiffnessSwitchingPolicy{};
}

bool StiffnessSwitchingPolicy::isProbeDue() {
    return m_steps_since_probe++ % kProbeInterval == 0;
}

bool StiffnessSwitchingPolicy::onExplicitStep(double step_s, double spectral_radius_per_s) {
    if (step_s * spectral_radius_per_s > kExplicitStableProduct) {
        ++m_stiff_count;
        m_nonstiff_run = 0;
    } else if (++m_nonstiff_run >= kNonStiffRun) {
        m_stiff_count = 0;
    }
    return m_stiff_count >= kStiffSteps * m_backoff;
}

void StiffnessSwitchingPolicy::onEnterRosenbrock() {
    m_costly_run = m_w_steps_this_phase = 0;
}

bool StiffnessSwitchingPolicy::onRosenbrockStep(double step_s, int n_states,
                                                int jacobian_refresh_steps,
                                                double jacobian_radius_per_s) {
    ++m_w_steps_this_phase;
    // Evaluations per second: W at its step h against the explicit pair at its stable step
    // min(h, 1.5/ρ_J); W pays only if h ρ_J exceeds 1.5 × (4 + n/refresh) / 3.
    const double w_cost =
        (kRosenbrockEvaluationsPerStep + static_cast<double>(n_states) / jacobian_refresh_steps) /
        step_s;
    const double explicit_cost = kExplicitEvaluationsPerStep /
                                 std::min(step_s, calcExplicitStableStep(jacobian_radius_per_s));
    if (w_cost > explicit_cost) {
        return ++m_costly_run >= kCostlyRun;
    }
    m_costly_run = 0;
    return false;
}

double StiffnessSwitchingPolicy::onEnterExplicit(double last_step_s, double jacobian_radius_per_s) {
    // A W stretch of a few steps did not pay: wait longer before the next try.
    m_backoff = m_w_steps_this_phase <= 2 * kCostlyRun ? std::min(2 * m_backoff, kMaxBackoff) : 1;
    m_stiff_count = m_nonstiff_run = 0;
    return std::min(last_step_s, calcExplicitStableStep(jacobian_radius_per_s));
}

double StiffnessSwitchingPolicy::calcExplicitStableStep(double spectral_radius_per_s) {
    return kExplicitStableProduct / std::max(spectral_radius_per_s, 1e-300);
}

} // namespace musclesim
