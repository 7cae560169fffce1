#pragma once
/** @file
Millard 2012 tendon force-length curve f_SE(l̃_T): normalized tendon force of normalized tendon
length l̃_T = l_T / l_s (l_s the tendon slack length). Zero when slack (l̃_T < 1), a toe region of
two quintic Bézier segments up to norm_force_at_toe_end, then the straight line through
(1 + strain_at_one_norm_force, 1) (docs/PHYSICS.md §3.7). Its integral ∫ f_SE dl̃_T is the tendon's
normalized elastic potential energy (docs/PHYSICS.md §3.8).

Reference: Millard et al. (2013), doi:10.1115/1.4023390; OpenSim 4.5.2's TendonForceLengthCurve.
*/

#include "musclesim/physics/curves/SegmentedQuinticBezierCurve.h"

#include <optional>

namespace musclesim {

/// Parameters of the tendon force-length curve (OpenSim property names). Strain is normalized
/// tendon length minus 1; force is normalized by the maximum isometric force.
struct TendonForceLengthParameters {
    /// Tendon strain at which tendon force equals the maximum isometric force; > 0. Default 0.049.
    double strain_at_one_norm_force = 0.049;
    // The optional trio: give all three or none. When absent OpenSim derives
    // k_iso = 1.375 / strain_at_one_norm_force, toe-end force 2/3, curviness 0.5.
    /// Slope of the linear region [normalized force / normalized length]; > 1 / strain.
    std::optional<double> stiffness_at_one_norm_force;
    /// Normalized force where the toe region ends and the line begins; in (0, 1).
    std::optional<double> norm_force_at_toe_end;
    /// Curviness in [0, 1].
    std::optional<double> curviness;
};

/// f_SE(l̃_T) [normalized force] of normalized tendon length, with its integral.
class TendonForceLengthCurve : public SegmentedQuinticBezierCurve {
public:
    /// The curve with OpenSim's defaults.
    TendonForceLengthCurve();
    /// Validates `parameters`; throws InvalidParameterError naming the first one out of range
    /// (or naming the missing ones if the optional trio is only partly given).
    explicit TendonForceLengthCurve(const TendonForceLengthParameters& parameters);

    /// The parameters as given (the optional trio may be absent).
    const TendonForceLengthParameters& getParameters() const { return m_parameters; }
    /// The stiffness at one normalized force actually used (given or derived).
    double getStiffnessAtOneNormForceInUse() const { return m_stiffness_at_one_norm_force; }
    /// The toe-end normalized force actually used (given or derived).
    double getNormForceAtToeEndInUse() const { return m_norm_force_at_toe_end; }
    /// The curviness actually used (given or derived).
    double getCurvinessInUse() const { return m_curviness; }

private:
    TendonForceLengthParameters m_parameters;
    double m_stiffness_at_one_norm_force;
    double m_norm_force_at_toe_end;
    double m_curviness;
};

} // namespace musclesim
