#pragma once
// The stages of one evaluation of the Millard muscle (docs/PHYSICS.md §5), as plain functions of
// the muscle and its inputs, so each stage reads like its section of the specification. Internal to
// the library: MillardMuscle::calcOutputs runs them in order; calcInitialEquilibrium shares the
// geometry.

#include "musclesim/physics/MillardMuscle.h"

namespace musclesim::detail {

/// The muscle's geometry at one fiber length (docs/PHYSICS.md §5.1).
struct FiberGeometry {
    double fiber_length_m;
    double pennation_angle_rad;
    double cos_pennation;
    double sin_pennation;
    double tendon_length_m; ///< l_T = L − l cos φ
};
FiberGeometry calcFiberGeometry(const FixedWidthPennation& pennation, double fiber_length_m,
                                double path_length_m);

/// §5 position level: everything that depends on lengths and activation only.
struct MillardPositionLevel {
    FiberGeometry geometry;
    double normalized_fiber_length;  ///< l / l_o
    double normalized_tendon_length; ///< l_T / l_s
    double activation;               ///< ā, clamped [normalized]
    CurveSlope passive_force_length; ///< f_PE and its slope in l̃
    CurveSlope active_force_length;  ///< f_L and its slope in l̃
    double tendon_force_multiplier;  ///< f_SE(l̃_T); NaN for a rigid tendon
    double tendon_stiffness_Npm;     ///< dF_T/dl_T; +inf for a rigid tendon
};
/// Fills the position-level fields of `out` and returns what the later stages need.
MillardPositionLevel calcPositionLevel(const MillardMuscle& muscle, const MuscleInputs& in,
                                       MuscleOutputs& out);

/// §6 the fiber velocity that puts fiber and tendon in equilibrium, before the §6.4 clamp.
struct FiberVelocitySolution {
    double normalized_fiber_velocity; ///< ṽ = v / (l_o v_max)
    double force_velocity_multiplier; ///< f_V(ṽ)
};
/// §6.1: the tendon is rigid, the fiber moves with the path (at rest while the tendon buckles).
FiberVelocitySolution solveRigidTendonFiberVelocity(const MillardMuscle& muscle,
                                                    const MillardPositionLevel& position,
                                                    double path_lengthening_speed_mps);
/// §6.2: f_V from the equilibrium, ṽ from the inverse force-velocity curve. Throws
/// MuscleSolveError where that is undefined (cos φ, ā or f_L not positive).
FiberVelocitySolution solveUndampedFiberVelocity(const MillardMuscle& muscle,
                                                 const MillardPositionLevel& position);
/// §6.3: OpenSim's Newton iteration on the damped equilibrium. Throws MuscleSolveError if it does
/// not converge in OpenSim's 20 iterations.
FiberVelocitySolution solveDampedFiberVelocity(const MillardMuscle& muscle,
                                               const MillardPositionLevel& position);

/// §6.4 the derived velocities, with the minimum-length clamp applied; fills `out`'s velocity
/// fields (and `clamped`).
void applyVelocityLevel(const MillardMuscle& muscle, const MuscleInputs& in,
                        const MillardPositionLevel& position, FiberVelocitySolution velocity,
                        MuscleOutputs& out);

/// §7 forces, stiffnesses and powers from the position and velocity levels in `out`.
void calcForceLevel(const MillardMuscle& muscle, const MuscleInputs& in,
                    const MillardPositionLevel& position, MuscleOutputs& out);

} // namespace musclesim::detail
