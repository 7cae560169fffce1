#pragma once
/** @file
First-order muscle activation dynamics (Thelen 2003; Winters 1995), as OpenSim 4.5.2's
MuscleFirstOrderActivationDynamicModel computes it, plus the two forms the seed documents describe.

Equation (docs/PHYSICS.md §2). With the clamped activation ā = clamp(a_min, a, 1):

    τ(u, x) = τ_a (c0 + c1 x)        if u > x   (activation)
            = τ_d / (c0 + c1 x)      otherwise (deactivation)
    da/dt   = (u_d - x) / τ(u_d, x)

where a is the activation state, u the excitation, τ_a and τ_d the activation and deactivation
time constants, c0 = 0.5 and c1 = 1.5 Thelen's coefficients. What x and u_d are depends on the
formulation (docs/PHYSICS.md §2.1):

| formulation           | x                               | u_d                  | steady state |
|-----------------------|---------------------------------|----------------------|---------------------|
| OpenSim45 (default)   | ā                               | u (raw)              | a = u (unbounded)
| | ClampedExcitation     | ā                               | clamp(a_min, u, 1)   | a ∈ [a_min, 1]
| | NormalizedActivation  | â = (ā − a_min)/(1 − a_min)     | u (raw, in [0, 1])   | a = a_min +
u(1−a_min) |

OpenSim45 is what OpenSim 4.5.2's code does (excitation is not clamped; only the activation used in
τ and in the muscle is). ClampedExcitation is the form OpenSim's documentation page describes (and
OpenSim's code until 2016): excitation and activation both kept in [a_min, 1]. NormalizedActivation
is the study's Eq. 2-4: zero excitation relaxes the muscle to a_min and full excitation gives full
activation.

Conditions of validity: τ_a, τ_d > 0 (OpenSim requires ≥ SignificantReal ≈ 2e-14 s); 0 ≤ a_min < 1;
c0 > 0 and c0 + c1 > 0, so τ stays positive and finite for every x in [0, 1].

The class is a pure function of scalars (no Simbody state): the force element maps its state onto
calcDerivative(). Evaluation allocates nothing.
*/

#include <string>

namespace musclesim {

/// Which reading of the first-order activation model to use (see the file comment).
enum class ActivationFormulation {
    OpenSim45,         ///< OpenSim 4.5.2's code: raw excitation, clamped activation (default).
    ClampedExcitation, ///< OpenSim's documentation: excitation clamped to [a_min, 1] as well.
    NormalizedActivation ///< The study's Eq. 2-4: τ and the error use â = (ā − a_min)/(1 − a_min).
};

/// Returns "opensim45", "clamped_excitation" or "normalized_activation".
const char* toString(ActivationFormulation formulation);
/// The formulation toString names; throws InvalidParameterError listing the names otherwise.
ActivationFormulation parseActivationFormulation(const std::string& name);

/// Parameters of the first-order activation model, with OpenSim 4.5.2's defaults. Activation and
/// excitation are normalized: 0 = none, 1 = full.
struct ActivationParameters {
    /// τ_a [s], range > 0, typical 0.010 s (OpenSim `activation_time_constant`).
    double activation_time_constant_s = 0.010;
    /// τ_d [s], range > 0, typical 0.040 s (OpenSim `deactivation_time_constant`).
    double deactivation_time_constant_s = 0.040;
    /// a_min [normalized], range [0, 1), default 0.01 (OpenSim `minimum_activation`).
    double minimum_activation = 0.01;
    /// c0 [dimensionless] of τ_a (c0 + c1 x); Thelen 2003: 0.5. Range > 0.
    double time_constant_offset = 0.5;
    /// c1 [dimensionless] of τ_a (c0 + c1 x); Thelen 2003: 1.5. Range > -c0.
    double time_constant_slope = 1.5;
    /// Which form of the model (default: OpenSim 4.5.2's code).
    ActivationFormulation formulation = ActivationFormulation::OpenSim45;
};

/// First-order activation dynamics: da/dt from activation and excitation. Immutable once built.
class ActivationDynamics {
public:
    /// Builds the model with OpenSim 4.5.2's defaults.
    ActivationDynamics();
    /// Validates `parameters`; throws InvalidParameterError naming the parameter otherwise.
    explicit ActivationDynamics(const ActivationParameters& parameters);

    const ActivationParameters& getParameters() const { return m_parameters; }

    /// ā = clamp(a_min, a, 1): the activation the muscle uses [normalized]. The state itself may
    /// lie outside [a_min, 1] (OpenSim45 with excitation below a_min drifts below a_min).
    double clampActivation(double activation) const;

    /// The variable time constant τ [s] for the given excitation and (unclamped) activation state.
    double calcTimeConstant(double activation, double excitation) const;

    /// da/dt [1/s] at activation state `activation` and excitation `excitation` (both normalized).
    double calcDerivative(double activation, double excitation) const;

    /// The clamped activation ā [normalized] that a constant excitation settles to: clamp(a_min, u,
    /// 1) for OpenSim45 and ClampedExcitation, a_min + u (1 − a_min) (clamped) for
    /// NormalizedActivation. (Under OpenSim45 an excitation outside [a_min, 1] makes the state
    /// itself drift without bound while ā stays at the bound.)
    double calcSteadyStateActivation(double excitation) const;

private:
    ActivationParameters m_parameters;
    double m_normalization = 1.0 / 0.99; // 1 / (1 − a_min), precomputed for the normalized form
};

} // namespace musclesim
