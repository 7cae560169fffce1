#pragma once
/** @file
Millard 2012 active force-length curve f_L(l̃): the normalized isometric force an active fiber
produces at normalized length l̃ = l / l_o (l_o the optimal fiber length). Five quintic Bézier
segments: a steep ascending limb, a shallow ascending limb, a plateau ending at f_L(1) = 1, and a
descending limb, constant at `minimum_value` outside [min, max] (docs/PHYSICS.md §3.3).

Reference: Millard, Uchida, Seth, Delp (2013), J. Biomech. Eng. 135(2):021005,
doi:10.1115/1.4023390. Parameters and defaults are OpenSim 4.5.2's ActiveForceLengthCurve.
*/

#include "musclesim/physics/curves/SegmentedQuinticBezierCurve.h"

namespace musclesim {

/// Parameters of the active force-length curve (OpenSim property names). Lengths are normalized by
/// the optimal fiber length; forces by the maximum isometric force.
struct ActiveForceLengthParameters {
    /// Where the ascending limb starts from minimum_value [normalized length]; >= 0. Default
    /// 0.4441.
    double min_norm_active_fiber_length = 0.47 - 0.0259;
    /// Where the steep ascending limb turns shallow [normalized length]; default 0.73.
    double transition_norm_fiber_length = 0.73;
    /// Where the descending limb reaches minimum_value [normalized length]; > 1.1. Default 1.8123.
    double max_norm_active_fiber_length = 1.8123;
    /// Slope of the shallow ascending limb [normalized force / normalized length]; default 0.8616.
    double shallow_ascending_slope = 0.8616;
    /// The curve's floor [normalized force], >= 0. OpenSim's stored default is 0.1; the damped and
    /// rigid-tendon muscles resolve it to 0 and the undamped one to at least 0.1 (docs/PHYSICS.md
    /// §1.2).
    double minimum_value = 0.1;
};

/// f_L(l̃) [normalized force] of normalized fiber length. No integral (OpenSim builds none).
class ActiveForceLengthCurve : public SegmentedQuinticBezierCurve {
public:
    /// The curve with OpenSim's defaults (minimum_value 0.1, as stored before muscle resolution).
    ActiveForceLengthCurve();
    /// Validates `parameters` (docs/PHYSICS.md §3.3); throws InvalidParameterError naming the first
    /// one out of range.
    explicit ActiveForceLengthCurve(const ActiveForceLengthParameters& parameters);

    const ActiveForceLengthParameters& getParameters() const { return m_parameters; }

    /// The plateau end, fixed at normalized length 1 (where f_L = 1).
    static constexpr double kPlateauEnd = 1.0;

private:
    ActiveForceLengthParameters m_parameters;
};

} // namespace musclesim
