#include "musclesim/physics/curves/ForceVelocityInverseCurve.h"

#include "ForceVelocityKnots.h"
#include "musclesim/base/NumericConstants.h"
#include "musclesim/base/ParameterError.h"

#include <utility>

namespace musclesim {

namespace {
constexpr const char* kName = "ForceVelocityInverseCurve";

SegmentedQuinticBezierCurve build(const ForceVelocityParameters& p) {
    detail::validateForceVelocityShape(kName, p);
    const double eccentric_limit = p.max_eccentric_velocity_force_multiplier - 1.0;
    // Strictly positive end slopes: the inverse extrapolates with their reciprocals.
    requireParameter(
        p.concentric_slope_at_vmax > kSignificantReal && p.concentric_slope_at_vmax < 1.0, kName,
        "concentric_slope_at_vmax", p.concentric_slope_at_vmax, "0 < concentric_slope_at_vmax < 1");
    requireParameter(p.concentric_slope_near_vmax > p.concentric_slope_at_vmax &&
                         p.concentric_slope_near_vmax < 1.0,
                     kName, "concentric_slope_near_vmax", p.concentric_slope_near_vmax,
                     "concentric_slope_at_vmax = " + formatNumber(p.concentric_slope_at_vmax) +
                         " < concentric_slope_near_vmax < 1");
    requireParameter(
        p.eccentric_slope_at_vmax > kSignificantReal && p.eccentric_slope_at_vmax < eccentric_limit,
        kName, "eccentric_slope_at_vmax", p.eccentric_slope_at_vmax,
        "0 < eccentric_slope_at_vmax < max_eccentric_velocity_force_multiplier - 1 = " +
            formatNumber(eccentric_limit));

    const std::vector<detail::CurveKnot> knots = detail::forceVelocityKnots(p);
    std::vector<QuinticBezierSegment> segments =
        detail::makeCornerChain(kName, knots, detail::forceVelocityCorners(p));
    for (QuinticBezierSegment& segment : segments) {
        std::swap(segment.x, segment.y); // force multiplier -> normalized velocity
    }
    const CurveExtrapolation extrapolation{knots.front().x, 1.0 / knots.front().slope,
                                           knots.back().x, 1.0 / knots.back().slope};
    return SegmentedQuinticBezierCurve(kName, segments, extrapolation, false);
}
} // namespace

ForceVelocityParameters ForceVelocityInverseCurve::defaultParameters() {
    ForceVelocityParameters p;
    p.concentric_slope_at_vmax = 0.1;
    p.eccentric_slope_at_vmax = 0.1;
    return p;
}

ForceVelocityParameters
ForceVelocityInverseCurve::forMuscle(const ForceVelocityParameters& force_velocity) {
    ForceVelocityParameters p = force_velocity;
    p.concentric_slope_at_vmax = 0.5 * force_velocity.concentric_slope_near_vmax;
    p.eccentric_slope_at_vmax = 0.5 * force_velocity.eccentric_slope_near_vmax;
    return p;
}

ForceVelocityInverseCurve::ForceVelocityInverseCurve()
    : ForceVelocityInverseCurve(defaultParameters()) {}

ForceVelocityInverseCurve::ForceVelocityInverseCurve(const ForceVelocityParameters& parameters)
    : SegmentedQuinticBezierCurve(build(parameters)), m_parameters(parameters) {}

} // namespace musclesim
