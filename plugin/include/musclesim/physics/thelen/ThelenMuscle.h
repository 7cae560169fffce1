#pragma once
/** @file
Thelen 2003's muscle (Thelen DG 2003, J Biomech Eng 125(1):70-77) as OpenSim 4.5.2's
Thelen2003Muscle computes it (docs/PHYSICS.md §14): a Hill-type fiber, active force
a f_L(l̃) f_V and passive f_PE(l̃) (physics/thelen/ThelenForceLengthCurves.h), in series with
an elastic tendon f_SE(l̃_T), with fixed-width pennation and first-order activation dynamics.

Unlike the Millard muscle it needs no solve: the fiber velocity follows from the equilibrium
force directly, by Thelen's force-velocity relation used backwards
(physics/thelen/ThelenForceVelocity.h):

    a f_L f_V = f_SE(l̃_T) / cos φ − f_PE(l̃),   ṽ = ṽ(a, f_L, a f_L f_V)

Two states: activation (stored raw; the muscle uses clamp(a_min, a, 1)) and fiber length (the
muscle uses max(l_min, l)). OpenSim has no rigid-tendon or activation-free form of this class,
and neither has musclesim.

Units: lengths m, velocities m/s, forces N, stiffnesses N/m, powers W, energies J, angles rad;
normalized fiber length and velocity are divided by l_o and l_o v_max, tendon length by l_s,
forces by F_o. Evaluation allocates nothing and does no string work except when it throws.
*/

#include "musclesim/physics/ActivationDynamics.h"
#include "musclesim/physics/FixedWidthPennation.h"
#include "musclesim/physics/MuscleModel.h"
#include "musclesim/physics/thelen/ThelenForceLengthCurves.h"
#include "musclesim/physics/thelen/ThelenForceVelocity.h"

#include <string>
#include <vector>

namespace musclesim {

/// Every property of OpenSim's Thelen2003Muscle that affects its dynamics, with OpenSim 4.5.2's
/// defaults. Field names are OpenSim's property names.
struct ThelenMuscleParameters {
    double max_isometric_force = 1000.0;                 ///< F_o [N]
    double optimal_fiber_length = 0.1;                   ///< l_o [m]
    double tendon_slack_length = 0.2;                    ///< l_s [m]
    double pennation_angle_at_optimal = 0.0;             ///< α_o [rad], [0, π/2)
    double max_contraction_velocity = 10.0;              ///< v_max [optimal fiber lengths / s]
    double maximum_pennation_angle = 1.4706289056333368; ///< φ_max [rad] = acos(0.1)
    /// The initial activation state [normalized], stored as given (OpenSim does not clamp it).
    double default_activation = 0.05;
    /// The initial fiber-length state [m] before equilibrium: OpenSim's default is 0.1 m
    /// whatever optimal_fiber_length is.
    double default_fiber_length = 0.1;
    double min_control = 0.01;      ///< lowest allowed excitation (validated only): >= a_min
    double max_control = 1.0;       ///< highest allowed excitation (validated only)
    double FmaxTendonStrain = 0.04; ///< tendon strain at which the tendon force is F_o
    double FmaxMuscleStrain = 0.6;  ///< fiber strain at which the passive force is F_o
    double KshapeActive = 0.45;     ///< width of the active force-length Gaussian
    double KshapePassive = 5.0;     ///< shape of the passive force-length exponential
    ThelenForceVelocityParameters force_velocity; ///< Af, Flen, fv_linear_extrap_threshold
    /// τ_a, τ_d, a_min: Thelen2003Muscle's defaults 0.015 s, 0.050 s, 0.01 (a_min >= 0.01).
    ActivationParameters activation{0.015, 0.050, 0.01};
};

class ThelenMuscle final : public MuscleModel {
public:
    /// A muscle with OpenSim's defaults.
    ThelenMuscle();
    /// Validates `parameters` in OpenSim's order (docs/PHYSICS.md §14.1) and against the
    /// physical ranges (base/PhysicalRange.h); `name` appears in messages. Throws
    /// InvalidParameterError naming the first parameter out of range.
    ThelenMuscle(std::string name, const ThelenMuscleParameters& parameters);

    std::unique_ptr<MuscleModel> clone() const override;
    const std::string& getName() const override { return m_name; }
    const char* getTypeName() const override { return "Thelen2003Muscle"; }
    MuscleScales getScales() const override;
    /// Nothing: OpenSim's Thelen2003Muscle resolves nothing, it only validates.
    const std::vector<ConfigurationNote>& getConfigurationNotes() const override { return m_notes; }
    const ActivationDynamics& getActivationDynamics() const override { return m_activation; }
    const ThelenMuscleParameters& getParameters() const { return m_parameters; }
    const FixedWidthPennation& getPennation() const { return m_pennation; }
    const ThelenActiveForceLengthCurve& getActiveForceLengthCurve() const { return m_active; }
    const ThelenFiberForceLengthCurve& getFiberForceLengthCurve() const { return m_passive; }
    const ThelenTendonForceLengthCurve& getTendonForceLengthCurve() const { return m_tendon; }
    const ThelenForceVelocity& getForceVelocity() const { return m_force_velocity; }

    bool hasActivationState() const override { return true; }
    bool hasFiberLengthState() const override { return true; }
    /// l_min [m] of the pennation alone: h / sin φ_max, so 0 for a muscle that is not pennated
    /// (OpenSim's getMinimumFiberLength of this class).
    double getMinimumFiberLength() const override { return m_pennation.getMinimumFiberLength(); }
    /// default_activation, raw.
    double getDefaultActivationState() const override { return m_parameters.default_activation; }
    /// default_fiber_length, raw.
    double getDefaultFiberLengthState() const override { return m_parameters.default_fiber_length; }
    /// `activation`, raw (OpenSim's Thelen muscle stores what it is given).
    double toActivationState(double activation) const override { return activation; }
    /// `fiber_length_m`, raw; the evaluation uses max(l_min, l).
    double toFiberLengthState(double fiber_length_m) const override { return fiber_length_m; }

    /// The evaluation chain of docs/PHYSICS.md §14.2; closed form, it never throws.
    void calcOutputs(const MuscleInputs& inputs, MuscleOutputs& outputs) const override;
    MuscleOutputs calcOutputs(const MuscleInputs& inputs) const;

    /// OpenSim's computeInitialFiberEquilibrium (docs/PHYSICS.md §14.3): a damped Newton on the
    /// fiber length from a tendon at 1.01 l_s, the fiber velocity shared between fiber and
    /// tendon by their stiffnesses at the path's lengthening speed (so it is a dynamic
    /// equilibrium when dL/dt is not 0). Converged, or the fiber at its minimum length; throws
    /// MuscleCannotEquilibrateError otherwise, as OpenSim throws MuscleCannotEquilibrate.
    EquilibriumResult calcEquilibrium(double activation, double path_length_m,
                                      double path_lengthening_speed_mps) const override;

    /// The integrals of the fiber's passive force and the tendon's force [J] from their slack
    /// lengths (docs/PHYSICS.md §14.4).
    double calcPotentialEnergy(double fiber_length_m, double path_length_m) const override;

private:
    std::string m_name;
    ThelenMuscleParameters m_parameters;
    std::vector<ConfigurationNote> m_notes;
    ActivationDynamics m_activation;
    FixedWidthPennation m_pennation;
    ThelenActiveForceLengthCurve m_active;
    ThelenFiberForceLengthCurve m_passive;
    ThelenTendonForceLengthCurve m_tendon;
    ThelenForceVelocity m_force_velocity;
};

} // namespace musclesim
