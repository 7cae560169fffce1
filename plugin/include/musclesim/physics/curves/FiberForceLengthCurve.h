#pragma once
/** @file
Millard 2012 passive fiber force-length curve f_PE(l̃): the normalized elastic force of a fiber
stretched to normalized length l̃ = l / l_o. Zero up to 1 + strain_at_zero_force, 1 at
1 + strain_at_one_norm_force, linear beyond; two quintic Bézier segments (docs/PHYSICS.md §3.6). Its
integral ∫ f_PE dl̃ is the fiber's normalized elastic potential energy (docs/PHYSICS.md §3.8).

Reference: Millard et al. (2013), doi:10.1115/1.4023390; OpenSim 4.5.2's FiberForceLengthCurve.
*/

#include "musclesim/physics/curves/SegmentedQuinticBezierCurve.h"

#include <optional>

namespace musclesim {

/// Parameters of the passive fiber force-length curve (OpenSim property names). Strain is
/// normalized length minus 1; force is normalized by the maximum isometric force.
struct FiberForceLengthParameters {
    /// Fiber strain where passive force starts; default 0.
    double strain_at_zero_force = 0.0;
    /// Fiber strain where passive force equals the maximum isometric force; > strain_at_zero_force.
    /// Default 0.7.
    double strain_at_one_norm_force = 0.7;
    // The optional trio: give all three or none. When absent OpenSim derives
    // k_iso = 2 / (e1 - e0), k_low = 0.2, curviness 0.75.
    /// Slope at normalized force 1 [normalized force / normalized length]; > 1 / (e1 - e0).
    std::optional<double> stiffness_at_one_norm_force;
    /// Slope of the low-force toe [normalized force / normalized length]; in (0, 1 / (e1 - e0)).
    std::optional<double> stiffness_at_low_force;
    /// Curviness in [0, 1].
    std::optional<double> curviness;
};

/// f_PE(l̃) [normalized force] of normalized fiber length, with its integral.
class FiberForceLengthCurve : public SegmentedQuinticBezierCurve {
public:
    /// The curve with OpenSim's defaults.
    FiberForceLengthCurve();
    /// Validates `parameters`; throws InvalidParameterError naming the first one out of range
    /// (or naming the missing ones if the optional trio is only partly given).
    explicit FiberForceLengthCurve(const FiberForceLengthParameters& parameters);

    /// The parameters as given (the optional trio may be absent).
    const FiberForceLengthParameters& getParameters() const { return m_parameters; }
    /// The stiffness at one normalized force actually used (given or derived).
    double getStiffnessAtOneNormForceInUse() const { return m_stiffness_at_one_norm_force; }
    /// The low-force stiffness actually used (given or derived).
    double getStiffnessAtLowForceInUse() const { return m_stiffness_at_low_force; }
    /// The curviness actually used (given or derived).
    double getCurvinessInUse() const { return m_curviness; }

private:
    FiberForceLengthParameters m_parameters;
    double m_stiffness_at_one_norm_force;
    double m_stiffness_at_low_force;
    double m_curviness;
};

} // namespace musclesim
