#pragma once
/** @file
The three force-length curves of Thelen 2003's muscle, as OpenSim 4.5.2's Thelen2003Muscle
computes them: the active fiber force-length Gaussian f_L(l̃_M), the passive fiber force-length
exponential f_PE(l̃_M) and the tendon force-length curve f_SE(l̃_T), an exponential toe joined C1
to a line. Arguments are lengths normalized by the optimal fiber length (fibers) or the tendon
slack length (tendon); values are forces normalized by the maximum isometric force.

Reference: Thelen DG (2003), Adjustment of muscle mechanics model parameters to simulate dynamic
contractions in older adults, J Biomech Eng 125(1):70-77; OpenSim 4.5.2's Thelen2003Muscle
(calcfal, calcfpe, calcfse and their derivatives). docs/PHYSICS.md states the formulas.
*/

namespace musclesim {

/// f_L(l̃) = exp(-(l̃ - 1)² / kShapeActive): 1 at the optimal length, never 0.
class ThelenActiveForceLengthCurve {
public:
    /// `shape` is OpenSim's KshapeActive (default 0.45), > 0; InvalidParameterError otherwise.
    explicit ThelenActiveForceLengthCurve(double shape = 0.45);
    double calcValue(double normalized_fiber_length) const;
    /// d f_L / d l̃ [per optimal fiber length].
    double calcDerivative(double normalized_fiber_length) const;

private:
    double m_shape;
};

/// f_PE(l̃) = (exp(kpe (l̃ - 1) / ε₀) - 1) / (exp(kpe) - 1) for l̃ > 1, else 0: 1 at l̃ = 1 + ε₀.
class ThelenFiberForceLengthCurve {
public:
    /// `strain_at_one_norm_force` is FmaxMuscleStrain ε₀ (default 0.6) and `shape` KshapePassive
    /// kpe (default 5), both > 0; InvalidParameterError otherwise.
    explicit ThelenFiberForceLengthCurve(double strain_at_one_norm_force = 0.6, double shape = 5.0);
    double calcValue(double normalized_fiber_length) const;
    /// d f_PE / d l̃ [per optimal fiber length]; 0 for l̃ <= 1 (it jumps at l̃ = 1, as OpenSim's).
    double calcDerivative(double normalized_fiber_length) const;

private:
    double m_strain_at_one_norm_force;
    double m_shape;
};

/// f_SE(l̃_T) of tendon strain x = l̃_T - 1: 0 when slack, the toe 0.33 (exp(3x/x_toe) - 1) /
/// (e³ - 1) up to x_toe, then the line k_lin (x - x_toe) + 0.33, with x_toe and k_lin the
/// constants that make it C1 at x_toe and 1 at x = ε₀.
class ThelenTendonForceLengthCurve {
public:
    /// `strain_at_one_norm_force` is FmaxTendonStrain ε₀ (default 0.04), > 0;
    /// InvalidParameterError otherwise.
    explicit ThelenTendonForceLengthCurve(double strain_at_one_norm_force = 0.04);
    double calcValue(double normalized_tendon_length) const;
    /// d f_SE / d l̃_T [per tendon slack length].
    double calcDerivative(double normalized_tendon_length) const;
    /// The strain where the toe ends, x_toe = 99 ε₀ e³ / (166 e³ - 67).
    double getToeEndStrain() const { return m_toe_end_strain; }
    /// The slope of the linear region, k_lin = 0.67 / (ε₀ - x_toe) [per tendon slack length].
    double getLinearStiffness() const { return m_linear_stiffness; }

private:
    double m_strain_at_one_norm_force;
    double m_toe_end_strain;
    double m_linear_stiffness;
};

} // namespace musclesim
