#pragma once
// The study arm as plain equations, without Simbody: the "equations floor" of the benchmarks, and
// an independent check of the Simbody model in the tests.
//
// The humerus is fixed; the radius swings about the elbow pin. State y = [q, u, a, l]: elbow angle
// [rad] (0 = hanging, positive = flexion), its speed [rad/s], the activation state and the fiber
// length [m]. With a = origin distance above the elbow, b = insertion distance along the radius,
//   L(q) = √(a² + b² + 2ab cos q),  r(q) = ab sin q / L  (moment arm, = −dL/dq),
//   I q̈ = −m g d sin q + r T,  with I the radius inertia about the elbow and d its mass-center
//   distance from the elbow, T the tendon force.
// Integrated by Runge-Kutta-Merson (4th order, 5 stages, embedded error estimate) with Simbody's
// step-size controller (docs/PHYSICS.md §10).

#include "musclesim/model/ArmModels.h"
#include "musclesim/physics/MillardMuscle.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace musclesim::bench {

class ArmEquations {
public:
    using State = std::array<double, 4>;

    explicit ArmEquations(const ArmParameters& arm)
        : m_muscle("biceps", makeArmModel(arm).muscles[0].parameters), m_excitation(arm.excitation),
          m_a_m(arm.humerus_length_m - arm.origin_from_shoulder_m),
          m_b_m(arm.insertion_from_elbow_m), m_d_m(arm.radius_mass_center_from_proximal_m),
          m_inertia_kgm2(arm.radius_inertia_kgm2 + arm.radius_mass_kg * m_d_m * m_d_m),
          m_gravity_torque_Nm(arm.radius_mass_kg * 9.80665 * m_d_m),
          m_q0(arm.initial_elbow_angle_rad) {}

    const MillardMuscle& muscle() const { return m_muscle; }

    double pathLength(double q) const {
        return std::sqrt(m_a_m * m_a_m + m_b_m * m_b_m + 2 * m_a_m * m_b_m * std::cos(q));
    }
    double momentArm(double q) const { return m_a_m * m_b_m * std::sin(q) / pathLength(q); }

    /// The initial state: q0 at rest, default activation, fiber in static equilibrium.
    State initialState() const {
        const double a = m_muscle.getDefaultActivationState();
        return {m_q0, 0.0, a, m_muscle.calcInitialEquilibrium(a, pathLength(m_q0)).fiber_length_m};
    }

    /// dy/dt at time t; `outputs` receives the muscle solution.
    void derivatives(double t, const State& y, State& dy, MuscleOutputs& outputs) const {
        const double q = y[0], u = y[1];
        const double r = momentArm(q);
        m_muscle.calcOutputs({y[2], y[3], pathLength(q), -r * u}, outputs);
        dy[0] = u;
        dy[1] = (-m_gravity_torque_Nm * std::sin(q) + r * outputs.tendon_force_N) / m_inertia_kgm2;
        dy[2] = m_muscle.getActivationDynamics().calcDerivative(y[2], m_excitation.calcValue(t));
        dy[3] = outputs.fiber_length_derivative_mps;
    }

    struct Statistics {
        int steps = 0, attempts = 0, evaluations = 0;
    };

    /// Integrates from t0 to t1 with relative accuracy `accuracy`, calling observe(t, y, outputs)
    /// at every multiple of `interval` (each one ends a step).
    template <class Observe>
    Statistics integrate(double t1, double interval, double accuracy, Observe observe) const {
        Statistics stats;
        State y = initialState(), dy{}, k[5], trial{}, error{};
        MuscleOutputs outputs{};
        double t = 0.0, h = 0.01; // Simbody's initial trial step: time scale / 10
        derivatives(t, y, dy, outputs);
        ++stats.evaluations;
        observe(t, y, outputs);
        const int reports = static_cast<int>(std::lround(t1 / interval));
        for (int report = 1; report <= reports; ++report) {
            const double t_report = report * interval;
            while (t < t_report) {
                const double step = std::min(h, t_report - t);
                ++stats.attempts;
                // Merson's stages (c = 0, 1/3, 1/3, 1/2, 1).
                k[0] = dy;
                auto stage = [&](double c, std::initializer_list<double> w, int out) {
                    State s = y;
                    int j = 0;
                    for (double wj : w) {
                        for (int i = 0; i < 4; ++i) {
                            s[i] += step * wj * k[j][i];
                        }
                        ++j;
                    }
                    derivatives(t + c * step, s, k[out], outputs);
                    ++stats.evaluations;
                };
                stage(1.0 / 3, {1.0 / 3}, 1);
                stage(1.0 / 3, {1.0 / 6, 1.0 / 6}, 2);
                stage(0.5, {1.0 / 8, 0.0, 3.0 / 8}, 3);
                stage(1.0, {0.5, 0.0, -1.5, 2.0}, 4);
                double norm = 0.0;
                for (int i = 0; i < 4; ++i) {
                    trial[i] = y[i] + step * (k[0][i] / 6 + 2 * k[3][i] / 3 + k[4][i] / 6);
                    error[i] =
                        step * (k[0][i] / 15 - 0.3 * k[2][i] + 4 * k[3][i] / 15 - k[4][i] / 30);
                    const double scaled = error[i] / std::max(1.0, std::abs(trial[i]));
                    norm += scaled * scaled;
                }
                norm = std::sqrt(norm / 4);
                const double ratio = norm > 0 ? accuracy / norm : 5.0;
                if (std::isfinite(norm) && norm <= accuracy) {
                    t += step;
                    y = trial;
                    derivatives(t, y, dy, outputs); // FSAL is not Merson's: one more evaluation
                    ++stats.evaluations;
                    ++stats.steps;
                    const double grow = std::min(5.0, 0.9 * std::pow(ratio, 0.25));
                    if (step == h && grow >= 1.2) {
                        h *= grow;
                    }
                } else {
                    h = step * (std::isfinite(norm)
                                    ? std::clamp(0.9 * std::pow(ratio, 0.25), 0.1, 0.9)
                                    : 0.1);
                }
            }
            observe(t, y, outputs);
        }
        return stats;
    }

private:
    MillardMuscle m_muscle;
    StepExcitation m_excitation;
    double m_a_m, m_b_m, m_d_m, m_inertia_kgm2, m_gravity_torque_Nm, m_q0;
};

} // namespace musclesim::bench
