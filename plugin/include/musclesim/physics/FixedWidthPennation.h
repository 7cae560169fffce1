#pragma once
/** @file
Fixed-width (constant-height parallelogram) pennation, as OpenSim 4.5.2's
MuscleFixedWidthPennationModel (docs/PHYSICS.md §4). The fiber keeps a constant height
h = l_o sin(α_o) above the tendon, so its pennation angle is φ = asin(h / l) for fiber length l,
capped at the maximum pennation angle φ_max (which bounds the fiber length from below, since
h / sin(φ_max) is the shortest fiber that satisfies the cap).

Lengths in m, velocities in m/s, angles in rad. With α_o = 0 the fiber is parallel to the tendon
(φ = 0 always) and every function reduces to the one-dimensional case.
*/

namespace musclesim {

class FixedWidthPennation {
public:
    /// Validates l_o > 0, 0 <= α_o <= π/2 − 2e-14, 0 <= φ_max <= π/2; throws InvalidParameterError
    /// (component "<muscle_name>") naming the OpenSim property otherwise.
    FixedWidthPennation(const char* muscle_name, double optimal_fiber_length_m,
                        double pennation_angle_at_optimal_rad, double maximum_pennation_angle_rad);

    /// h = l_o sin(α_o) [m], the fiber's constant height above the tendon.
    double getParallelogramHeight() const { return m_height_m; }
    double getMaximumPennationAngle() const { return m_maximum_pennation_angle_rad; }
    /// The shortest fiber the pennation cap allows [m]: h / sin(φ_max) (0.01 l_o if φ_max ≈ 0).
    double getMinimumFiberLength() const { return m_minimum_fiber_length_m; }
    /// That length projected on the tendon [m]: getMinimumFiberLength() cos(φ_max).
    double getMinimumFiberLengthAlongTendon() const {
        return m_minimum_fiber_length_along_tendon_m;
    }
    bool isPennated() const { return m_pennated; }

    /// φ [rad] of fiber length l [m] (φ_max at or below the minimum length).
    double calcPennationAngle(double fiber_length_m) const;
    /// ∂φ/∂l [rad/m]; throws std::domain_error if l <= h (reachable only with φ_max = π/2).
    double calcPennationAngleLengthDerivative(double fiber_length_m) const;
    /// φ̇ = −(v / l) tan φ [rad/s] (0 when not pennated); throws std::domain_error if l <= 0.
    double calcPennationAngularVelocity(double fiber_length_m, double fiber_velocity_mps,
                                        double pennation_angle_rad) const;
    /// Fiber length [m] for path length L and tendon length l_T: √(h² + (L − l_T)²), or the
    /// minimum length if L − l_T is shorter than its projection.
    double calcFiberLengthFromPath(double path_length_m, double tendon_length_m) const;

private:
    double m_height_m;
    double m_maximum_pennation_angle_rad;
    double m_sin_maximum_pennation_angle;
    double m_minimum_fiber_length_m;
    double m_minimum_fiber_length_along_tendon_m;
    bool m_pennated;
};

} // namespace musclesim
