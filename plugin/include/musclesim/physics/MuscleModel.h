#pragma once
/** @file
What every muscle model offers the Simbody force element (simbody/MuscleForce.h): its inputs and
outputs at one instant, its states, its activation dynamics and its initial equilibrium. Two
models implement it, both as OpenSim 4.5.2 computes them: MillardMuscle
(Millard2012EquilibriumMuscle) and ThelenMuscle (Thelen2003Muscle).

A model is plain code of scalars: no Simbody state, no logging, no allocation when it is
evaluated. Units: lengths m, velocities m/s, forces N, stiffnesses N/m, powers W, energies J,
angles rad.
*/

#include "musclesim/physics/ActivationDynamics.h"
#include "musclesim/physics/reflexes/ReflexLaw.h"

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace musclesim {

/// A value the configuration resolution changed (docs/PHYSICS.md §1.2).
struct ConfigurationNote {
    std::string property;          ///< e.g. "ActiveForceLengthCurve.minimum_value"
    double given;                  ///< the value before resolution
    double resolved;               ///< the value in use
    std::string reason;            ///< why, in OpenSim's terms
    bool overrides_explicit_value; ///< the property was in `explicitly_set`
    std::string message;           ///< one line for the log, naming the muscle and the property
};

/// The muscle's inputs at one instant.
struct MuscleInputs {
    double activation;                 ///< activation state (or excitation if activation
                                       ///< dynamics are ignored) [normalized], unclamped
    double fiber_length_m;             ///< fiber-length state [m] (ignored for a rigid tendon)
    double path_length_m;              ///< musculotendon length L [m]
    double path_lengthening_speed_mps; ///< dL/dt [m/s]
};

/// Everything OpenSim reports for a muscle at one instant (docs/PHYSICS.md §8 for the Millard
/// muscle, §14 for the Thelen muscle).
struct MuscleOutputs {
    double activation;                       ///< ā, the clamped activation used [normalized]
    double fiber_length_m;                   ///< l (>= the minimum fiber length)
    double normalized_fiber_length;          ///< l / l_o
    double pennation_angle_rad;              ///< φ
    double cos_pennation_angle;              ///< cos φ
    double fiber_length_along_tendon_m;      ///< l cos φ
    double tendon_length_m;                  ///< l_T = L − l cos φ
    double normalized_tendon_length;         ///< l_T / l_s
    double tendon_strain;                    ///< l_T / l_s − 1
    double active_force_length_multiplier;   ///< f_L(l̃)
    double passive_force_multiplier;         ///< f_PE(l̃)
    double force_velocity_multiplier;        ///< f_V (1 when clamped)
    double fiber_velocity_mps;               ///< v (0 when clamped)
    double normalized_fiber_velocity;        ///< ṽ = v / (l_o v_max)
    double fiber_velocity_along_tendon_mps;  ///< v_AT
    double tendon_velocity_mps;              ///< v_T
    double normalized_tendon_velocity;       ///< v_T / l_s [1/s]
    double pennation_angular_velocity_radps; ///< φ̇
    double active_fiber_force_N;             ///< F_o ā f_L f_V
    double passive_fiber_elastic_force_N;    ///< F_o f_PE
    double passive_fiber_damping_force_N;    ///< F_o β ṽ (saturated for the rigid tendon)
    double passive_fiber_force_N;            ///< elastic + damping
    double fiber_force_N;                    ///< F_M = active + passive
    double fiber_force_along_tendon_N;       ///< F_M cos φ
    double tendon_force_multiplier;          ///< f_SE (elastic) or F_M cos φ / F_o (rigid)
    double tendon_force_N;                   ///< T, the tension the muscle applies along its path
    double fiber_stiffness_Npm;              ///< ∂F_M/∂l
    double fiber_stiffness_along_tendon_Npm; ///< ∂(F_M cos φ)/∂(l cos φ)
    double tendon_stiffness_Npm;             ///< ∂T/∂l_T (+inf for the rigid tendon, 0 clamped)
    double muscle_stiffness_Npm;             ///< series stiffness of fiber and tendon
    double fiber_active_power_W;             ///< −(F_act + F_d) v
    double fiber_passive_power_W;            ///< −F_pe v
    double tendon_power_W;                   ///< −T v_T
    double muscle_power_W;                   ///< −T dL/dt
    double fiber_length_derivative_mps;      ///< d(fiber-length state)/dt: v, 0 when clamped
    double equilibrium_residual_N;           ///< F_M cos φ − T (0 to the solver tolerance unless
                                             ///< clamped or rigid)
    bool clamped;                            ///< fiber at its minimum length and not lengthening
};

/// Raised when a muscle cannot be solved at a state: the Millard muscle's damped fiber-velocity
/// Newton does not converge (docs/PHYSICS.md §5.2), or an input is outside where the model is
/// defined. Inside an integrator trial step the step is
/// rejected.
class MuscleSolveError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Outcome of the initial-equilibrium solve (docs/PHYSICS.md §7 and §14.3).
struct EquilibriumResult {
    enum class Status {
        Converged,            ///< |residual| < tolerance
        FiberAtMinimumLength, ///< did not converge, fiber at its lower bound: uses l_min (warning)
        RigidTendon           ///< nothing to solve
    };
    Status status;
    double fiber_length_m; ///< the fiber-length state to use
    double tendon_force_N;
    double residual_N; ///< F_M cos φ − T at the solution
    int iterations;
    /// OpenSim's Newton failed and musclesim's bracketing fallback found the answer (where
    /// OpenSim would have thrown MuscleCannotEquilibrate).
    bool bracketed;
};

/// Raised when the initial equilibrium does not converge and the fiber is not at its bound
/// (OpenSim's MuscleCannotEquilibrate).
class MuscleCannotEquilibrateError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A muscle model: what the force element needs of it. Immutable once built.
class MuscleModel {
public:
    virtual ~MuscleModel() = default;
    virtual std::unique_ptr<MuscleModel> clone() const = 0;

    virtual const std::string& getName() const = 0;
    /// OpenSim's class name: "Millard2012EquilibriumMuscle" or "Thelen2003Muscle".
    virtual const char* getTypeName() const = 0;
    /// l_o, v_max and F_o, the scales a reflex law normalizes by.
    virtual MuscleScales getScales() const = 0;
    /// What the configuration resolution changed (logged once when the muscle joins a system).
    virtual const std::vector<ConfigurationNote>& getConfigurationNotes() const = 0;
    virtual const ActivationDynamics& getActivationDynamics() const = 0;

    virtual bool hasActivationState() const = 0;
    virtual bool hasFiberLengthState() const = 0;
    /// The shortest fiber the model allows [m].
    virtual double getMinimumFiberLength() const = 0;
    /// The activation and fiber-length states a new system starts from.
    virtual double getDefaultActivationState() const = 0;
    virtual double getDefaultFiberLengthState() const = 0;
    /// What storing `activation` into the activation state stores: the Millard muscle clamps it
    /// to [a_min, 1], the Thelen muscle keeps it raw (as OpenSim's setActivation of each).
    virtual double toActivationState(double activation) const = 0;
    /// What storing `fiber_length_m` into the fiber-length state stores: the Millard muscle
    /// raises it to the minimum fiber length, the Thelen muscle keeps it raw.
    virtual double toFiberLengthState(double fiber_length_m) const = 0;

    /// Solves the muscle at one instant. Throws MuscleSolveError if it cannot be solved there.
    virtual void calcOutputs(const MuscleInputs& inputs, MuscleOutputs& outputs) const = 0;
    /// da/dt [1/s] at activation state `activation` and excitation `excitation`.
    double calcActivationDerivative(double activation, double excitation) const {
        return getActivationDynamics().calcDerivative(activation, excitation);
    }
    /// The fiber length in equilibrium with the tendon at this activation, path length L and
    /// lengthening speed dL/dt, as OpenSim's computeInitialFiberEquilibrium of the model finds
    /// it (the Millard muscle's is static and ignores dL/dt). Throws
    /// MuscleCannotEquilibrateError where OpenSim throws MuscleCannotEquilibrate.
    virtual EquilibriumResult calcEquilibrium(double activation, double path_length_m,
                                              double path_lengthening_speed_mps) const = 0;
    /// Elastic potential energy [J] of fiber and tendon at this fiber and path length.
    virtual double calcPotentialEnergy(double fiber_length_m, double path_length_m) const = 0;
};

} // namespace musclesim
