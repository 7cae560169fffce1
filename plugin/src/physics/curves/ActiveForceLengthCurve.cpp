#include "musclesim/physics/curves/ActiveForceLengthCurve.h"

#include "CurveCorner.h"
#include "musclesim/base/NumericConstants.h"
#include "musclesim/base/ParameterError.h"

namespace musclesim {

namespace {
constexpr const char* kName = "ActiveForceLengthCurve";
/// All five corners use curviness 1 (hard-coded in OpenSim).
constexpr double kCorner = 0.9;
/// Half-width of the plateau's rounded shoulders, in normalized length (0.05 x the plateau end).
constexpr double kShoulderWidth = 0.05 * ActiveForceLengthCurve::kPlateauEnd;

const ActiveForceLengthParameters& validated(const ActiveForceLengthParameters& p) {
    const double x2 = ActiveForceLengthCurve::kPlateauEnd;
    requireParameter(p.min_norm_active_fiber_length >= 0.0, kName, "min_norm_active_fiber_length",
                     p.min_norm_active_fiber_length, "min_norm_active_fiber_length >= 0");
    requireParameter(p.transition_norm_fiber_length > p.min_norm_active_fiber_length + kSqrtEpsilon,
                     kName, "transition_norm_fiber_length", p.transition_norm_fiber_length,
                     "transition_norm_fiber_length > min_norm_active_fiber_length = " +
                         formatNumber(p.min_norm_active_fiber_length));
    requireParameter(x2 > p.transition_norm_fiber_length + kSqrtEpsilon, kName,
                     "transition_norm_fiber_length", p.transition_norm_fiber_length,
                     "transition_norm_fiber_length < 1 (the plateau end)");
    // Stricter than OpenSim (which asks only > 1 + sqrt(eps)): at or below the plateau end plus
    // both rounded shoulders the descending limb's slope is infinite or positive.
    requireParameter(p.max_norm_active_fiber_length > x2 + 2.0 * kShoulderWidth, kName,
                     "max_norm_active_fiber_length", p.max_norm_active_fiber_length,
                     "max_norm_active_fiber_length > 1.1 (the plateau end 1 plus its two rounded "
                     "shoulders of 0.05)");
    requireParameter(p.minimum_value >= 0.0 && p.minimum_value < 1.0, kName, "minimum_value",
                     p.minimum_value, "0 <= minimum_value < 1");
    const double max_slope = (1.0 - p.minimum_value) / (x2 - p.transition_norm_fiber_length);
    requireParameter(p.shallow_ascending_slope >= 0.0 && p.shallow_ascending_slope < max_slope,
                     kName, "shallow_ascending_slope", p.shallow_ascending_slope,
                     "0 <= shallow_ascending_slope < (1 - minimum_value) / (1 - "
                     "transition_norm_fiber_length) = " +
                         formatNumber(max_slope));
    return p;
}

SegmentedQuinticBezierCurve build(const ActiveForceLengthParameters& unchecked) {
    const ActiveForceLengthParameters& p = validated(unchecked);
    const double x0 = p.min_norm_active_fiber_length;
    const double x1 = p.transition_norm_fiber_length;
    const double x2 = ActiveForceLengthCurve::kPlateauEnd;
    const double x3 = p.max_norm_active_fiber_length;
    const double y_low = p.minimum_value;
    const double s = p.shallow_ascending_slope;

    const double delta = kShoulderWidth;
    const double xs = x2 - delta;
    // The ascending-limb construction uses 0, not y_low, as its base (as OpenSim does).
    const double y1 = 1.0 - s * (xs - x1);
    const double s01 = 1.25 * y1 / (x1 - x0);
    const double x01 = x0 + 0.5 * (x1 - x0);
    const double y01 = 0.5 * y1;
    const double x1s = x1 + 0.5 * (xs - x1);
    const double y1s = y1 + 0.5 * (1.0 - y1);
    const double x23 = (x2 + delta) + 0.5 * (x3 - (x2 + delta));
    const double y23 = 0.5;
    const double s23 = -1.0 / ((x3 - delta) - (x2 + delta));

    const std::vector<detail::CurveKnot> knots = {{x0, y_low, 0.0}, {x01, y01, s01},
                                                  {x1s, y1s, s},    {x2, 1.0, 0.0},
                                                  {x23, y23, s23},  {x3, y_low, 0.0}};
    return detail::makeCornerCurve(kName, knots, {kCorner, kCorner, kCorner, kCorner, kCorner},
                                   false);
}
} // namespace

ActiveForceLengthCurve::ActiveForceLengthCurve()
    : ActiveForceLengthCurve(ActiveForceLengthParameters{}) {}

ActiveForceLengthCurve::ActiveForceLengthCurve(const ActiveForceLengthParameters& parameters)
    : SegmentedQuinticBezierCurve(build(parameters)), m_parameters(parameters) {}

} // namespace musclesim
