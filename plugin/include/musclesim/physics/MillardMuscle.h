#pragma once
/** @file
The Millard 2012 equilibrium muscle (Millard, Uchida, Seth, Delp 2013, J. Biomech. Eng.
135(2):021005, doi:10.1115/1.4023390) as OpenSim 4.5.2's Millard2012EquilibriumMuscle computes it
(docs/PHYSICS.md §1.2, §4-§8). Plain code of scalars: no Simbody state. MuscleForce maps a Simbody
state onto calcOutputs() and back.

A Hill-type fiber (active force a f_L(l̃) f_V(ṽ), passive elastic f_PE(l̃), damping β ṽ, all times
the maximum isometric force F_o) in series with a tendon (f_SE(l̃_T) F_o), with fixed-width
pennation. At every evaluation the fiber velocity is solved so fiber and tendon are in equilibrium
along the tendon:

    F_o (ā f_L f_V(ṽ) + f_PE + β ṽ) cos φ = F_o f_SE(l̃_T)

Three formulations, chosen by `ignore_tendon_compliance` and `fiber_damping` as in OpenSim:
- ElasticDamped (β >= 0.001, OpenSim's default): Newton on ṽ (docs/PHYSICS.md §5.2). State: fiber
  length.
- ElasticUndamped (β < 0.001, resolved to 0): ṽ from the inverse force-velocity curve
  (docs/PHYSICS.md §5.2); needs ā > 0 and f_L > 0, hence a_min >= 0.01 and f_L's floor >= 0.1.
- RigidTendon: tendon length fixed at slack; no fiber-length state (docs/PHYSICS.md §5.2).

Units: lengths m, velocities m/s, forces N, stiffnesses N/m, powers W, energies J, angles rad.
"Normalized" fiber length and velocity are divided by l_o and l_o v_max; tendon length by l_s;
forces by F_o.

Construction resolves the configuration as OpenSim's finalize does (docs/PHYSICS.md §1.2): it may
change the active force-length floor and the force-velocity end slopes, and sets damping below
0.001 to 0. Each change is recorded (getConfigurationNotes()), with its message, for the caller to
report: the physics core logs nothing (MuscleForce logs the notes when the muscle joins a system,
as a warning when one overrides a value the caller marked as explicitly set).

The evaluation path allocates nothing and does no string work except when it throws.
*/

#include "musclesim/physics/ActivationDynamics.h"
#include "musclesim/physics/FixedWidthPennation.h"
#include "musclesim/physics/MuscleModel.h"
#include "musclesim/physics/curves/ActiveForceLengthCurve.h"
#include "musclesim/physics/curves/FiberForceLengthCurve.h"
#include "musclesim/physics/curves/ForceVelocityInverseCurve.h"
#include "musclesim/physics/curves/TendonForceLengthCurve.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace musclesim {

namespace detail {
struct ResolvedMillardConfiguration;
}

/// Every property of OpenSim's Millard2012EquilibriumMuscle that affects its dynamics, with
/// OpenSim 4.5.2's defaults (docs/PHYSICS.md §1.1). Field names are OpenSim's property names.
struct MillardMuscleParameters {
    double max_isometric_force = 1000.0;     ///< F_o [N], > 0
    double optimal_fiber_length = 0.1;       ///< l_o [m], > 0
    double tendon_slack_length = 0.2;        ///< l_s [m], > 0
    double pennation_angle_at_optimal = 0.0; ///< α_o [rad], [0, π/2)
    double max_contraction_velocity = 10.0;  ///< v_max [optimal fiber lengths / s], > 0
    double fiber_damping = 0.1;              ///< β [normalized force / normalized velocity]
    double maximum_pennation_angle = 1.4706289056333368; ///< φ_max [rad] = acos(0.1)
    bool ignore_tendon_compliance = false;               ///< true: rigid tendon
    bool ignore_activation_dynamics = false;             ///< true: activation = clamped excitation
    double default_activation = 0.05;                    ///< initial activation state [normalized]
    double default_fiber_length = 0.1; ///< initial fiber length [m] before equilibrium
    double min_control = 0.01;         ///< lowest allowed excitation (validated only)
    double max_control = 1.0;          ///< highest allowed excitation (validated only)
    /// τ_a, τ_d, a_min (OpenSim: activation_time_constant, deactivation_time_constant,
    /// minimum_activation) and the activation formulation.
    ActivationParameters activation;
    ActiveForceLengthParameters active_force_length;
    ForceVelocityParameters force_velocity;
    FiberForceLengthParameters fiber_force_length;
    TendonForceLengthParameters tendon_force_length;
    /// Property paths the user set explicitly (e.g. "ActiveForceLengthCurve.minimum_value"). A
    /// configuration rule that overrides one of these is logged as a warning, not as info.
    std::vector<std::string> explicitly_set;
};

enum class MillardFormulation { ElasticDamped, ElasticUndamped, RigidTendon };
const char* toString(MillardFormulation formulation);

class MillardMuscle final : public MuscleModel {
public:
    /// A muscle with OpenSim's defaults.
    MillardMuscle();
    /// Validates and resolves `parameters` (docs/PHYSICS.md §1.2); `name` appears in messages.
    /// Throws InvalidParameterError naming the parameter when one is out of range.
    MillardMuscle(std::string name, const MillardMuscleParameters& parameters);

    std::unique_ptr<MuscleModel> clone() const override;
    const std::string& getName() const override { return m_name; }
    const char* getTypeName() const override { return "Millard2012EquilibriumMuscle"; }
    MuscleScales getScales() const override;
    /// The parameters as resolved (what OpenSim would write back into the model).
    const MillardMuscleParameters& getParameters() const { return m_parameters; }
    MillardFormulation getFormulation() const { return m_formulation; }
    /// What the configuration resolution changed; MuscleForce logs these once when the muscle
    /// joins a system (a warning when one overrides an explicitly set value, info otherwise).
    const std::vector<ConfigurationNote>& getConfigurationNotes() const override { return m_notes; }

    const ActivationDynamics& getActivationDynamics() const override { return m_activation; }
    const FixedWidthPennation& getPennation() const { return m_pennation; }
    const ActiveForceLengthCurve& getActiveForceLengthCurve() const {
        return m_active_force_length;
    }
    const ForceVelocityCurve& getForceVelocityCurve() const { return m_force_velocity; }
    const ForceVelocityInverseCurve& getForceVelocityInverseCurve() const {
        return m_force_velocity_inverse;
    }
    const FiberForceLengthCurve& getFiberForceLengthCurve() const { return m_fiber_force_length; }
    const TendonForceLengthCurve& getTendonForceLengthCurve() const {
        return m_tendon_force_length;
    }

    bool hasActivationState() const override { return !m_parameters.ignore_activation_dynamics; }
    bool hasFiberLengthState() const override {
        return m_formulation != MillardFormulation::RigidTendon;
    }
    /// l_min [m]: max(min_norm_active_fiber_length l_o, the pennation bound) (docs/PHYSICS.md §4).
    double getMinimumFiberLength() const override { return m_minimum_fiber_length_m; }
    /// The initial activation state: clamp(a_min, default_activation, 1).
    double getDefaultActivationState() const override;
    /// The initial fiber-length state: max(default_fiber_length, l_min).
    double getDefaultFiberLengthState() const override;
    /// clamp(a_min, activation, 1), as OpenSim's Millard muscle stores it.
    double toActivationState(double activation) const override;
    /// max(fiber_length, l_min), as OpenSim's Millard muscle stores it.
    double toFiberLengthState(double fiber_length_m) const override;

    /// Solves the muscle at one instant (docs/PHYSICS.md §5). Throws MuscleSolveError if the
    /// fiber-velocity solve fails or the state is outside the model's domain.
    void calcOutputs(const MuscleInputs& inputs, MuscleOutputs& outputs) const override;
    MuscleOutputs calcOutputs(const MuscleInputs& inputs) const;

    /// The fiber length at which fiber and tendon are in static equilibrium (f_V = 1, no
    /// damping) at `activation` and path length L, by OpenSim's damped Newton (docs/PHYSICS.md §7).
    /// Where OpenSim's Newton fails with the fiber above its lower bound (OpenSim throws
    /// MuscleCannotEquilibrate), musclesim bisects between the minimum fiber length and the
    /// length that leaves the tendon slack, which always ends: in equilibrium, or with the fiber
    /// at its minimum length when the fiber out-pulls the tendon even there (`bracketed` is set).
    /// Results OpenSim's Newton reaches are unchanged. Throws MuscleCannotEquilibrateError for
    /// non-finite inputs, and if the bracket closes without the residual vanishing (a jump in
    /// the residual rather than a root; the curves are continuous, so not expected).
    EquilibriumResult calcInitialEquilibrium(double activation, double path_length_m) const;
    /// calcInitialEquilibrium: OpenSim's Millard equilibrium is static, whatever dL/dt is.
    EquilibriumResult calcEquilibrium(double activation, double path_length_m,
                                      double path_lengthening_speed_mps) const override;

    /// Elastic potential energy [J] stored in the fiber and tendon at this fiber and path length.
    double calcPotentialEnergy(double fiber_length_m, double path_length_m) const override;

private:
    MillardMuscle(detail::ResolvedMillardConfiguration&& resolved, const std::string& name);

    std::string m_name;
    MillardMuscleParameters m_parameters;
    MillardFormulation m_formulation;
    std::vector<ConfigurationNote> m_notes;
    ActivationDynamics m_activation;
    FixedWidthPennation m_pennation;
    ActiveForceLengthCurve m_active_force_length;
    ForceVelocityCurve m_force_velocity;
    ForceVelocityInverseCurve m_force_velocity_inverse;
    FiberForceLengthCurve m_fiber_force_length;
    TendonForceLengthCurve m_tendon_force_length;
    double m_minimum_fiber_length_m;
};

} // namespace musclesim
