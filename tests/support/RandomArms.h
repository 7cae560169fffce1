#pragma once
// Random arms across physiological ranges, for the robustness sweep (a benchmark-style tool) and
// its subset in the tests. Seeded and local (Drake's rule): case k of seed s is always the same.

#include "musclesim/model/ArmModels.h"
#include "musclesim/simulation/Simulation.h"
#include "musclesim/support/Log.h"

#include <cmath>
#include <random>
#include <string>

namespace musclesim::bench {

struct RandomCase {
    ArmParameters arm;
    double fiber_damping;
    double activation_time_constant_s;
    double deactivation_time_constant_s;
    bool rigid_tendon = false;           ///< not drawn: a variant the caller chooses
    bool no_activation_dynamics = false; ///< not drawn: a variant the caller chooses
};

/// Case `index` of the sweep seeded with `seed`.
inline RandomCase randomCase(unsigned seed, unsigned index) {
    std::mt19937_64 rng(seed * 1000003ull + index);
    auto uniform = [&](double lo, double hi) {
        return std::uniform_real_distribution<double>(lo, hi)(rng);
    };
    auto logUniform = [&](double lo, double hi) {
        return std::exp(uniform(std::log(lo), std::log(hi)));
    };
    RandomCase c{};
    ArmParameters& a = c.arm;
    a.humerus_length_m = uniform(0.2, 0.45);
    a.radius_length_m = uniform(0.15, 0.4);
    a.humerus_mass_kg = uniform(0.5, 4.0);
    a.radius_mass_kg = uniform(0.3, 3.0);
    a.humerus_mass_center_from_proximal_m = uniform(0.3, 0.7) * a.humerus_length_m;
    a.radius_mass_center_from_proximal_m = uniform(0.3, 0.7) * a.radius_length_m;
    a.humerus_inertia_kgm2 =
        a.humerus_mass_kg * a.humerus_length_m * a.humerus_length_m / uniform(8, 16);
    a.radius_inertia_kgm2 =
        a.radius_mass_kg * a.radius_length_m * a.radius_length_m / uniform(8, 16);
    a.origin_from_shoulder_m = uniform(0.0, 0.2) * a.humerus_length_m;
    a.insertion_from_elbow_m = uniform(0.1, 0.6) * a.radius_length_m;
    a.max_isometric_force_N = logUniform(10.0, 5000.0);
    a.optimal_fiber_length_m = uniform(0.05, 0.4);
    a.tendon_slack_length_m = uniform(0.02, 0.4);
    a.pennation_angle_at_optimal_rad = uniform(0.0, 0.4);
    a.initial_elbow_angle_rad = uniform(0.0, M_PI);
    const double t0 = uniform(0.0, 0.4), t1 = t0 + uniform(0.01, 0.4);
    a.excitation = {t0, t1, uniform(0.0, 1.0), uniform(0.0, 1.0)};
    c.fiber_damping = uniform(0.0, 0.5) < 0.05 ? 0.0 : uniform(0.0, 0.5); // undamped sometimes
    c.activation_time_constant_s = uniform(0.005, 0.05);
    c.deactivation_time_constant_s = uniform(0.02, 0.2);
    return c;
}

inline ModelSpec modelOf(const RandomCase& c) {
    ModelSpec spec = makeArmModel(c.arm);
    MillardMuscleParameters& p = spec.muscles[0].parameters;
    p.fiber_damping = c.fiber_damping;
    p.activation.activation_time_constant_s = c.activation_time_constant_s;
    p.activation.deactivation_time_constant_s = c.deactivation_time_constant_s;
    return spec;
}

/// What one case did: "" if it ran to the end with finite outputs, else why not.
struct CaseOutcome {
    bool completed = false;
    bool finite = true;
    std::string failure;     // the reported failure (time and state) when !completed
    double stopped_at_s = 0; // when !completed
    double last_row_time_s = -1;
    std::size_t rows = 0;
};

/// Runs one case with `integrator` at `accuracy` (default: OpenSim's settings).
inline CaseOutcome runCase(const RandomCase& c, double t_end_s,
                           IntegratorKind integrator = IntegratorKind::RungeKuttaMerson,
                           double accuracy = 1e-5) {
    CaseOutcome outcome;
    const BuiltModel model(modelOf(c));
    SimulationOptions options;
    options.t_end_s = t_end_s;
    options.output_interval_s = 0.01;
    options.integrator = integrator;
    options.accuracy = accuracy;
    const SimulationResult result = simulate(model, options);
    outcome.completed = result.completed;
    outcome.failure = result.failure_message;
    outcome.stopped_at_s = result.stopped_at_s;
    const Trajectory& t = result.trajectory;
    outcome.rows = t.getNumRows();
    if (t.getNumRows() > 0) {
        outcome.last_row_time_s = t.get(t.getNumRows() - 1, 0);
    }
    for (std::size_t r = 0; r < t.getNumRows(); ++r) {
        for (std::size_t k = 0; k < t.getNumColumns(); ++k) {
            outcome.finite = outcome.finite && std::isfinite(t.get(r, k));
        }
    }
    return outcome;
}

} // namespace musclesim::bench
